#include "core/geometry/Pose2DTrack.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace scantag {

double wrapAngle(double rad) {
    constexpr double kTwoPi = 2 * std::numbers::pi;
    double w = std::remainder(rad, kTwoPi); // [-pi, pi]
    if (w <= -std::numbers::pi) w += kTwoPi;
    return w;
}

std::optional<Pose2D> interpolatePose(std::span<const Pose2D> track, double tS) {
    if (track.empty() || !(tS >= track.front().tS && tS <= track.back().tS)) return std::nullopt;
    // First pose strictly after tS; the segment is [it - 1, it].
    auto it = std::upper_bound(track.begin(), track.end(), tS, [](double t, const Pose2D& p) { return t < p.tS; });
    if (it == track.end()) {
        Pose2D last = track.back();
        last.thetaRad = wrapAngle(last.thetaRad);
        return last;
    }
    const Pose2D& a = *(it - 1);
    const Pose2D& b = *it;
    const double f = (tS - a.tS) / (b.tS - a.tS);
    Pose2D p;
    p.tS = tS;
    p.xM = a.xM + f * (b.xM - a.xM);
    p.yM = a.yM + f * (b.yM - a.yM);
    // Interpolating the raw numbers would swing the long way round when the heading crosses +-pi.
    p.thetaRad = wrapAngle(a.thetaRad + f * wrapAngle(b.thetaRad - a.thetaRad));
    return p;
}

} // namespace scantag
