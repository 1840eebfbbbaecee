#pragma once
// Internal: the stages of detectStructure, each testable on its own. No OpenCV types here.
#include "core/base/Result.h"
#include "core/rfid/TagRecord.h"
#include "core/structure/Preprocess.h"
#include "core/structure/StructureParams.h"
#include "core/structure/StructureTypes.h"
#include "core/tasks/TaskContext.h"

#include <span>

namespace scantag::structure::detail {

// Stage 2: floor and ceiling from the z histogram, refined by least squares. The ceiling is the
// strongest plane above the scanners, the floor the strongest below them (the scanners stand in
// the room); without usable scanner heights, the strongest pair a storey apart.
Status detectFloorCeiling(const Cloud& cloud, const std::vector<Eigen::Vector3d>& scanners, const StructureParams& p,
                          StructureResult& out);
// After the walls: the floor again from the points inside the room polygon only, so ground seen
// through a window can never outweigh a floor hidden by furniture. Returns true if it moved by
// more than plane_band_m (the walls are then fitted again).
bool refineFloorInside(const Cloud& cloud, const std::vector<Eigen::Vector3d>& scanners, const StructureParams& p,
                       StructureResult& out);

// Stage 3: room polygon and wall planes (fills polygon and walls; walls without labels yet).
// Also returns the column footprints found as islands of the top view, in world metres.
struct TopViewIsland {
    std::vector<Eigen::Vector2d> outline; // pixel-centre outline of the blob, world metres
};
Status detectWalls(const MergedCloud& merged, const StructureParams& p, StructureResult& out, std::vector<TopViewIsland>& islands,
                   const TaskContext& ctx);

// Distance from p to the polygon's boundary, negative outside (polygon counter-clockwise).
double signedDistanceInside(const std::vector<Eigen::Vector2d>& polygon, const Eigen::Vector2d& p);

// Stage 4: occupancy label images by casting a ray from every contributing scanner to every point.
// Per wall and cell, beside the label: the mean distance behind the plane of the returns seen
// through the cell (0 where none) and the counts of rays ending on the plane and going through,
// which place an opening's edge inside its boundary cell.
struct WallEvidence {
    std::vector<float> depthBehind;
    std::vector<std::uint32_t> onPlane, through;
};
Status labelWalls(const MergedCloud& merged, const StructureParams& p, StructureResult& out,
                  std::vector<WallEvidence>& evidence, const TaskContext& ctx);

// Stage 5: openings from the label images; columns from the islands.
Status detectOpenings(const StructureParams& p, const std::vector<WallEvidence>& evidence, StructureResult& out);
Status detectColumns(const Cloud& cloud, const std::vector<TopViewIsland>& islands, const StructureParams& p,
                     StructureResult& out);

// Stage 5a: the openings' firm edges moved onto their reveals, measured on the scans'
// full-resolution returns just behind each wall's face (OpeningEdges.cpp).
Status refineOpeningEdges(std::span<const Scan> scans, const StructureParams& p, StructureResult& out, const TaskContext& ctx);

// Stage 5b: skirting boards, crown moldings and architraves, as strips standing proud of the wall
// plane beside the floor, the ceiling and each opening, measured on the scans' full-resolution
// points (after the openings took their tags, so an architrave is looked for around the tagged
// rectangle).
Status detectMoldings(std::span<const Scan> scans, const StructureParams& p, StructureResult& out, const TaskContext& ctx);

// Stage 6: RFID refinement (see TagRefinement.cpp for the matching rules). Walls, openings,
// columns, floor and ceiling; moldings come after, as they are measured from the refined openings.
void refineWithTags(std::span<const rfid::TagRecord> tags, const StructureParams& p, StructureResult& out);
void refineMoldingsWithTags(std::span<const rfid::TagRecord> tags, const StructureParams& p, StructureResult& out);

// Stage 7: per-point use of the merged cloud.
void markUsedPoints(const StructureParams& p, StructureResult& out, int threads);

} // namespace scantag::structure::detail
