#pragma once
// loadScanInputs: what File > Open and the command line hand to a task. Each input is
//  - a scan file (PLY, PTX; read by scantag::io::readScanFile),
//  - a model.json, whose listed scans are read and given their world_from_scan, or
//  - a folder: its model.json if it has one, otherwise every .ply/.ptx in it, in name order.
// Qt-free and reentrant; runs on a worker thread. Progress spans all files. A file that fails is
// reported in `problems` (the message names the file) and the others still load. The only
// failure of the whole call is Error{Cancelled}, when ctx's stop is requested; then nothing is kept.
#include "core/base/Result.h"
#include "core/geometry/Scan.h"
#include "core/tasks/TaskContext.h"

#include <filesystem>
#include <memory>
#include <vector>

namespace scantag::widgets {

struct LoadedScans {
    std::vector<std::shared_ptr<const scantag::Scan>> scans;
    std::vector<Error> problems;
    std::vector<std::filesystem::path> openedInputs; // inputs that gave at least one scan, for Recent files
};

Result<LoadedScans> loadScanInputs(const std::vector<std::filesystem::path>& inputs, const TaskContext& ctx);

} // namespace scantag::widgets
