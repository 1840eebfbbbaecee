// libFuzzer entry for poses.json (docs/formats/registration-report.md), which `detect --poses`
// reads. A pose the reader returns must be rigid and finite, since every later stage trusts it.
#include "core/registration/PosesFile.h"

#include <cstdint>
#include <cstdlib>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace scantag::registration;
    const std::string text(reinterpret_cast<const char*>(data), size);
    auto poses = parsePosesJson(text, "fuzz.json");
    if (!poses) return 0;
    for (const PoseEntry& p : *poses) {
        if (p.name.empty()) std::abort();
        if (!p.worldFromScan) continue;
        const Eigen::Matrix4d m = p.worldFromScan->matrix();
        if (!m.allFinite()) std::abort();
        if (std::abs(p.worldFromScan->linear().determinant() - 1) > 1e-5) std::abort();
    }
    return 0;
}
