#include "core/sim/SimulationOutputs.h"

#include "core/sim/RayCaster.h"
#include "core/sim/SimRandom.h"
#include "core/sim/TextFormat.h"

#include <sstream>

namespace scantag::sim {

bool targetVisible(const SceneSpec& scene, std::size_t target, std::size_t scanner) {
    const RayCaster caster(scene.primitives);
    const TargetSpec& t = scene.targets.at(target);
    return caster.segmentClear(scene.scanners.at(scanner).worldFromScan.translation(), t.centre, t.id);
}

std::string picksCsv(const SceneSpec& scene, double pickNoiseM, std::uint64_t seed) {
    const RayCaster caster(scene.primitives);
    const std::uint64_t base = seed ? seed : scene.options.seed;
    std::ostringstream out;
    out << kPicksCsvHeader << '\n';
    for (std::size_t ti = 0; ti < scene.targets.size(); ++ti) {
        const TargetSpec& t = scene.targets[ti];
        for (std::size_t k = 0; k < scene.scanners.size(); ++k) {
            const ScannerSpec& s = scene.scanners[k];
            if (!caster.segmentClear(s.worldFromScan.translation(), t.centre, t.id)) continue;
            Eigen::Vector3d local = s.worldFromScan.inverse() * t.centre;
            if (pickNoiseM > 0)
                for (int a = 0; a < 3; ++a)
                    local[a] += pickNoiseM * gaussianFromKey(hashKey(base, 0x9e37 + ti, k, std::uint64_t(a)));
            out << t.id << ',' << s.name << ',' << detail::exact(local.x()) << ',' << detail::exact(local.y()) << ','
                << detail::exact(local.z()) << '\n';
        }
    }
    return out.str();
}

} // namespace scantag::sim
