// PTX writer: the inverse of PtxReader.cpp's conventions. The pose goes out as shortest round-trip
// doubles so that reading it back gives the same matrix bit for bit; coordinates go out with six
// decimals (1 µm), which is below any scanner's noise and keeps files readable by Cyclone-era tools.
#include "core/io/IoSupport.h"

#include <limits>

namespace scantag::io {

namespace fs = std::filesystem;
using namespace detail;

namespace {

constexpr std::string_view kPtxWriter = "PTX writer";

void appendNumbers(std::string& b, const double* v, int n) {
    for (int i = 0; i < n; ++i) {
        if (i) b += ' ';
        appendShortest(b, v[i]);
    }
    b += '\n';
}

void appendHeader(std::string& b, const Scan& s, int cols, int rows) {
    appendInt(b, cols);
    b += '\n';
    appendInt(b, rows);
    b += '\n';
    const Eigen::Matrix3d r = s.worldFromScan.linear();
    const Eigen::Vector3d t = s.worldFromScan.translation();
    const Eigen::Vector3d pos = s.scannerInWorld();
    appendNumbers(b, pos.data(), 3);
    for (int i = 0; i < 3; ++i) {
        const double axis[3] = {r(0, i), r(1, i), r(2, i)};
        appendNumbers(b, axis, 3);
    }
    for (int i = 0; i < 3; ++i) {
        const double line[4] = {r(0, i), r(1, i), r(2, i), 0.0};
        appendNumbers(b, line, 4);
    }
    const double last[4] = {t.x(), t.y(), t.z(), 1.0};
    appendNumbers(b, last, 4);
}

void appendPoint(std::string& b, const Cloud& c, std::size_t i) {
    const Eigen::Vector3d p = c.pointD(i);
    for (int k = 0; k < 3; ++k) {
        appendFixed(b, p[k], 6);
        b += ' ';
    }
    // PTX has no way to say "no intensity"; 0.5 is what Leica writes for missing points.
    appendFixed(b, c.hasIntensity() ? double(c.intensity[i]) : 0.5, 6);
    if (c.hasRgb())
        for (int k = 0; k < 3; ++k) {
            b += ' ';
            appendInt(b, c.rgb[i][std::size_t(k)]);
        }
    b += '\n';
}

} // namespace

Status writePtx(const fs::path& file, const std::vector<const Scan*>& scans, const TaskContext& ctx) {
    if (scans.empty()) return fileError(ErrorCode::InvalidArgument, kPtxWriter, file, {}, "no scans to write");
    std::size_t total = 0;
    for (std::size_t s = 0; s < scans.size(); ++s) {
        const std::string label = "scan " + std::to_string(s + 1);
        if (!scans[s]) return fileError(ErrorCode::InvalidArgument, kPtxWriter, file, {}, label + " is null");
        const Cloud& c = scans[s]->cloud;
        if (auto st = c.validate(std::string(kPtxWriter) + ": " + file.filename().string() + ": " + label); !st)
            return makeError(ErrorCode::InvalidArgument, st.error().message);
        if (!c.isOrganised() && c.empty())
            return fileError(ErrorCode::InvalidArgument, kPtxWriter, file, {}, label + " ('" + scans[s]->name + "') has no points");
        if (c.size() > std::size_t(std::numeric_limits<std::int32_t>::max()))
            return fileError(ErrorCode::InvalidArgument, kPtxWriter, file, {}, label + " has more than 2^31-1 points");
        total += c.isOrganised() ? c.grid.cellToPoint.size() : c.size();
    }

    auto outR = OutputFile::open(file, kPtxWriter);
    if (!outR) return outR.error();
    OutputFile& out = *outR.value();
    std::string& b = out.buffer;

    std::size_t done = 0;
    auto tick = [&]() -> Status {
        if (done++ % kProgressStride != 0) return {};
        if (ctx.cancelled()) return fileError(ErrorCode::Cancelled, kPtxWriter, file, {}, "cancelled");
        ctx.report(double(done) / double(total));
        return out.flushIfLarge();
    };

    for (const Scan* scan : scans) {
        const Cloud& c = scan->cloud;
        const std::string_view missing = c.hasRgb() ? "0 0 0 0.5 0 0 0\n" : "0 0 0 0.5\n";
        if (c.isOrganised()) {
            const std::size_t gridded = c.grid.validCount();
            if (gridded < c.size())
                ctx.warn(std::string(kPtxWriter) + ": " + file.filename().string() + ": scan '" + scan->name + "': " +
                         std::to_string(c.size() - gridded) + " points outside the grid are not written");
            appendHeader(b, *scan, c.grid.cols, c.grid.rows);
            // Column-major, each column's rows in order: the reader maps line k to row k % rows.
            for (int col = 0; col < c.grid.cols; ++col)
                for (int row = 0; row < c.grid.rows; ++row) {
                    const std::int32_t i = c.grid.pointAt(row, col);
                    if (i < 0) b += missing;
                    else appendPoint(b, c, std::size_t(i));
                    if (auto s = tick(); !s) return s;
                }
        } else {
            appendHeader(b, *scan, int(c.size()), 1);
            for (std::size_t i = 0; i < c.size(); ++i) {
                appendPoint(b, c, i);
                if (auto s = tick(); !s) return s;
            }
        }
    }
    if (auto s = out.commit(); !s) return s;
    ctx.report(1.0);
    return {};
}

} // namespace scantag::io
