#pragma once
// Undo commands for the session's structure. A detection run (or a model.json's structure being
// opened) replaces the whole state in one step; a manual correction is one step that appends to
// the correction list, and its undo drops it again. They act through a QPointer, so a command
// left on a shared stack after its collection is gone does nothing. GUI thread only.
#include "widgets/shell/StructureCollection.h"

#include <QPointer>
#include <QUndoCommand>

class QUndoStack;

namespace scantag::widgets {

class ReplaceStructureCommand : public QUndoCommand {
public:
    ReplaceStructureCommand(StructureCollection* structure, StructureState after, const QString& text);
    void undo() override;
    void redo() override;

private:
    QPointer<StructureCollection> structure_;
    StructureState before_, after_;
};

class StructureCorrectionCommand : public QUndoCommand {
public:
    StructureCorrectionCommand(StructureCollection* structure, model::Correction correction);
    void undo() override;
    void redo() override;

private:
    QPointer<StructureCollection> structure_;
    model::Correction correction_;
};

// "Detect structure (4 walls, 3 openings)": the name of a detection step.
QString detectionStepName(const model::StructureSection& s);

// Checks the correction against the current structure and, if it applies, pushes it as one undo
// step; otherwise returns the error and pushes nothing.
Status pushCorrection(QUndoStack* stack, StructureCollection* structure, const model::Correction& c);

} // namespace scantag::widgets
