#pragma once
// TagCollection: the session's RFID tags (canonical records, rfid::TagRecord) and what the
// structure stage said about each (model::TagMatch). Rows keep their order; a row is addressed by
// index. Edits come through the undo commands (widgets/panels/TagCommands.h), which call the
// setters below. GUI thread only.
//
// Matches: until setMatches() is called no detection has run, and every status says so; after it, a
// tag the list does not mention is unmatched. Matches are keyed by EPC, so editing a tag's EPC
// makes its old match no longer apply.
//
// As the project's SessionPart it saves the records; matches are the structure stage's results and
// are not stored with the tags (a loaded project has no matches until detection runs again).
#include "core/model/TagMatch.h"
#include "core/rfid/TagRecord.h"
#include "widgets/shell/SessionPart.h"

#include <QObject>

#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

namespace scantag::widgets {

class TagCollection : public QObject, public SessionPart {
    Q_OBJECT
public:
    explicit TagCollection(QObject* parent = nullptr) : QObject(parent) {}

    const std::vector<rfid::TagRecord>& tags() const { return tags_; }
    int count() const { return int(tags_.size()); }
    const rfid::TagRecord& at(int row) const { return tags_.at(std::size_t(row)); }
    // Row of the tag with this EPC (case-insensitive), or -1.
    int rowOfEpc(const std::string& epc) const;

    // Replaces one record (row in range; otherwise ignored). Emits tagChanged(row), changed().
    void setTag(int row, rfid::TagRecord tag);
    // Replaces all records. Emits reset(), changed().
    void setTags(std::vector<rfid::TagRecord> tags);

    bool hasMatches() const { return matchesSet_; }
    // The structure stage's verdicts. Emits matchesChanged(), changed().
    void setMatches(std::vector<model::TagMatch> matches);
    // The verdict for a tag: empty if no detection has run or the list does not mention it.
    const model::TagMatch* matchFor(const std::string& epc) const;

    // SessionPart: the tag table.
    void saveTo(project::ProjectContent& content) const override;
    void loadFrom(const project::ProjectContent& content) override;

signals:
    void tagChanged(int row);
    void reset();
    void matchesChanged();
    void changed();

private:
    std::vector<rfid::TagRecord> tags_;
    std::vector<model::TagMatch> matches_;
    std::unordered_map<std::string, std::size_t> matchByEpc_; // lowercase EPC -> index into matches_
    bool matchesSet_ = false;
};

// Lowercase hex, as the canonical table stores EPCs.
std::string lowerEpc(std::string epc);

} // namespace scantag::widgets
