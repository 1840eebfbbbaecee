#pragma once
// PCD (PCL's Point Cloud Data) reader, versions 0.7 and 0.6 of the header.
// Reentrant; no shared state. Errors name the reader ("PCD reader"), the file, the header line or
// the byte offset, and the problem.
//
// Header: FIELDS, SIZE, TYPE, WIDTH and DATA are required; COUNT defaults to 1 per field, HEIGHT to
// 1, POINTS to WIDTH*HEIGHT (and must equal it when given), VIEWPOINT to identity. Keywords are
// case-sensitive as PCL writes them; '#' lines are comments. A missing or broken header is
// MalformedFile naming the line.
// DATA ascii (separators: blanks or commas), binary (packed records, little endian) and
// binary_compressed (uint32 compressed size, uint32 raw size, LZF stream of the fields stored as
// planes: all x, then all y, ...). Types F (4, 8 bytes), U and I (1, 2, 4, 8 bytes).
// Fields used (names case-insensitive): x y z; intensity (as stored, no rescaling); rgb (packed
// into the bits of a float, PCL's PointXYZRGB) and rgba (uint32, PointXYZRGBA) -> 8-bit RGB;
// without those, three separate channels r g b (or red green blue) of any type: 8-bit and float
// values taken as 0..255 (rounded, clamped), 16-bit integers scaled by 255/65535; normal_x
// normal_y normal_z. Every other field (curvature, label, COUNT > 1 descriptors, ...) is
// skipped by its declared size. Fields used must have COUNT 1.
// Organised clouds (HEIGHT > 1) get a GridLayout rows = HEIGHT, cols = WIDTH, point i of the file
// in row i / WIDTH, column i % WIDTH; points with a non-finite x, y or z are invalid cells and are
// not stored. In unorganised clouds such points are dropped (reported through ctx.warn).
// VIEWPOINT tx ty tz qw qx qy qz is PCL's sensor acquisition pose (sensor_origin_,
// sensor_orientation_): the points are in the sensor's frame and this pose maps them into the
// file's common frame, so it becomes Scan::worldFromScan (quaternion normalised; a zero quaternion
// is MalformedFile) and Scan::scannerOrigin is the scan frame's origin (0 0 0).
// Large coordinates (UTM) keep precision through Cloud::origin (the first valid point, rounded to
// metres, once coordinates exceed 1 km). The scan is named after the file stem.
// Untrusted counts are checked against the bytes present before anything is allocated.
// Formats reported: "pcd-ascii", "pcd-binary", "pcd-binary-compressed".
#include "core/io/ScanIO.h"

#include <filesystem>
#include <string_view>

namespace scantag::io {

// True when the bytes start like a PCD header: comment lines (PCL writes "# .PCD v0.7 ...") and
// then a VERSION or FIELDS line. Cheap; looks at most at the first few hundred bytes.
bool looksLikePcd(std::string_view firstBytes);

// NotFound / IoError from reading the file, then as parsePcdBytes.
Result<ReadOutcome> readPcd(const std::filesystem::path& file, const TaskContext& ctx = {});

// `nameForMessages` names the scan (its stem) and appears in messages; it is not opened.
// MalformedFile for broken content, UnsupportedFormat for a variant we do not decode (e.g. DATA
// binary with a field type F of size 2), Cancelled when ctx.stop is requested (checked every ~64k
// points).
Result<ReadOutcome> parsePcdBytes(std::string_view bytes, const std::filesystem::path& nameForMessages, const TaskContext& ctx = {});

} // namespace scantag::io
