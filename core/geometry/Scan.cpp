#include "core/geometry/Scan.h"

#include <cmath>

namespace scantag {

std::array<double, 16> toRowMajor(const Eigen::Isometry3d& pose) {
    std::array<double, 16> out{};
    const Eigen::Matrix4d m = pose.matrix();
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) out[std::size_t(r * 4 + c)] = m(r, c);
    return out;
}

Result<Eigen::Isometry3d> fromRowMajor(const std::array<double, 16>& v, const std::string& subject) {
    Eigen::Matrix4d m;
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) m(r, c) = v[std::size_t(r * 4 + c)];
    if (!m.allFinite()) return makeError(ErrorCode::InvalidArgument, subject + ": pose has non-finite entries");
    if (std::abs(m(3, 0)) + std::abs(m(3, 1)) + std::abs(m(3, 2)) > 1e-9 || std::abs(m(3, 3) - 1.0) > 1e-9)
        return makeError(ErrorCode::InvalidArgument, subject + ": pose's last row is not 0 0 0 1");
    const Eigen::Matrix3d r = m.topLeftCorner<3, 3>();
    if ((r.transpose() * r - Eigen::Matrix3d::Identity()).norm() > 1e-6 || std::abs(r.determinant() - 1.0) > 1e-6)
        return makeError(ErrorCode::InvalidArgument, subject + ": pose's rotation is not orthonormal");
    Eigen::Isometry3d iso = Eigen::Isometry3d::Identity();
    iso.linear() = r;
    iso.translation() = m.topRightCorner<3, 1>();
    return iso;
}

} // namespace scantag
