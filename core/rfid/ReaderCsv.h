#pragma once
// Reader exports as delimited text (docs/formats/reader-csv.md): one read per row under a header
// whose column names are recognised by synonyms, compared without case, blanks, '_', '-', '.' or
// brackets ("EPC", "Tag ID", "epc_hex"; "RSSI", "PeakRSSI", "rssi_dbm"; "Antenna", "AntennaPort";
// "Timestamp", "FirstSeenTimestampUTC", "time"; "LastSeenTimestampUTC"; "count", "TagSeenCount";
// "UserMemory", "user_hex"). Separators ',', ';' or tab, chosen from the header line.
//
// Two importers share this parser: "rfid-reader-csv" (EPC plus read metadata) and
// "rfid-user-memory-log" (the same rows with the user-memory bank as hex, decoded with
// decodeTagPayload into the read's payload; the column is required). Pure and reentrant.
#include "core/base/Result.h"
#include "core/rfid/TagReads.h"
#include "core/tasks/TaskContext.h"

#include <cstdint>
#include <filesystem>
#include <string_view>

namespace scantag::rfid {

enum class ReaderCsvMode { Reads, UserMemory };

// MalformedFile (naming the file and the header line) when there is no header, no EPC column, or
// (UserMemory) no user-memory column. Bad rows go to ReadLog::skipped with their line numbers.
Result<ReadLog> parseReaderCsv(std::string_view text, const std::filesystem::path& file, ReaderCsvMode mode,
                               const TaskContext& ctx = {});

// 0 when the head's first header line has no EPC column (or, for UserMemory, no user-memory
// column); 0.9 when it has them; 0.6 for Reads when it also has a user-memory column (so the
// user-memory importer wins); never above 0 on binary data.
double readerCsvConfidence(const std::filesystem::path& file, std::string_view head, ReaderCsvMode mode);

// A read time as UTC microseconds since 1970: ISO 8601 "2013-11-27T20:44:01.558537Z" (a space may
// stand for 'T'; zone Z, +hh:mm, +hhmm or none, which means UTC; up to 9 fraction digits,
// truncated to µs), or an epoch number whose unit follows from its size: below 1e11 seconds,
// below 1e14 milliseconds, below 1e17 microseconds (fractions allowed, exact decimal arithmetic).
// Returns the problem when the text is neither.
Result<std::int64_t> parseReadTimeUs(std::string_view text);

} // namespace scantag::rfid
