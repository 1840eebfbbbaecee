#pragma once
// The least-variance direction of a point neighbourhood: the k-NN PCA normal shared by the
// registration's normals (ICP, snapping, proposals) and the structure stage's outlier filter.
#include <Eigen/Core>
#include <Eigen/Eigenvalues>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace scantag {

// Unit normal of pts[idx[0..n)], unoriented (the caller picks the sign); zero with fewer than 3
// points. Accumulated in double: neighbourhoods far from the cloud origin keep their precision.
inline Eigen::Vector3f pcaNormal(const std::vector<Eigen::Vector3f>& pts, const std::uint32_t* idx, std::size_t n) {
    if (n < 3) return Eigen::Vector3f::Zero();
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (std::size_t a = 0; a < n; ++a) mean += pts[idx[a]].cast<double>();
    mean /= double(n);
    Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
    for (std::size_t a = 0; a < n; ++a) {
        const Eigen::Vector3d d = pts[idx[a]].cast<double>() - mean;
        cov.noalias() += d * d.transpose();
    }
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es;
    es.computeDirect(cov);
    return es.eigenvectors().col(0).cast<float>();
}

} // namespace scantag
