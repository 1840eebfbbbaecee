#pragma once
// Undo commands for registration: every pick, re-pick, rename, delete, exclusion and solve. Each
// holds the collection's state before and after (small: picks and one solve's tables), so undo and
// redo are exact; a solve also holds the scans' poses before and after, by scan name. They act
// through QPointers, so a command left on the shared stack after its collection is gone does
// nothing. GUI thread only.
#include "widgets/shell/PickCollection.h"
#include "widgets/shell/ScanCollection.h"

#include <QPointer>
#include <QUndoCommand>

#include <map>
#include <string>

namespace scantag::widgets {

class PickStateCommand : public QUndoCommand {
public:
    PickStateCommand(PickCollection* picks, PickCollection::State after, const QString& text);
    void undo() override;
    void redo() override;

private:
    QPointer<PickCollection> picks_;
    PickCollection::State before_, after_;
};

class SolveCommand : public QUndoCommand {
public:
    using Poses = std::map<std::string, Eigen::Isometry3d>; // by scan name
    // `before` is read from the scans now, for every scan named in `after`.
    SolveCommand(PickCollection* picks, ScanCollection* scans, PickCollection::State after, Poses afterPoses,
                 const QString& text);
    void undo() override;
    void redo() override;

private:
    void apply(const PickCollection::State& state, const Poses& poses);

    QPointer<PickCollection> picks_;
    QPointer<ScanCollection> scans_;
    PickCollection::State before_, after_;
    Poses posesBefore_, posesAfter_;
};

} // namespace scantag::widgets
