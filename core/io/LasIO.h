#pragma once
// ASPRS LAS 1.0-1.4 reader (uncompressed only; there is no LASzip on Debian 12, so LAZ is refused
// with UnsupportedFormat rather than misread). Reentrant; no global state.
//
// What is read: point formats 0-10, every point as X/Y/Z int32 * scale + offset in double, stored
// in the Cloud as float relative to Cloud::origin (the first point rounded to whole metres once
// coordinates exceed 1 km, as the PLY reader does), so UTM-sized coordinates keep sub-millimetre
// precision. Intensity becomes float 0..1 (value / 65535) for every format. RGB (formats 2, 3, 5,
// 7, 8, 10) becomes 8 bits: taken as-is when no channel in the file exceeds 255 (writers that
// store 8-bit colour in the 16-bit fields), otherwise the high byte. Classification, returns, GPS
// time, scan angle, waveform packets and extra bytes are skipped (the Cloud has no field for them).
// The header's point record length is the stride, so extra bytes after the standard fields are
// skipped. LAS 1.4 uses the 64-bit point count (the legacy 32-bit count is only a fallback).
//
// What is checked: the header size for the version (227 / 235 / 375 bytes), the point data
// offset, every VLR fitting between the header and the point data, the declared point count
// against the bytes present (before anything is allocated), scale factors finite and non-zero.
// Not trusted: the header bounds. They are compared with the decoded points and a disagreement
// beyond one scale step is reported through ctx.warn, as are EVLRs that do not fit the file and
// inconsistent legacy / 64-bit counts (the points are still read).
//
// Errors (the message names "LAS reader", the file and the position, e.g.
// "LAS reader: a.las: point record 719 of 719 (byte 14607): the file ends at byte 14601"):
// NotFound / IoError from the file system; MalformedFile for broken structure; UnsupportedFormat
// for LAZ (point format bit 7 or 6 set, a "laszip encoded" VLR or a .laz extension), a LAS
// version other than 1.0-1.4 and point formats above 10; Cancelled when ctx.stop is requested
// (checked every 65,536 points). Progress is reported through ctx.progress.
#include "core/base/Result.h"
#include "core/io/ScanIO.h"
#include "core/tasks/TaskContext.h"

#include <filesystem>
#include <string_view>

namespace scantag::io {

// True when the bytes start with the LAS signature "LASF" (needs at least 4 bytes).
bool looksLikeLas(std::string_view firstBytes);

// One scan named after the file stem, sourceFile = file; ReadOutcome::format is
// "las-1.N-pfK", e.g. "las-1.2-pf3". A file that legitimately holds no points gives one empty scan.
Result<ReadOutcome> readLas(const std::filesystem::path& file, const TaskContext& ctx = {});

// The same for bytes already in memory; `nameForMessages` names the scan and the file in errors
// (and its .laz extension marks the bytes as compressed).
Result<ReadOutcome> parseLasBytes(std::string_view bytes, const std::filesystem::path& nameForMessages,
                                  const TaskContext& ctx = {});

} // namespace scantag::io
