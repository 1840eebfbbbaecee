#pragma once
// detectStructure: floor, ceiling, walls, openings and columns of one room from its registered
// scans, refined by the room's RFID tags (Valero et al. 2012 §5.1; Adan & Huber 2011).
// Stages: preprocess (merge, voxel grid, outliers), floor/ceiling, walls, occupancy labelling,
// openings, columns, tags, point use. Progress spans all stages; cancel is checked in each.
// Reentrant; scans and tags are read only.
// Errors: InvalidArgument (parameters), Degenerate (empty input, no floor/ceiling pair, no
// closed wall boundary: the message names the stage), Cancelled.
#include "core/base/Result.h"
#include "core/geometry/Scan.h"
#include "core/params/ParameterSet.h"
#include "core/rfid/TagRecord.h"
#include "core/structure/StructureParams.h"
#include "core/structure/StructureTypes.h"
#include "core/tasks/TaskContext.h"

#include <filesystem>
#include <span>

namespace scantag::structure {

Result<StructureResult> detectStructure(std::span<const Scan> scans, const StructureParams& params,
                                        std::span<const rfid::TagRecord> tags, const TaskContext& ctx = {});
Result<StructureResult> detectStructure(std::span<const Scan> scans, const ParameterSet& params,
                                        std::span<const rfid::TagRecord> tags, const TaskContext& ctx = {});

// The label image as an 8-bit RGB PNG, floor row at the bottom: empty white, occupied grey,
// occluded red, unseen black; openings outlined in blue. Errors: IoError naming the file.
Status writeLabelImagePng(const std::filesystem::path& file, const Wall& wall, std::span<const Opening> openings);

} // namespace scantag::structure
