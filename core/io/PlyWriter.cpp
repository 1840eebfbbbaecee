// PLY writer: float positions relative to the cloud origin, our scantag_* comments for what PLY has
// no words for (grid, scanner origin, origin offset, pose). ASCII numbers are the shortest text
// that reads back to the same float, so ASCII round trips are exact too.
#include "core/io/IoSupport.h"
#include "core/io/PlyFormat.h"

#include <bit>
#include <cstring>

namespace scantag::io {

namespace fs = std::filesystem;
using namespace detail;

namespace {

template <typename T>
void putLe(std::string& out, T v) {
    char b[sizeof(T)];
    std::memcpy(b, &v, sizeof v);
    if constexpr (std::endian::native == std::endian::big)
        for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(b[i], b[sizeof(T) - 1 - i]);
    out.append(b, sizeof b);
}

void appendVector(std::string& out, const Eigen::Vector3d& v) {
    for (int i = 0; i < 3; ++i) {
        out += ' ';
        appendShortest(out, v[i]);
    }
}

} // namespace

Status writePly(const fs::path& file, const Scan& scan, bool binary, const TaskContext& ctx) {
    const Cloud& c = scan.cloud;
    const std::string subject = std::string(kPlyWriter) + ": " + file.filename().string();
    if (auto s = c.validate(subject); !s) return makeError(ErrorCode::InvalidArgument, s.error().message);

    // Each point's cell, so row/col can travel with the point.
    std::vector<std::int32_t> rowOf, colOf;
    if (c.isOrganised()) {
        rowOf.assign(c.size(), -1);
        colOf.assign(c.size(), -1);
        for (int r = 0; r < c.grid.rows; ++r)
            for (int col = 0; col < c.grid.cols; ++col) {
                const std::int32_t i = c.grid.pointAt(r, col);
                if (i >= 0) {
                    rowOf[std::size_t(i)] = r;
                    colOf[std::size_t(i)] = col;
                }
            }
    }

    auto outR = OutputFile::open(file, kPlyWriter);
    if (!outR) return outR.error();
    OutputFile& out = *outR.value();
    std::string& b = out.buffer;

    b += "ply\nformat ";
    b += binary ? "binary_little_endian" : "ascii";
    b += " 1.0\ncomment written by ScanTag Studio\n";
    if (c.isOrganised()) {
        b += "comment scantag_grid ";
        appendInt(b, c.grid.rows);
        b += ' ';
        appendInt(b, c.grid.cols);
        b += '\n';
    }
    b += "comment scantag_scanner_origin";
    appendVector(b, scan.scannerOrigin);
    b += '\n';
    if (!c.origin.isZero()) {
        b += "comment scantag_origin";
        appendVector(b, c.origin);
        b += '\n';
    }
    if (!scan.worldFromScan.matrix().isIdentity(0.0)) {
        b += "comment scantag_world_from_scan";
        for (double v : toRowMajor(scan.worldFromScan)) {
            b += ' ';
            appendShortest(b, v);
        }
        b += '\n';
    }
    b += "element vertex ";
    appendInt(b, (long long)c.size());
    b += "\nproperty float x\nproperty float y\nproperty float z\n";
    if (c.hasIntensity()) b += "property float intensity\n";
    if (c.hasRgb()) b += "property uchar red\nproperty uchar green\nproperty uchar blue\n";
    if (c.hasNormals()) b += "property float nx\nproperty float ny\nproperty float nz\n";
    if (c.isOrganised()) b += "property int row\nproperty int col\n";
    b += "end_header\n";

    for (std::size_t i = 0; i < c.size(); ++i) {
        if (i % kProgressStride == 0) {
            if (ctx.cancelled()) return fileError(ErrorCode::Cancelled, kPlyWriter, file, {}, "cancelled");
            ctx.report(double(i) / double(c.size()));
            if (auto s = out.flushIfLarge(); !s) return s;
        }
        const Eigen::Vector3f& p = c.positions[i];
        if (binary) {
            putLe(b, p.x());
            putLe(b, p.y());
            putLe(b, p.z());
            if (c.hasIntensity()) putLe(b, c.intensity[i]);
            if (c.hasRgb()) b.append(reinterpret_cast<const char*>(c.rgb[i].data()), 3);
            if (c.hasNormals())
                for (int k = 0; k < 3; ++k) putLe(b, c.normals[i][k]);
            if (c.isOrganised()) {
                putLe(b, rowOf[i]);
                putLe(b, colOf[i]);
            }
            continue;
        }
        appendShortest(b, p.x());
        b += ' ';
        appendShortest(b, p.y());
        b += ' ';
        appendShortest(b, p.z());
        if (c.hasIntensity()) {
            b += ' ';
            appendShortest(b, c.intensity[i]);
        }
        if (c.hasRgb())
            for (int k = 0; k < 3; ++k) {
                b += ' ';
                appendInt(b, c.rgb[i][std::size_t(k)]);
            }
        if (c.hasNormals())
            for (int k = 0; k < 3; ++k) {
                b += ' ';
                appendShortest(b, c.normals[i][k]);
            }
        if (c.isOrganised()) {
            b += ' ';
            appendInt(b, rowOf[i]);
            b += ' ';
            appendInt(b, colOf[i]);
        }
        b += '\n';
    }
    if (auto s = out.commit(); !s) return s;
    ctx.report(1.0);
    return {};
}

} // namespace scantag::io
