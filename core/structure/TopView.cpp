#include "core/structure/TopView.h"

#include "core/base/FileIO.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

namespace scantag::structure {

Status writeTopViewPng(const std::filesystem::path& file, const StructureResult& r, int widthPx) {
    if (r.polygon.size() < 3) return makeError(ErrorCode::InvalidArgument, "structure: top view: the result has no room polygon");
    Eigen::AlignedBox2d box;
    for (const auto& p : r.polygon) box.extend(p);
    // One metre around the room shows what was seen through the openings without the far returns.
    box.min() -= Eigen::Vector2d(1.0, 1.0);
    box.max() += Eigen::Vector2d(1.0, 1.0);
    const double scale = double(std::max(200, widthPx)) / box.sizes().x(); // px per metre
    const int w = int(std::ceil(box.sizes().x() * scale)), h = int(std::ceil(box.sizes().y() * scale));
    if (h > 20000) return makeError(ErrorCode::InvalidArgument, "structure: top view: the room is too narrow to draw");
    cv::Mat img(h, w, CV_8UC3, cv::Scalar(255, 255, 255));
    auto px = [&](const Eigen::Vector2d& q) {
        return cv::Point(int((q.x() - box.min().x()) * scale), int((box.max().y() - q.y()) * scale));
    };
    const Cloud& c = r.cloud;
    // Floor first, then everything standing on it, so walls and furniture stay visible.
    for (int pass = 0; pass < 2; ++pass)
        for (std::size_t i = 0; i < c.size(); ++i) {
            const PointUse u = i < r.use.size() ? r.use[i] : PointUse::Free;
            if (u == PointUse::Ceiling || (pass == 0) != (u == PointUse::Floor)) continue;
            const Eigen::Vector3d q = c.pointD(i);
            if (q.z() > r.ceiling.z - 0.05 || !box.contains(q.head<2>())) continue;
            cv::Vec3b colour; // BGR
            switch (u) {
            case PointUse::Floor: colour = {215, 215, 215}; break;
            case PointUse::Wall: colour = {200, 90, 30}; break;
            case PointUse::Column: colour = {200, 40, 200}; break;
            case PointUse::Outside: colour = {60, 150, 250}; break;
            default: colour = {60, 170, 60}; break;
            }
            const cv::Point p = px(q.head<2>());
            if (p.x >= 0 && p.y >= 0 && p.x < w && p.y < h) img.at<cv::Vec3b>(p) = colour;
        }
    std::vector<cv::Point> poly;
    for (const auto& p : r.polygon) poly.push_back(px(p));
    cv::polylines(img, poly, true, cv::Scalar(0, 0, 0), 2, cv::LINE_AA);
    for (const Wall& wall : r.walls) {
        const Eigen::Vector2d mid = 0.5 * (wall.start + wall.end) + 0.25 * wall.plane.head<2>();
        cv::putText(img, wall.id, px(mid) + cv::Point(-12, 6), cv::FONT_HERSHEY_SIMPLEX, 0.6, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
    }
    for (const Opening& o : r.openings) {
        const Wall* wall = nullptr;
        for (const Wall& x : r.walls) if (x.id == o.wall) wall = &x;
        if (!wall) continue;
        const Eigen::Vector2d e = (wall->end - wall->start).normalized();
        const cv::Scalar colour = o.kind == OpeningKind::Door ? cv::Scalar(40, 40, 220)
                                  : o.kind == OpeningKind::Window ? cv::Scalar(220, 200, 0) : cv::Scalar(0, 200, 230);
        cv::line(img, px(wall->start + o.u0 * e), px(wall->start + o.u1 * e), colour, 6, cv::LINE_AA);
        cv::putText(img, o.id, px(wall->start + 0.5 * (o.u0 + o.u1) * e - 0.35 * wall->plane.head<2>()) + cv::Point(-12, 6),
                    cv::FONT_HERSHEY_SIMPLEX, 0.5, colour, 1, cv::LINE_AA);
    }
    for (const Column& col : r.columns) {
        if (col.kind == ColumnKind::Cylinder) cv::circle(img, px(col.centre), int(0.5 * col.sizeM * scale), cv::Scalar(120, 0, 120), 2, cv::LINE_AA);
        else {
            const cv::RotatedRect rr(cv::Point2f(px(col.centre)), cv::Size2f(float(col.sizeM * scale), float(col.sizeM * scale)), float(-col.yawDeg));
            cv::Point2f v[4];
            rr.points(v);
            for (int k = 0; k < 4; ++k) cv::line(img, v[k], v[(k + 1) % 4], cv::Scalar(120, 0, 120), 2, cv::LINE_AA);
        }
    }
    const int bar = int(scale);
    cv::line(img, {20, h - 20}, {20 + bar, h - 20}, cv::Scalar(0, 0, 0), 3);
    cv::putText(img, "1 m", {20, h - 28}, cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
    std::vector<uchar> png;
    if (!cv::imencode(".png", img, png)) return makeError(ErrorCode::Internal, "structure: PNG encoding failed for " + file.string());
    return writeWholeFile(file, {reinterpret_cast<const char*>(png.data()), png.size()}, "structure top view");
}

} // namespace scantag::structure
