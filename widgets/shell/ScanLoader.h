#pragma once
// loadScanInputs: what File > Open and the command line hand to a task. Each input is
//  - a scan file in any format the registry's importers read,
//  - a model.json, whose listed scans are read and given their world_from_scan, and whose tag
//    table (its optional "tags" entry) is read too, and whose "structure" section is passed on, or
//  - a folder: its model.json if it has one, otherwise every file in it with an extension an
//    importer claims, in name order.
// Qt-free and reentrant; runs on a worker thread. Progress spans all files. A file that fails is
// reported in `problems` (the message names the file) and the others still load. The only
// failure of the whole call is Error{Cancelled}, when ctx's stop is requested; then nothing is kept.
#include "core/base/Result.h"
#include "core/geometry/Scan.h"
#include "core/io/ImporterRegistry.h"
#include "core/model/StructureSection.h"
#include "core/rfid/TagRecord.h"
#include "core/tasks/TaskContext.h"

#include <filesystem>
#include <memory>
#include <vector>

namespace scantag::widgets {

// A model.json's tag table, as read (canonical CSV, checked row by row).
struct LoadedTagTable {
    std::filesystem::path file;
    std::vector<rfid::TagRecord> tags;
};

// A model.json's structure section, as read (label images stay files beside it).
struct LoadedStructure {
    std::filesystem::path modelFile;
    model::StructureSection section;
};

struct LoadedScans {
    std::vector<std::shared_ptr<const scantag::Scan>> scans;
    std::vector<LoadedTagTable> tagTables; // one per model.json with a readable "tags" entry
    std::vector<LoadedStructure> structures; // one per model.json with a "structure" section
    std::vector<Error> problems;
    std::vector<std::filesystem::path> openedInputs; // inputs that gave at least one scan, for Recent files
};

// `importers` must outlive the call (the application's registry lives for the whole run).
// `importParams`: importer parameter sets (e.g. "rig-rotating-platform"); a file whose importer's
// set has the same name is read with that set, every other file with its importer's defaults.
Result<LoadedScans> loadScanInputs(const std::vector<std::filesystem::path>& inputs, const io::ImporterRegistry& importers,
                                   const TaskContext& ctx, const std::vector<ParameterSet>& importParams = {});

} // namespace scantag::widgets
