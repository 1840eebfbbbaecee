#pragma once
// The PLY and PTX readers and writers, and ReadOutcome. The application reads scans through
// io::ImporterRegistry (core/io/ImporterRegistry.h, filled with every format by the plugin host);
// readScanFile/readScanBytes below are that registry with the built-in importers, for tools and
// tests. All functions are reentrant. Errors name the reader, the file and the position of the problem.
#include "core/base/Result.h"
#include "core/geometry/Scan.h"
#include "core/tasks/TaskContext.h"

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace scantag::io {

struct ReadOutcome {
    std::string format; // "ply-binary-le", "ply-binary-be", "ply-ascii", "ptx"
    std::vector<Scan> scans;
};

// Reads any scan file a built-in importer reads (PLY, PTX, E57, LAS, PCD, ASCII points, rig logs;
// see builtinImporters()). Every returned Scan has sourceFile = file and
// a cloud that passes validate(). NotFound for a missing path, IoError for a directory or a refused
// read, UnsupportedFormat for an unknown extension without PLY magic, MalformedFile for broken
// content, Cancelled when ctx.stop is requested (checked every ~64k points).
Result<ReadOutcome> readScanFile(const std::filesystem::path& file, const TaskContext& ctx = {});

// The same for a file already in memory (an archive member, a download, a test buffer): `file` is
// only used to choose the reader by extension, to name the scans and in messages.
Result<ReadOutcome> readScanBytes(std::string_view bytes, const std::filesystem::path& file, const TaskContext& ctx = {});

// PLY: vertices x y z (float), optional intensity (float), red green blue (uchar),
// nx ny nz (float). An organised grid is stored as int properties row, col plus a header comment
// "scantag_grid ROWS COLS"; the scanner origin as "scantag_scanner_origin X Y Z" and the cloud's
// double origin offset as "scantag_origin X Y Z"; a non-identity pose as
// "scantag_world_from_scan" + 16 numbers (row-major). Other PLY writers' files read fine without them.
// Writer: binary little endian or ASCII, numbers that read back exactly; the scan name is not
// stored (the reader names scans after the file stem). Writes "<file>.partial" and renames it, so a
// failed or cancelled write leaves no half file. InvalidArgument if the cloud fails validate().
// Reader: ascii / binary_little_endian / binary_big_endian, every PLY scalar type and its sized
// alias for every property; x y z of any type (doubles keep precision through the cloud origin: the
// first point rounded to metres once coordinates exceed 1 km); intensity also as scalar_intensity;
// colour also as diffuse_red..., 16-bit colour scaled to 8 bits; normals also as normal_x...;
// other properties, other elements and list properties are walked and checked, not trusted.
// Vertices with non-finite coordinates are dropped (reported through ctx.warn).
Status writePly(const std::filesystem::path& file, const Scan& scan, bool binary = true, const TaskContext& ctx = {});
Result<ReadOutcome> readPly(const std::filesystem::path& file, const TaskContext& ctx = {});

// PTX (Leica ASCII): one or more scans; per scan cols, rows, scanner position, 3 axes, 4x4
// transform, then cols*rows lines "x y z i [r g b]" column-major. "0 0 0" is no return.
// The writer puts the scan's world_from_scan in the header; the reader applies it as the pose.
// Conventions (as PDAL and Cyclone): the transform lines are the transpose of the column-vector
// matrix, so the translation is the LAST line and lines 1..3 are the images of the scan axes.
// Points are in the scanner's frame; the header's scanner position is in world coordinates and
// is converted to Scan::scannerOrigin (scan frame). A non-rigid transform (e.g. a scale) is split:
// its rotation and translation become the pose, its stretch is applied to the points (ctx.warn).
// Grid: file line k of a scan is column k / rows, row k % rows; row 0 is the first point of each
// column as stored (in pumpA_from_e57.ptx, the lowest elevation). Missing cells are
// "0 0 0 ..." lines (also accepted shortened to "0 0 0"); a real point exactly at the scanner
// origin is therefore indistinguishable from no return. Scans of a multi-scan file are named
// "<stem>_1", "<stem>_2", ...; a single scan is named "<stem>". CRLF and blank lines are accepted.
// Writer: organised clouds as their grid, unorganised ones as a 1-row grid in storage order;
// coordinates with 6 decimals (1 µm), intensity with 6 decimals (0.5 when the cloud has none),
// rgb when present, the pose as shortest round-trip doubles, so readPtx(writePtx(s)) gives the
// same pose to 1e-9 and points to float precision. Normals are not stored (PTX has none).
Status writePtx(const std::filesystem::path& file, const std::vector<const Scan*>& scans, const TaskContext& ctx = {});
Result<ReadOutcome> readPtx(const std::filesystem::path& file, const TaskContext& ctx = {});

} // namespace scantag::io
