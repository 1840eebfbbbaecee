#include "core/sim/SceneGenerator.h"

#include "core/sim/SceneDraft.h"

namespace scantag::sim {

std::string_view toString(RoomLayout layout) {
    switch (layout) {
    case RoomLayout::Rectangular: return "rect";
    case RoomLayout::LShaped: return "L";
    case RoomLayout::Skewed: return "skew";
    }
    return "rect";
}

std::string_view toString(OpeningType type) {
    switch (type) {
    case OpeningType::Door: return "door";
    case OpeningType::Window: return "window";
    case OpeningType::Hole: return "hole";
    }
    return "hole";
}

Result<RoomLayout> parseLayout(const std::string& text) {
    if (text == "rect") return RoomLayout::Rectangular;
    if (text == "L") return RoomLayout::LShaped;
    if (text == "skew") return RoomLayout::Skewed;
    return makeError(ErrorCode::InvalidArgument, "scene generator: layout '" + text + "' is not one of rect, L, skew");
}

Result<SceneSpec> makeScene(const SceneOptions& options) {
    if (options.scannerCount < 2 || options.scannerCount > 4)
        return makeError(ErrorCode::InvalidArgument, "scene generator: scanner count " +
                                                         std::to_string(options.scannerCount) + " is outside 2..4");
    if (options.targetCount < 4 || options.targetCount > 8)
        return makeError(ErrorCode::InvalidArgument, "scene generator: target count " +
                                                         std::to_string(options.targetCount) + " is outside 4..8");
    detail::SceneDraft draft(options);
    detail::buildShell(draft);
    if (options.moldings) detail::addMoldings(draft);
    if (Status st = detail::placeScanners(draft); !st) return st.error();
    if (Status st = detail::furnish(draft); !st) return st.error();
    if (Status st = detail::placeTargets(draft); !st) return st.error();
    detail::assignTags(draft);
    return std::move(draft.spec);
}

} // namespace scantag::sim
