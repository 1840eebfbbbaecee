#include "core/registration/RegistrationReport.h"

#include "core/base/FileIO.h"
#include "core/base/NumberText.h"
#include "core/view/RobustBounds.h"

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <numbers>
#include <sstream>

namespace scantag::registration {

namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;

std::string num(double v, int decimals) {
    if (!std::isfinite(v)) return "";
    std::string s;
    appendFixed(s, v, decimals);
    return s;
}

std::string html(const std::string& s) {
    std::string o;
    for (char c : s) {
        switch (c) {
        case '<': o += "&lt;"; break;
        case '>': o += "&gt;"; break;
        case '&': o += "&amp;"; break;
        case '"': o += "&quot;"; break;
        default: o += c;
        }
    }
    return o;
}

// CSV cell: names are free text from the picks file, so quote when needed.
std::string cell(const std::string& s) {
    if (s.find_first_of(",\"\n") == std::string::npos) return s;
    std::string o = "\"";
    for (char c : s) o += c == '"' ? std::string("\"\"") : std::string(1, c);
    return o + "\"";
}

// Distinct colours, BGR, for up to 8 scans (then they repeat).
const cv::Scalar kColours[] = {{40, 40, 220}, {200, 120, 30}, {40, 170, 40}, {180, 40, 180},
                               {20, 160, 230}, {160, 160, 20}, {90, 90, 90}, {120, 60, 200}};

} // namespace

std::string picksExportCsv(const std::vector<Scan>& scans, const RegistrationResult& r) {
    std::ostringstream o;
    o << "scan,target,raw_x_m,raw_y_m,raw_z_m,x_m,y_m,z_m,fit_rms_m,points_used,status\n";
    for (const auto& p : r.picks) {
        o << cell(scans[p.scan].name) << ',' << cell(p.target) << ',' << num(p.raw.x(), 5) << ',' << num(p.raw.y(), 5) << ','
          << num(p.raw.z(), 5) << ',';
        if (p.refusal.empty())
            o << num(p.centre.x(), 5) << ',' << num(p.centre.y(), 5) << ',' << num(p.centre.z(), 5);
        else
            o << ",,";
        o << ',' << (p.fit ? num(p.fit->rmsM, 5) : "") << ',' << (p.fit ? std::to_string(p.fit->pointsUsed) : "") << ','
          << (p.refusal.empty() ? (p.fit ? "snapped" : "raw") : cell("refused: " + p.refusal)) << '\n';
    }
    return o.str();
}

std::string residualsCsv(const std::vector<Scan>& scans, const RegistrationResult& r) {
    std::ostringstream o;
    o << "scan,target,dx_m,dy_m,dz_m,d_m,loo_m,flagged,excluded\n";
    for (const auto& x : r.residuals)
        o << cell(scans[x.scan].name) << ',' << cell(x.target) << ',' << num(x.dM.x(), 5) << ',' << num(x.dM.y(), 5) << ','
          << num(x.dM.z(), 5) << ',' << num(x.dM.norm(), 5) << ',' << (x.looM ? num(*x.looM, 5) : "") << ','
          << (x.flagged ? 1 : 0) << ',' << (x.excluded ? 1 : 0) << '\n';
    return o.str();
}

std::string posesJson(const RegistrationResult& r) {
    using nlohmann::json;
    json scans = json::array();
    for (const auto& s : r.scans) {
        json j = {{"name", s.name}, {"registered", s.registered}};
        if (s.registered) {
            const auto m = toRowMajor(s.worldFromScan);
            j["world_from_scan"] = std::vector<double>(m.begin(), m.end());
            if (s.sigma.known)
                j["sigma"] = {{"translation_m", {s.sigma.translationM.x(), s.sigma.translationM.y(), s.sigma.translationM.z()}},
                              {"rotation_deg",
                               {s.sigma.rotationRad.x() * kDeg, s.sigma.rotationRad.y() * kDeg, s.sigma.rotationRad.z() * kDeg}}};
            if (s.icp)
                j["icp"] = {{"fitness", s.icp->fitness},       {"inlier_rmse_m", s.icp->inlierRmseM},
                            {"iterations", s.icp->iterations}, {"shift_m", (s.worldFromScan.translation() - s.targetPose.translation()).norm()},
                            {"rotation_deg", s.icp->rotationRad * kDeg}};
        } else {
            j["reason"] = s.reason;
        }
        if (!s.icpNote.empty()) j["icp_note"] = s.icpNote;
        scans.push_back(j);
    }
    json targets = json::array();
    for (const auto& t : r.targets) targets.push_back({{"id", t.id}, {"residual_m", t.rmsM}, {"rejected", t.rejected}});
    json flagged = json::array();
    for (const auto& x : r.residuals)
        if (x.flagged) flagged.push_back({{"scan", r.scans[x.scan].name}, {"target", x.target}, {"loo_m", x.looM.value_or(0)},
                                          {"excluded", x.excluded}});
    json doc = {{"schema", "scantag.poses/1"}, {"rms_m", r.rmsM},          {"adjusted", r.adjusted},
                {"scans", scans},              {"targets", targets},       {"flagged", flagged},
                {"warnings", r.warnings}};
    return doc.dump(1) + "\n";
}

