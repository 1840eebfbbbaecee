#pragma once
// Reading and writing scan files. Until the import issue turns readers into plugins, this is the
// one entry point: it picks the reader from the extension and the file's first bytes.
// All functions are reentrant. Errors name the reader, the file and the position of the problem.
#include "core/base/Result.h"
#include "core/geometry/Scan.h"
#include "core/tasks/TaskContext.h"

#include <filesystem>
#include <string>
#include <vector>

namespace scantag::io {

struct ReadOutcome {
    std::string format; // "ply-binary-le", "ply-ascii", "ptx", ...
    std::vector<Scan> scans;
};

// Reads any supported scan file (PLY, PTX for now).
Result<ReadOutcome> readScanFile(const std::filesystem::path& file, const TaskContext& ctx = {});

// PLY: vertices x y z (float), optional intensity (float), red green blue (uchar),
// nx ny nz (float). An organised grid is stored as int properties row, col plus a header comment
// "scantag_grid ROWS COLS"; the scanner origin as "scantag_scanner_origin X Y Z" and the cloud's
// double origin offset as "scantag_origin X Y Z". Other PLY writers' files read fine without them.
Status writePly(const std::filesystem::path& file, const Scan& scan, bool binary = true, const TaskContext& ctx = {});
Result<ReadOutcome> readPly(const std::filesystem::path& file, const TaskContext& ctx = {});

// PTX (Leica ASCII): one or more scans; per scan cols, rows, scanner position, 3 axes, 4x4
// transform, then cols*rows lines "x y z i [r g b]" column-major. "0 0 0" is no return.
// The writer puts the scan's world_from_scan in the header; the reader applies it as the pose.
Status writePtx(const std::filesystem::path& file, const std::vector<const Scan*>& scans, const TaskContext& ctx = {});
Result<ReadOutcome> readPtx(const std::filesystem::path& file, const TaskContext& ctx = {});

} // namespace scantag::io
