#include "widgets/panels/RegistrationCommands.h"

namespace scantag::widgets {

PickStateCommand::PickStateCommand(PickCollection* picks, PickCollection::State after, const QString& text)
    : QUndoCommand(text), picks_(picks), before_(picks ? picks->state() : PickCollection::State{}), after_(std::move(after)) {}

void PickStateCommand::undo() {
    if (picks_) picks_->setState(before_);
}

void PickStateCommand::redo() {
    if (picks_) picks_->setState(after_);
}

SolveCommand::SolveCommand(PickCollection* picks, ScanCollection* scans, PickCollection::State after, Poses afterPoses,
                           const QString& text)
    : QUndoCommand(text), picks_(picks), scans_(scans), before_(picks ? picks->state() : PickCollection::State{}),
      after_(std::move(after)), posesAfter_(std::move(afterPoses)) {
    if (scans_)
        for (const auto& [name, pose] : posesAfter_)
            if (const int i = scans_->indexOf(name); i >= 0) posesBefore_[name] = scans_->scans()[std::size_t(i)]->worldFromScan;
}

void SolveCommand::apply(const PickCollection::State& state, const Poses& poses) {
    if (scans_)
        for (const auto& [name, pose] : poses)
            if (const int i = scans_->indexOf(name); i >= 0) scans_->setWorldFromScan(i, pose);
    // Poses first: whoever redraws the targets on changed() sees the new poses.
    if (picks_) picks_->setState(state);
}

void SolveCommand::undo() { apply(before_, posesBefore_); }

void SolveCommand::redo() { apply(after_, posesAfter_); }

} // namespace scantag::widgets
