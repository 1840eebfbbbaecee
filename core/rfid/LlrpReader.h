#pragma once
// Tag reads from LLRP binary captures (EPCglobal LLRP 1.0.1 / 1.1; docs/formats/llrp.md): a file
// of back-to-back LLRP messages as sent on TCP port 5084. RO_ACCESS_REPORT (type 61) messages are
// decoded: each TagReportData (TLV 240) becomes a TagRead with its EPC (EPC-96 TV 13 or EPCData
// TLV 241, any whole number of 16-bit words), AntennaID (TV 1), PeakRSSI (TV 6, dBm),
// FirstSeenTimestampUTC (TV 2) and LastSeenTimestampUTC (TV 4, µs) and TagSeenCount (TV 8), and
// a C1G2ReadOpSpecResult (TLV 349) whose data starts with the payload magic "ST" is decoded as
// the tag's user memory. Other messages are counted in ReadLog::notes; unknown TLV parameters are
// skipped by their length. Pure and reentrant.
//
// Errors and skips: a file whose first 10 bytes are not an LLRP message header is MalformedFile.
// A TagReportData that is broken (a length running past its parent, an unknown TV type, whose
// length LLRP does not carry, no EPC, a duplicated field) is skipped and reported at its byte
// offset; a message header that is broken (bad version, a length below 10 or past the end of the
// file) ends the stream with a report at its byte offset, since nothing after it can be framed.
#include "core/base/Result.h"
#include "core/rfid/TagReads.h"
#include "core/tasks/TaskContext.h"

#include <filesystem>
#include <string_view>

namespace scantag::rfid {

Result<ReadLog> parseLlrpCapture(std::string_view bytes, const std::filesystem::path& file, const TaskContext& ctx = {});

// 0.95 when the head starts with a plausible LLRP message header (version 1 or 2, a known
// message type, length >= 10), else 0.
double llrpConfidence(const std::filesystem::path& file, std::string_view head);

// "RO_ACCESS_REPORT", "READER_EVENT_NOTIFICATION", ... or "message type N".
std::string llrpMessageName(int type);

} // namespace scantag::rfid
