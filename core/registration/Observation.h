#pragma once
// One target centre as observed in one scan, in that scan's local frame (metres): the unit that the
// network adjustment, the QA and the report work on. `scan` indexes the caller's scan list.
#include <Eigen/Core>

#include <string>
#include <vector>

namespace scantag::registration {

struct Observation {
    std::size_t scan = 0;
    std::string target;
    Eigen::Vector3d local = Eigen::Vector3d::Zero();
    bool excluded = false; // left out of every solve (operator's exclusion or an accepted outlier flag)
};

} // namespace scantag::registration