Result<std::vector<unsigned char>> renderTopViewPng(const std::vector<Scan>& scans, const RegistrationResult& r, int widthPx) {
    Eigen::AlignedBox2d box;
    // Every 7th point is plenty for a plan view and keeps the pass cheap.
    constexpr std::size_t kStride = 7;
    // The bulk of each scan frames the view; points seen far away through a window are clipped.
    for (std::size_t s = 0; s < scans.size(); ++s) {
        if (!r.scans[s].registered || scans[s].cloud.empty()) continue;
        const Eigen::AlignedBox3d b = view::robustBounds(scans[s].cloud);
        for (int c = 0; c < 8; ++c)
            box.extend((r.scans[s].worldFromScan * b.corner(Eigen::AlignedBox3d::CornerType(c))).head<2>());
    }
    if (box.isEmpty() || box.sizes().minCoeff() <= 0)
        return makeError(ErrorCode::Degenerate, "registration report: no registered points to draw");
    const double scale = (widthPx - 40) / box.sizes().x();
    const int h = std::clamp(int(box.sizes().y() * scale) + 40, 64, 8000);
    cv::Mat img(h, widthPx, CV_8UC3, cv::Scalar(255, 255, 255));
    auto px = [&](const Eigen::Vector3d& w) {
        return cv::Point(int(20 + (w.x() - box.min().x()) * scale), int(h - 20 - (w.y() - box.min().y()) * scale));
    };
    for (std::size_t s = 0; s < scans.size(); ++s) {
        if (!r.scans[s].registered) continue;
        const cv::Vec3b c{uchar(kColours[s % 8][0]), uchar(kColours[s % 8][1]), uchar(kColours[s % 8][2])};
        const auto& pose = r.scans[s].worldFromScan;
        for (std::size_t i = s % kStride; i < scans[s].cloud.size(); i += kStride) {
            const cv::Point p = px(pose * scans[s].cloud.pointD(i));
            if (p.x >= 0 && p.y >= 0 && p.x < img.cols && p.y < img.rows) img.at<cv::Vec3b>(p) = c;
        }
    }
    for (std::size_t s = 0; s < scans.size(); ++s) {
        if (!r.scans[s].registered) continue;
        const cv::Point o = px(r.scans[s].worldFromScan * scans[s].scannerOrigin);
        cv::drawMarker(img, o, cv::Scalar(0, 0, 0), cv::MARKER_TRIANGLE_UP, 20, 4);
        cv::drawMarker(img, o, kColours[s % 8], cv::MARKER_TRIANGLE_UP, 16, 2);
        cv::putText(img, scans[s].name, o + cv::Point(12, -8), cv::FONT_HERSHEY_SIMPLEX, 0.55, cv::Scalar(0, 0, 0), 2);
    }
    for (const auto& p : r.picks) {
        if (!p.refusal.empty() || !r.scans[p.scan].registered) continue;
        const cv::Point q = px(r.scans[p.scan].worldFromScan * p.centre);
        cv::circle(img, q, 6, cv::Scalar(0, 0, 0), 1);
        cv::putText(img, p.target, q + cv::Point(7, 12), cv::FONT_HERSHEY_SIMPLEX, 0.4, cv::Scalar(0, 0, 0), 1);
    }
    std::vector<unsigned char> png;
    if (!cv::imencode(".png", img, png)) return makeError(ErrorCode::IoError, "registration report: PNG encoding failed");
    return png;
}

