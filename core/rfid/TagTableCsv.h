#pragma once
// The canonical tag table (docs/formats/tags-csv.md): one CSV row per tag under exactly
// kTagTableHeader. Reading checks every row against the element rules (validateTag) and fails on
// the first bad row; errors read "tag table: FILE: line N, column C (name): problem". Writing
// and reading back gives an equal record (doubles use shortest round-trip text), except that
// first/last-seen times have no column and EPCs come back lowercase. Reentrant.
#include "core/base/Result.h"
#include "core/rfid/TagRecord.h"

#include <filesystem>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace scantag::rfid {

inline constexpr std::string_view kTagTableHeader =
    "epc,element,kind,length_m,width_m,height_m,depth_m,area_m2,volume_m3,leg_length_m,leg_separation_m,openings,"
    "colour,x,y,z,label,rssi_dbm,antenna,read_count";

// `source` names the text in error messages (usually the file name). Every row needs an EPC, and
// no EPC may appear twice. A UTF-8 byte-order mark, CRLF line ends and blank lines are accepted.
Result<std::vector<TagRecord>> parseTagTable(std::string_view text, std::string_view source);
Result<std::vector<TagRecord>> readTagTable(const std::filesystem::path& file);

// Fails (naming the row and column) if a record does not validate or has no EPC.
Result<std::string> formatTagTable(std::span<const TagRecord> tags);
// Atomic (FILE.partial, then a rename). Errors: as formatTagTable, IoError naming the file.
Status writeTagTable(const std::filesystem::path& file, std::span<const TagRecord> tags);

} // namespace scantag::rfid
