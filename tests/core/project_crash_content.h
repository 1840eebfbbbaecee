#pragma once
// The content the crash-test child saves as generation g, and the parent expects back: two
// scans whose points depend on g, so a mixed-up save shows up as wrong points.
#include "test_project_common.h"

namespace scantag::project::testing {

inline constexpr std::size_t kCrashScanPoints = 400000;

// Generation g: a fixed base whose points are shifted by g (cheap, so the child spends its
// time saving, not generating), plus rows that name g.
inline ProjectContent crashContent(std::uint64_t g) {
    static const std::vector<Scan> base{syntheticScan("left", kCrashScanPoints, 1),
                                        syntheticScan("right", kCrashScanPoints + 333, 2)};
    ProjectContent c;
    c.metadata["generation"] = std::to_string(g);
    for (Scan s : base) {
        for (auto& p : s.cloud.positions) p.x() += float(g % 1000) * 0.25f;
        s.cloud.intensity[g % s.cloud.size()] = float(g);
        c.scans.push_back(std::make_shared<const Scan>(std::move(s)));
    }
    c.sourceChecksums["left"] = "xxh64:" + std::to_string(g);
    c.elements = {{std::int64_t(g), "wall", "{\"generation\":" + std::to_string(g) + "}"}};
    c.targets = {{"T1", "gen " + std::to_string(g), g % 2 == 0}};
    c.undoCheckpoints = {{std::int64_t(g), "Save " + std::to_string(g), std::string(g % 50, 'u')}};
    return c;
}

} // namespace scantag::project::testing
