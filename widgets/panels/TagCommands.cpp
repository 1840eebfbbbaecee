#include "widgets/panels/TagCommands.h"

#include <unordered_map>

namespace scantag::widgets {

SetTagCommand::SetTagCommand(TagCollection* tags, int row, rfid::TagRecord before, rfid::TagRecord after,
                             const QString& text)
    : QUndoCommand(text), tags_(tags), row_(row), before_(std::move(before)), after_(std::move(after)) {}

void SetTagCommand::undo() {
    if (tags_) tags_->setTag(row_, before_);
}

void SetTagCommand::redo() {
    if (tags_) tags_->setTag(row_, after_);
}

ReplaceTagsCommand::ReplaceTagsCommand(TagCollection* tags, std::vector<rfid::TagRecord> after, const QString& text)
    : QUndoCommand(text), tags_(tags), before_(tags ? tags->tags() : std::vector<rfid::TagRecord>{}), after_(std::move(after)) {}

void ReplaceTagsCommand::undo() {
    if (tags_) tags_->setTags(before_);
}

void ReplaceTagsCommand::redo() {
    if (tags_) tags_->setTags(after_);
}

std::vector<rfid::TagRecord> mergeTags(const std::vector<rfid::TagRecord>& current, const std::vector<rfid::TagRecord>& incoming,
                                       int* replaced) {
    std::vector<rfid::TagRecord> out = current;
    std::unordered_map<std::string, std::size_t> rowOf;
    for (std::size_t i = 0; i < out.size(); ++i) rowOf[lowerEpc(out[i].epc)] = i;
    int n = 0;
    for (const auto& t : incoming) {
        const std::string key = lowerEpc(t.epc);
        if (const auto it = rowOf.find(key); it != rowOf.end()) {
            out[it->second] = t;
            ++n;
        } else {
            rowOf[key] = out.size();
            out.push_back(t);
        }
    }
    if (replaced) *replaced = n;
    return out;
}

} // namespace scantag::widgets
