#pragma once
// ProjectManifest: the scan list of a project's model.json
//   {"schema":"scantag.model/1","scans":[{"name","file","points","world_from_scan":[16 row-major]}],...}
// Only the scan list is read here; other keys are left to their owners. Qt-free so it can move to
// core. Reentrant.
// readProjectManifest() fails (NotFound, IoError, MalformedFile, UnsupportedFormat) only when the
// file as a whole is unusable; a bad scan entry is reported in `problems` and skipped, so one
// broken entry never drops the others.
#include "core/base/Result.h"

#include <Eigen/Geometry>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace scantag::widgets {

struct ProjectScanEntry {
    std::string name;                             // the entry's name, or the file's stem
    std::filesystem::path file;                   // absolute or relative to the model.json's folder, resolved
    std::optional<std::size_t> points;            // as recorded, to cross-check after loading
    std::optional<Eigen::Isometry3d> worldFromScan;
};

struct ProjectManifest {
    std::filesystem::path modelFile;
    std::vector<ProjectScanEntry> scans;
    std::vector<Error> problems;
};

inline constexpr const char* kModelSchema = "scantag.model/1";

// `path` is a model.json or a folder containing one.
Result<ProjectManifest> readProjectManifest(const std::filesystem::path& path);

} // namespace scantag::widgets
