#pragma once
// The known scene the view tests render: scan 0 a 2 x 2 m floor at z = 0 (x, y in -1..1), red
// for x < 0 and blue for x > 0; scan 1 a green wall at y = 1 (x in -1..1, z in 0..1). Points on a
// 5 mm grid at cell centres, so no point lies exactly on x = 0. With an origin, the same shapes
// sit at origin + (those coordinates) in the world (identity pose), e.g. georeferenced.
#include "core/geometry/Scan.h"

#include <QImage>
#include <QPoint>

#include <functional>
#include <memory>

namespace scantag::test {

constexpr double kSpacingM = 0.005;

std::shared_ptr<const Scan> makeFloor(const Eigen::Vector3d& origin = Eigen::Vector3d::Zero());
std::shared_ptr<const Scan> makeWall(const Eigen::Vector3d& origin = Eigen::Vector3d::Zero());
// n points on a 1 x 1 m square grid at z = 0, intensity only (for LOD and timing).
std::shared_ptr<const Scan> makeGridCloud(std::size_t n);

// Fraction of the (2r+1)^2 pixels around `centre` for which `match` holds; 0 outside the image.
double fractionMatching(const QImage& img, QPoint centre, int r, const std::function<bool(QRgb)>& match);

bool isRed(QRgb c);
bool isBlue(QRgb c);
bool isGreen(QRgb c);
bool isBackground(QRgb c);
// Every channel within tol of (r, g, b).
bool isNear(QRgb c, int r, int g, int b, int tol = 12);

} // namespace scantag::test
