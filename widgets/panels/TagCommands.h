#pragma once
// Undo commands for the session's tags. Each holds the state before and after, so undo and redo
// are exact; they act through a QPointer, so a command left on a shared stack after its
// collection is gone does nothing. GUI thread only.
#include "core/rfid/TagRecord.h"
#include "widgets/shell/TagCollection.h"

#include <QPointer>
#include <QUndoCommand>

#include <vector>

namespace scantag::widgets {

// One record edited (one cell, or an element change with the fields it dropped).
class SetTagCommand : public QUndoCommand {
public:
    SetTagCommand(TagCollection* tags, int row, rfid::TagRecord before, rfid::TagRecord after, const QString& text);
    void undo() override;
    void redo() override;

private:
    QPointer<TagCollection> tags_;
    int row_;
    rfid::TagRecord before_, after_;
};

// The whole table replaced, e.g. by an import: one step however many rows it touched.
class ReplaceTagsCommand : public QUndoCommand {
public:
    ReplaceTagsCommand(TagCollection* tags, std::vector<rfid::TagRecord> after, const QString& text);
    void undo() override;
    void redo() override;

private:
    QPointer<TagCollection> tags_;
    std::vector<rfid::TagRecord> before_, after_;
};

// What an import makes of the table: rows whose EPC is already present are replaced in place, the
// others appended in file order. `replaced` counts the former.
std::vector<rfid::TagRecord> mergeTags(const std::vector<rfid::TagRecord>& current,
                                       const std::vector<rfid::TagRecord>& incoming, int* replaced = nullptr);

} // namespace scantag::widgets
