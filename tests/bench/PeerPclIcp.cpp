#include "PeerPclIcp.h"

#include <pcl/features/normal_3d_omp.h>
#include <pcl/point_types.h>
#include <pcl/registration/icp.h>

#include <chrono>

namespace scantag::bench {

namespace {
pcl::PointCloud<pcl::PointNormal>::Ptr toPcl(const Cloud& c) {
    auto out = std::make_shared<pcl::PointCloud<pcl::PointNormal>>();
    out->resize(c.size());
    for (std::size_t i = 0; i < c.size(); ++i) {
        const Eigen::Vector3f p = (c.origin + c.positions[i].cast<double>()).cast<float>();
        auto& q = (*out)[i];
        q.x = p.x(); q.y = p.y(); q.z = p.z();
        q.normal_x = q.normal_y = q.normal_z = 0;
    }
    return out;
}
double since(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}
} // namespace

PclIcpRun pclPointToPlaneIcp(const Cloud& source, const Cloud& target, const Eigen::Vector3d& viewpoint,
                             const Eigen::Isometry3d& init, double maxCorrespondenceM, int iterations, int normalNeighbours,
                             int threads) {
    PclIcpRun run;
    auto src = toPcl(source);
    auto tgt = toPcl(target);
    auto t0 = std::chrono::steady_clock::now();
    {
        pcl::NormalEstimationOMP<pcl::PointNormal, pcl::PointNormal> ne(threads);
        ne.setInputCloud(tgt);
        ne.setKSearch(normalNeighbours);
        ne.setViewPoint(float(viewpoint.x()), float(viewpoint.y()), float(viewpoint.z()));
        pcl::PointCloud<pcl::PointNormal> withNormals;
        ne.compute(withNormals); // fills normals (and curvature) only; xyz copied from the input
        for (std::size_t i = 0; i < tgt->size(); ++i) {
            (*tgt)[i].normal_x = withNormals[i].normal_x;
            (*tgt)[i].normal_y = withNormals[i].normal_y;
            (*tgt)[i].normal_z = withNormals[i].normal_z;
        }
        // Points whose neighbourhood gave no normal (NaN) cannot be a point-to-plane target.
        pcl::PointCloud<pcl::PointNormal>::Ptr finite = std::make_shared<pcl::PointCloud<pcl::PointNormal>>();
        finite->reserve(tgt->size());
        for (const auto& p : *tgt)
            if (std::isfinite(p.normal_x)) finite->push_back(p);
        tgt = finite;
    }
    run.normalsS = since(t0);
    t0 = std::chrono::steady_clock::now();
    pcl::IterativeClosestPointWithNormals<pcl::PointNormal, pcl::PointNormal> icp;
    icp.setInputSource(src);
    icp.setInputTarget(tgt);
    icp.setMaxCorrespondenceDistance(maxCorrespondenceM);
    icp.setMaximumIterations(iterations);
    icp.setTransformationEpsilon(1e-12); // run the iteration limit, as the other two do
    icp.setEuclideanFitnessEpsilon(1e-12);
    pcl::PointCloud<pcl::PointNormal> aligned;
    icp.align(aligned, init.matrix().cast<float>());
    run.icpS = since(t0);
    run.targetFromSource.matrix() = icp.getFinalTransformation().cast<double>();
    run.converged = icp.hasConverged();
    run.fitnessScore = icp.getFitnessScore(maxCorrespondenceM);
    return run;
}

} // namespace scantag::bench
