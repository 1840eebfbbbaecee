#pragma once
// What a click in the 3D view hit: a point of one of the scans the view was given.
#include <Eigen/Core>

#include <cstddef>

namespace scantag::widgets {

struct PickResult {
    int scanIndex = -1;          // index into the vector passed to PointCloudView::setScans
    std::size_t pointIndex = 0;  // index into that scan's cloud
    Eigen::Vector3d world = Eigen::Vector3d::Zero(); // the point in world metres, as displayed (pose applied)
};

} // namespace scantag::widgets
