#pragma once
// A registration target drawn in the 3D view: a picked target's fitted centre, an outlier among them,
// or an automatic proposal waiting for the operator. Distinct from the RFID markers (Marker.h).
#include <Eigen/Core>

#include <QString>

namespace scantag::widgets {

struct TargetGlyph {
    enum class Kind { Target, Flagged, Proposal };
    Eigen::Vector3d world = Eigen::Vector3d::Zero(); // world metres
    QString text;                                    // label, e.g. "T3"; empty: none
    Kind kind = Kind::Target;
};

} // namespace scantag::widgets
