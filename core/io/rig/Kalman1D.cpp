#include "core/io/rig/Kalman1D.h"

#include <cmath>
#include <stdexcept>

namespace scantag::io::rig {

Kalman1D::Kalman1D(double q, double r, double p0) : q_(q), r_(r), variance_(p0) {
    if (!(q >= 0 && r >= 0 && p0 >= 0 && std::isfinite(q) && std::isfinite(r) && std::isfinite(p0)))
        throw std::invalid_argument("Kalman1D: variances must be finite and >= 0");
}

void Kalman1D::predict(double prediction) {
    estimate_ = prediction;
    variance_ = variance_ + q_;
}

void Kalman1D::correct(double measurement) {
    const double s = variance_ + r_;
    // Both variances zero: nothing to weigh, so trust the prediction (K = 0) rather than divide by 0.
    gain_ = s > 0 ? variance_ / s : 0.0;
    estimate_ += gain_ * (measurement - estimate_);
    variance_ = (1.0 - gain_) * variance_;
}

} // namespace scantag::io::rig
