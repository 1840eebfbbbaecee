#pragma once
// Plain-text point readers: Leica PTS, XYZ, TXT and CSV. Reentrant; errors name the reader
// ("ASCII point reader"), the file, the line and the problem. Numbers are parsed with
// std::from_chars, so the C/C++ locale never matters (the decimal point is always '.').
//
// Layout, decided from the first lines:
// - Separator: ';' if the first data line has one, else ',' if it has one, else blanks. Blanks
//   (space, tab) around any separator are ignored, so "1, 2, 3" reads; CRLF and blank lines too.
// - PTS count line: a first line holding a single integer followed by point lines. The count is
//   checked against the points found (a mismatch is reported through ctx.warn, not an error).
// - Header line: a first line with any token that is not a number. Names (quotes, a leading "//"
//   as CloudCompare writes, blanks and case ignored): x y z; intensity i inten scalar_intensity
//   reflectance; r red, g green, b blue (all three or none); nx ny nz or normal_x ...; any other
//   column is read past. A header without x, y and z, or naming one of them twice, is
//   MalformedFile naming the header line.
// - Without a header the column count of the first data line decides: 3 = x y z, 4 = x y z i,
//   6 = x y z r g b, 7 = x y z i r g b; 5 or 8+ columns read x y z and ignore the rest
//   (ctx.warn); fewer than 3 is MalformedFile (e.g. angle,distance polar logs are not points).
// - Every data line must have that column count. Malformed lines are skipped and reported with
//   ctx.warn (their number and the first one's line), unless more than half of the non-blank
//   lines are bad: then MalformedFile naming the first bad line. Non-finite x y z drop the point.
// Values: colour 0..255 rounded and clamped to 8 bits. Intensity ends in 0..1: PTS intensity is
// Leica's -2048..2047, mapped by (i + 2048) / 4095. Other files keep it as is when it already lies
// in 0..1; otherwise it is divided by the smallest of 255, 4095 or 65535 that bounds a
// non-negative range (the sensor's bit depth), or mapped min..max to 0..1 when it goes negative or
// past 65535.
// Large coordinates (UTM) keep precision through Cloud::origin (the first point, rounded to metres,
// once coordinates exceed 1 km). The scan is named after the file stem; one scan per file.
// Inputs over 1 MiB are parsed on two threads in two halves split at a line boundary; the result is
// identical to a single-threaded parse. Progress and log sinks are only called on the calling
// thread.
// Formats reported: "pts" (a .pts extension or a count line), else "csv", "txt" or "xyz" by
// extension ("xyz" for any other extension).
#include "core/io/ScanIO.h"

#include <filesystem>
#include <string_view>

namespace scantag::io {

// NotFound / IoError from reading the file, then as parseAsciiPointsBytes.
Result<ReadOutcome> readAsciiPoints(const std::filesystem::path& file, const TaskContext& ctx = {});

// `nameForMessages` chooses the format by extension, names the scan and appears in messages; it is
// not opened. MalformedFile for content that is not a point table, Cancelled when ctx.stop is
// requested (checked every ~64k lines).
Result<ReadOutcome> parseAsciiPointsBytes(std::string_view bytes, const std::filesystem::path& nameForMessages,
                                          const TaskContext& ctx = {});

} // namespace scantag::io
