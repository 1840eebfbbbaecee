#pragma once
// The sphere targets of our surveys: 145 mm spheres on wall brackets or stands. Their radius is
// the default of the target fit and the proposals (parameter target_fit.target_radius_m) and the
// radius the simulator gives its targets; it is written here only, so those cannot disagree.
namespace scantag {

inline constexpr double kSphereTargetRadiusM = 0.0725;

} // namespace scantag
