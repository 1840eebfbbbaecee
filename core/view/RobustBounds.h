#pragma once
// The box holding the bulk of a cloud, for framing the camera: per axis the lowFraction and
// highFraction quantiles (sampled, see robustRange) widened by 10 % of their span and clipped to
// the true bounds, so the few points seen far away through a
// window or an open door do not shrink the room to a dot. In the cloud's frame, origin applied.
// Empty cloud: an empty box. Pure and reentrant.
#include "core/geometry/Cloud.h"

namespace scantag::view {

Eigen::AlignedBox3d robustBounds(const Cloud& cloud, double lowFraction = 0.03, double highFraction = 0.97);

} // namespace scantag::view
