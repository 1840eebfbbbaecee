#include "core/sim/TargetPlate.h"

#include "core/sim/SimRandom.h"

#include <Eigen/Geometry>

#include <cmath>
#include <numbers>

namespace scantag::sim {

Cloud scanPlate(const PlateSpec& s, const PlateScanOptions& o) {
    Cloud c;
    const Eigen::Vector3d n = s.normal.normalized();
    const Eigen::Vector3d u0 = n.unitOrthogonal();
    const Eigen::Vector3d e1 = Eigen::AngleAxisd(s.inPlaneRotationRad, n) * u0, e2 = n.cross(e1);
    const double step = o.stepDeg * std::numbers::pi / 180;
    const double range = s.centre.norm();
    if (!(step > 0) || !(range > 0)) return c;
    // Enough of the grid to cover the plate even when it is seen obliquely.
    const int half = int(std::ceil(s.plateSideM / range / step)) + 2;
    const Eigen::Vector3d dir0 = s.centre / range;
    const double az0 = std::atan2(dir0.y(), dir0.x()), el0 = std::asin(dir0.z());
    for (int i = -half; i <= half; ++i)
        for (int j = -half; j <= half; ++j) {
            const double az = az0 + i * step, el = el0 + j * step;
            const Eigen::Vector3d ray(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
            const double cosInc = n.dot(ray);
            if (std::abs(cosInc) < 1e-6) continue;
            const double t = n.dot(s.centre) / cosInc;
            if (t <= 0) continue;
            const Eigen::Vector3d q = t * ray - s.centre;
            const double a = q.dot(e1), b = q.dot(e2);
            if (std::abs(a) > s.plateSideM / 2 || std::abs(b) > s.plateSideM / 2) continue;
            const bool bright = s.pattern == PlatePattern::Disc ? q.norm() < s.discRadiusM : (a >= 0) == (b >= 0);
            const double noise = o.rangeNoiseM * gaussianFromKey(hashKey(o.seed, std::uint64_t(i + half), std::uint64_t(j + half)));
            c.positions.push_back(((t + noise) * ray).cast<float>());
            c.intensity.push_back(float((bright ? s.brightAlbedo : s.darkAlbedo) * std::abs(cosInc)));
        }
    return c;
}

} // namespace scantag::sim
