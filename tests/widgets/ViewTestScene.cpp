#include "ViewTestScene.h"

#include <cmath>

namespace scantag::test {
namespace {
constexpr int kCellsPerMetre = 200; // 1 / kSpacingM
}

std::shared_ptr<const Scan> makeFloor(const Eigen::Vector3d& origin) {
    auto s = std::make_shared<Scan>();
    s->name = "floor";
    s->cloud.origin = origin;
    const int n = 2 * kCellsPerMetre;
    s->cloud.reserve(std::size_t(n) * n, true, true, false);
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
            const double x = -1.0 + (i + 0.5) * kSpacingM, y = -1.0 + (j + 0.5) * kSpacingM;
            s->cloud.positions.emplace_back(float(x), float(y), 0.f);
            s->cloud.intensity.push_back(float(j) / float(n));
            s->cloud.rgb.push_back(x < 0 ? Rgb8{255, 0, 0} : Rgb8{0, 0, 255});
        }
    return s;
}

std::shared_ptr<const Scan> makeWall(const Eigen::Vector3d& origin) {
    auto s = std::make_shared<Scan>();
    s->name = "wall";
    s->cloud.origin = origin;
    const int nx = 2 * kCellsPerMetre, nz = kCellsPerMetre;
    s->cloud.reserve(std::size_t(nx) * nz, true, true, false);
    for (int i = 0; i < nx; ++i)
        for (int k = 0; k < nz; ++k) {
            s->cloud.positions.emplace_back(float(-1.0 + (i + 0.5) * kSpacingM), 1.f, float((k + 0.5) * kSpacingM));
            s->cloud.intensity.push_back(0.5f);
            s->cloud.rgb.push_back(Rgb8{0, 255, 0});
        }
    return s;
}

std::shared_ptr<const Scan> makeGridCloud(std::size_t n) {
    auto s = std::make_shared<Scan>();
    s->name = "grid";
    const auto side = std::size_t(std::ceil(std::sqrt(double(n))));
    s->cloud.reserve(n, true, false, false);
    for (std::size_t k = 0; k < n; ++k) {
        const std::size_t i = k / side, j = k % side;
        s->cloud.positions.emplace_back(float(i) / float(side), float(j) / float(side), 0.f);
        s->cloud.intensity.push_back(float((i * 7 + j * 13) % 101) / 100.f);
    }
    return s;
}

double fractionMatching(const QImage& img, QPoint centre, int r, const std::function<bool(QRgb)>& match) {
    int hits = 0, total = 0;
    for (int y = centre.y() - r; y <= centre.y() + r; ++y)
        for (int x = centre.x() - r; x <= centre.x() + r; ++x) {
            ++total;
            if (img.valid(x, y) && match(img.pixel(x, y))) ++hits;
        }
    return total ? double(hits) / total : 0.0;
}

bool isRed(QRgb c) { return qRed(c) > 200 && qGreen(c) < 60 && qBlue(c) < 60; }
bool isBlue(QRgb c) { return qBlue(c) > 200 && qRed(c) < 60 && qGreen(c) < 60; }
bool isGreen(QRgb c) { return qGreen(c) > 200 && qRed(c) < 60 && qBlue(c) < 60; }
// The view's background is a dark grey (0.11, 0.11, 0.13).
bool isBackground(QRgb c) { return isNear(c, 28, 28, 33, 6); }

bool isNear(QRgb c, int r, int g, int b, int tol) {
    return std::abs(qRed(c) - r) <= tol && std::abs(qGreen(c) - g) <= tol && std::abs(qBlue(c) - b) <= tol;
}

} // namespace scantag::test