model::RegistrationSummary toModelSummary(const RegistrationResult& r) {
    model::RegistrationSummary m;
    m.rmsM = r.rmsM;
    m.method = r.adjusted ? "network" : "greedy";
    for (const auto& t : r.targets) m.targets.push_back({t.id, t.rmsM, t.rejected});
    for (const auto& s : r.scans) {
        model::ScanRegistration e;
        e.name = s.name;
        e.registered = s.registered;
        if (s.sigma.known) {
            e.sigmaTranslationM = s.sigma.translationNormM();
            e.sigmaRotationDeg = s.sigma.rotationNormRad() * kDeg;
        }
        if (s.icp)
            e.icp = model::ScanRegistration::Icp{s.icp->fitness, s.icp->inlierRmseM,
                                                 (s.worldFromScan.translation() - s.targetPose.translation()).norm(),
                                                 s.icp->rotationRad * kDeg, s.icp->iterations};
        e.note = s.registered ? s.icpNote : s.reason;
        m.scans.push_back(std::move(e));
    }
    return m;
}

Status writeTextFile(const std::filesystem::path& file, const std::string& text, const std::string& writer) {
    return writeWholeFile(file, text, writer);
}

Status writeRegistrationReport(const std::filesystem::path& dir, const std::vector<Scan>& scans, const RegistrationResult& r,
                               const TaskContext& ctx) {
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec) return makeError(ErrorCode::IoError, "registration report: " + dir.string() + ": cannot create folder: " + ec.message());
    if (ctx.cancelled()) return makeError(ErrorCode::Cancelled, "registration report: cancelled");
    const std::string w = "registration report";
    if (auto st = writeTextFile(dir / "picks.csv", picksExportCsv(scans, r), w); !st) return st;
    if (auto st = writeTextFile(dir / "residuals.csv", residualsCsv(scans, r), w); !st) return st;
    auto png = renderTopViewPng(scans, r);
    if (png) {
        if (auto st = writeWholeFile(dir / "topview.png", {reinterpret_cast<const char*>(png->data()), png->size()}, w); !st) return st;
    }
    ctx.report(0.5);

    std::ostringstream o;
    o << "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>Registration report</title>\n"
         "<style>body{font-family:sans-serif;margin:2em}table{border-collapse:collapse;margin:1em 0}"
         "td,th{border:1px solid #bbb;padding:3px 8px;text-align:right}th{background:#eee}"
         "td.l{text-align:left}.bad{background:#fdd}.warn{color:#a40}</style></head><body>\n";
    o << "<h1>Registration report</h1>\n<p>Reference (UCS): " << html(scans.front().name) << ". Solution: "
      << (r.adjusted ? "network adjustment (all scans together)" : "greedy pairwise chaining") << ". Target RMS "
      << num(r.rmsM * 1000, 2) << " mm, redundancy " << r.degreesOfFreedom << ".</p>\n";
    o << "<h2>Scan poses</h2>\n<table><tr><th>scan</th><th>status</th><th>x m</th><th>y m</th><th>z m</th><th>yaw deg</th>"
         "<th>&sigma;t mm</th><th>&sigma;r mdeg</th></tr>\n";
    for (const auto& s : r.scans) {
        const auto& t = s.worldFromScan.translation();
        const double yaw = std::atan2(s.worldFromScan.linear()(1, 0), s.worldFromScan.linear()(0, 0)) * kDeg;
        o << "<tr" << (s.registered ? "" : " class=\"bad\"") << "><td class=\"l\">" << html(s.name) << "</td><td class=\"l\">"
          << (s.registered ? "registered" : html("not registered: " + s.reason)) << "</td><td>" << num(t.x(), 4) << "</td><td>"
          << num(t.y(), 4) << "</td><td>" << num(t.z(), 4) << "</td><td>" << num(yaw, 3) << "</td><td>"
          << (s.sigma.known ? num(s.sigma.translationNormM() * 1000, 2) : "") << "</td><td>"
          << (s.sigma.known ? num(s.sigma.rotationNormRad() * kDeg * 1000, 1) : "") << "</td></tr>\n";
    }
    o << "</table>\n<h2>Residuals</h2>\n<table><tr><th>scan</th><th>target</th><th>dX mm</th><th>dY mm</th><th>dZ mm</th>"
         "<th>|d| mm</th><th>leave-one-out mm</th><th>flag</th></tr>\n";
    for (const auto& x : r.residuals)
        o << "<tr" << (x.flagged || x.excluded ? " class=\"bad\"" : "") << "><td class=\"l\">" << html(r.scans[x.scan].name)
          << "</td><td class=\"l\">" << html(x.target) << "</td><td>" << num(x.dM.x() * 1000, 2) << "</td><td>"
          << num(x.dM.y() * 1000, 2) << "</td><td>" << num(x.dM.z() * 1000, 2) << "</td><td>" << num(x.dM.norm() * 1000, 2)
          << "</td><td>" << (x.looM ? num(*x.looM * 1000, 2) : "") << "</td><td class=\"l\">"
          << (x.flagged ? "outlier" : "") << (x.excluded ? " excluded" : "") << "</td></tr>\n";
    o << "</table>\n<h2>Targets</h2>\n<table><tr><th>target</th><th>observations</th><th>RMS mm</th><th>rejected</th></tr>\n";
    for (const auto& t : r.targets)
        o << "<tr" << (t.rejected ? " class=\"bad\"" : "") << "><td class=\"l\">" << html(t.id) << "</td><td>" << t.observations
          << "</td><td>" << num(t.rmsM * 1000, 2) << "</td><td class=\"l\">" << (t.rejected ? "yes" : "") << "</td></tr>\n";
    o << "</table>\n<h2>Snapping</h2>\n<table><tr><th>scan</th><th>target</th><th>shift mm</th><th>fit RMS mm</th>"
         "<th>points</th><th>status</th></tr>\n";
    for (const auto& p : r.picks)
        o << "<tr" << (p.refusal.empty() ? "" : " class=\"bad\"") << "><td class=\"l\">" << html(scans[p.scan].name)
          << "</td><td class=\"l\">" << html(p.target) << "</td><td>" << (p.fit ? num(p.fit->shiftM * 1000, 1) : "")
          << "</td><td>" << (p.fit ? num(p.fit->rmsM * 1000, 2) : "") << "</td><td>"
          << (p.fit ? std::to_string(p.fit->pointsUsed) : "") << "</td><td class=\"l\">"
          << (p.refusal.empty() ? (p.fit ? "snapped" : "raw") : html("refused: " + p.refusal)) << "</td></tr>\n";
    o << "</table>\n";
    bool anyIcp = false;
    for (const auto& s : r.scans) anyIcp = anyIcp || s.icp || !s.icpNote.empty();
    if (anyIcp) {
        o << "<h2>ICP refinement</h2>\n<table><tr><th>scan</th><th>fitness</th><th>inlier RMSE mm</th><th>iterations</th>"
             "<th>moved mm</th><th>turned mdeg</th><th>note</th></tr>\n";
        for (const auto& s : r.scans) {
            if (!s.icp && s.icpNote.empty()) continue;
            o << "<tr><td class=\"l\">" << html(s.name) << "</td>";
            if (s.icp)
                o << "<td>" << num(s.icp->fitness, 3) << "</td><td>" << num(s.icp->inlierRmseM * 1000, 2) << "</td><td>"
                  << s.icp->iterations << "</td><td>" << num((s.worldFromScan.translation() - s.targetPose.translation()).norm() * 1000, 2)
                  << "</td><td>" << num(s.icp->rotationRad * kDeg * 1000, 1) << "</td>";
            else
                o << "<td></td><td></td><td></td><td></td><td></td>";
            o << "<td class=\"l warn\">" << html(s.icpNote) << "</td></tr>\n";
        }
        o << "</table>\n";
    }
    if (!r.warnings.empty()) {
        o << "<h2>Warnings</h2>\n<ul>\n";
        for (const auto& w2 : r.warnings) o << "<li class=\"warn\">" << html(w2) << "</li>\n";
        o << "</ul>\n";
    }
    if (png) o << "<h2>Top view</h2>\n<img src=\"topview.png\" alt=\"top view of the registered scans, coloured by scan\">\n";
    o << "</body></html>\n";
    if (auto st = writeTextFile(dir / "report.html", o.str(), w); !st) return st;
    ctx.report(1.0);
    return {};
}

} // namespace scantag::registration
