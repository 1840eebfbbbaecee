#include "widgets/panels/StructureCommands.h"

#include "core/model/Model.h"

#include <QUndoStack>

namespace scantag::widgets {

ReplaceStructureCommand::ReplaceStructureCommand(StructureCollection* structure, StructureState after, const QString& text)
    : QUndoCommand(text), structure_(structure), before_(structure ? structure->state() : StructureState{}),
      after_(std::move(after)) {}

void ReplaceStructureCommand::undo() {
    if (structure_) structure_->setState(before_);
}

void ReplaceStructureCommand::redo() {
    if (structure_) structure_->setState(after_);
}

StructureCorrectionCommand::StructureCorrectionCommand(StructureCollection* structure, model::Correction correction)
    : QUndoCommand(QString::fromStdString(model::describe(correction))), structure_(structure), correction_(std::move(correction)) {}

void StructureCorrectionCommand::undo() {
    if (structure_) structure_->removeLastCorrection();
}

void StructureCorrectionCommand::redo() {
    // Checked when pushed; on redo the state is the one it was checked against.
    if (structure_) (void)structure_->addCorrection(correction_);
}

QString detectionStepName(const model::StructureSection& s) {
    return QObject::tr("Detect structure (%1 walls, %2 openings)").arg(s.walls.size()).arg(s.openings.size());
}

Status pushCorrection(QUndoStack* stack, StructureCollection* structure, const model::Correction& c) {
    if (!structure || !structure->hasStructure()) return makeError(ErrorCode::InvalidArgument, "structure correction: no structure detected");
    model::Model trial;
    trial.structure = structure->current();
    if (auto st = model::checkCorrection(trial, c); !st) return st;
    stack->push(new StructureCorrectionCommand(structure, c));
    return {};
}

} // namespace scantag::widgets
