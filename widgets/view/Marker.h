#pragma once
// A labelled point the 3D view draws over the clouds, e.g. an RFID-located inventory item.
#include <Eigen/Core>

#include <QString>

namespace scantag::widgets {

struct Marker {
    QString id;                                      // the caller's key (the tag's EPC); reported back by markerPicked
    Eigen::Vector3d world = Eigen::Vector3d::Zero(); // world metres
    QString text;                                    // the label drawn next to it (may hold a line break)
    QString detail;                                  // drawn instead of text while highlighted; empty: text
};

} // namespace scantag::widgets
