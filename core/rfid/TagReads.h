#pragma once
// What a reader export says, before merging: one TagRead per report row or LLRP TagReportData,
// and the rows or messages that were skipped because they were malformed, each with its position.
// Tag-read importers (TagReadImporter.h) produce a ReadLog; mergeReads (TagImport.h) turns the
// reads into one TagRecord per EPC. Pure values.
#include "core/rfid/TagRecord.h"

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace scantag::rfid {

struct TagRead {
    std::string epc; // lowercase hex, a whole number of 16-bit words; never empty
    std::optional<double> rssiDbm;
    std::optional<int> antenna;           // >= 1
    std::optional<std::int64_t> firstUs;  // UTC microseconds since 1970
    std::optional<std::int64_t> lastUs;   // when the export gives a separate last-seen time
    int count = 1;                        // how many times the reader saw the tag in this report (>= 1)
    std::optional<TagRecord> payload;     // decoded user memory (epc and read metadata empty)
    // Where the read came from, for messages: 1-based line of a text export, or the byte offset
    // of the TagReportData in a binary capture (the other one is 0 / -1).
    std::size_t line = 0;
    std::int64_t byte = -1;
};

// A skipped row or message: "FILE: line 12: problem" or "FILE: byte 340: problem".
struct ReadProblem {
    std::string file;
    std::size_t line = 0;   // 0 when the position is a byte offset or there is none
    std::int64_t byte = -1; // -1 when not a binary position
    std::string problem;
    std::string describe() const;
};

struct ReadLog {
    std::vector<TagRead> reads;
    std::vector<ReadProblem> skipped;
    // What the file held besides tag reports (LLRP: "READER_EVENT_NOTIFICATION x1"), for logs.
    std::vector<std::string> notes;
};

} // namespace scantag::rfid
