#pragma once
// The structure stage's part of model.json ("structure", docs/formats/model-json.md): what
// detectStructure found, minus the point cloud and the label images (those are written beside
// model.json as PNG files and named here).
#include "core/structure/StructureTypes.h"

#include <map>
#include <string>
#include <vector>

namespace scantag::model {

struct StructureSection {
    structure::HorizontalPlane floor, ceiling;
    std::vector<Eigen::Vector2d> polygon;
    std::vector<structure::Wall> walls;           // labels left empty
    std::vector<structure::Opening> openings;
    std::vector<structure::Molding> moldings;
    std::vector<structure::Column> columns;
    std::vector<structure::TagOutcome> tags;
    std::map<std::string, std::string> labelImages; // wall id -> PNG path relative to model.json
    std::map<std::string, std::size_t> pointUse;   // "floor", "wall", ... -> points of the merged cloud
};

// Everything but the cloud and the label cells.
StructureSection sectionOf(const structure::StructureResult& result);

} // namespace scantag::model
