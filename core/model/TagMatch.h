#pragma once
// What the structure stage concluded about one RFID tag: the element it was matched to, or why
// not. The stage fills a list of these; the GUI's tag table shows them. A tag the list does not
// mention was not matched. Plain values.
#include <string>
#include <vector>

namespace scantag::model {

enum class TagMatchStatus {
    Matched,  // elementId is the element the tag describes
    Unmatched, // no detected element fits the tag
    Conflict, // two tags claim one element, or one tag fits two; candidateIds lists the elements
    Decoy,    // the tag was read, but its element was not found in the room
};

struct TagMatch {
    std::string epc; // hex, as in the tag table (compared case-insensitively)
    TagMatchStatus status = TagMatchStatus::Unmatched;
    std::string elementId;                 // Matched: the element's id in model.json
    std::vector<std::string> candidateIds; // Conflict: the elements (or the other tag's element) in question
    std::string note;                      // optional: why, in the stage's words
};

} // namespace scantag::model
