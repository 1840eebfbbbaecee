// PTX reader. Matrix convention, checked against PDAL's readers.ptx and the PDAL test files: the
// four transform lines are the ROWS of the transpose of the usual column-vector matrix, i.e. each of
// the first three lines is an image of a scanner axis (x y z 0) and the last line is the
// translation (tx ty tz 1); world = R * p + t with R's columns on lines 1..3. The header's scanner
// position and axes repeat the same pose in world terms (they equal the last and first three
// transform lines in every file we have seen), so the position is converted into the scan frame.
//
// Some files (PDAL's multiple-and-transform.ptx) carry a non-rigid transform. Scan poses are rigid,
// so we split the matrix by polar decomposition L = R * S: R becomes the pose rotation and the
// symmetric stretch S is applied to the points, which keeps world coordinates exactly as the file
// defines them.
#include "core/io/IoSupport.h"
#include "core/io/TextScanner.h"

#include <Eigen/SVD>

#include <cmath>
#include <limits>

namespace scantag::io {

namespace fs = std::filesystem;
using namespace detail;

namespace {

constexpr std::string_view kPtxReader = "PTX reader";

// The least bytes a point line can take: a shortened missing point, "0 0 0\n".
constexpr std::uint64_t kMinPointLineBytes = 6;

struct Pose {
    Eigen::Isometry3d worldFromScan = Eigen::Isometry3d::Identity();
    Eigen::Matrix3d stretch = Eigen::Matrix3d::Identity();
    bool baked = false;
};

class PtxParser {
public:
    PtxParser(std::string_view bytes, const fs::path& file, const TaskContext& ctx) : sc_(bytes), bytes_(bytes), file_(file), ctx_(ctx) {}

    Result<ReadOutcome> run() {
        if (bytes_.empty()) return bad(0, "file is empty");
        ReadOutcome out;
        out.format = "ptx";
        for (;;) {
            sc_.skipWhitespace();
            if (sc_.atEnd()) break;
            Scan scan;
            if (auto s = readScan(scan, out.scans.size() + 1); !s) return s.error();
            out.scans.push_back(std::move(scan));
        }
        if (out.scans.empty()) return bad(0, "file holds no scan header, only whitespace");
        const std::string stem = file_.stem().string();
        for (std::size_t i = 0; i < out.scans.size(); ++i) {
            out.scans[i].name = out.scans.size() == 1 ? stem : stem + "_" + std::to_string(i + 1);
            out.scans[i].sourceFile = file_;
        }
        ctx_.report(1.0);
        return out;
    }

private:
    Error bad(std::size_t line, std::string_view what) const {
        return fileError(ErrorCode::MalformedFile, kPtxReader, file_, line ? "line " + std::to_string(line) : "", what);
    }

    // Reads one header line of exactly `want` numbers into nums_.
    Status headerLine(int want, std::string_view what, std::size_t& lineNo) {
        sc_.skipWhitespace();
        lineNo = sc_.line();
        if (sc_.atEnd()) return bad(lineNo, "file ends inside a scan header, expected " + std::string(what));
        std::string_view badTok;
        const int n = sc_.lineNumbers(nums_, 16, badTok);
        if (n < 0) return bad(lineNo, "'" + std::string(badTok.substr(0, 40)) + "' is not a number (" + std::string(what) + ")");
        if (n != want)
            return bad(lineNo, "expected " + std::to_string(want) + (want == 1 ? " number" : " numbers") + " (" +
                                   std::string(what) + "), got " + std::to_string(n));
        for (int i = 0; i < n; ++i)
            if (!std::isfinite(nums_[i])) return bad(lineNo, "non-finite number in " + std::string(what));
        return {};
    }

    Status dimension(std::string_view what, int& out, std::size_t& lineNo) {
        if (auto s = headerLine(1, what, lineNo); !s) return s;
        const double v = nums_[0];
        if (!(v >= 1 && v <= double(std::numeric_limits<std::int32_t>::max()) && v == std::floor(v)))
            return bad(lineNo, std::string(what) + " must be a positive integer, got " + std::to_string(v));
        out = int(v);
        return {};
    }

    Result<Pose> transform(std::size_t firstLine, const double (&f)[4][4]) {
        for (int j = 0; j < 3; ++j)
            if (std::abs(f[j][3]) > 1e-9)
                return bad(firstLine + std::size_t(j), "transform line must end in 0 (PTX keeps the translation in the last line)");
        if (std::abs(f[3][3] - 1.0) > 1e-9) return bad(firstLine + 3, "transform's last line must end in 1");
        Eigen::Matrix3d lin;
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) lin(i, j) = f[j][i];
        Eigen::JacobiSVD<Eigen::Matrix3d> svd(lin, Eigen::ComputeFullU | Eigen::ComputeFullV);
        const Eigen::Vector3d sv = svd.singularValues();
        if (!(sv.minCoeff() > 1e-9 * sv.maxCoeff())) return bad(firstLine, "transform is singular");
        Eigen::Matrix3d u = svd.matrixU();
        const Eigen::Matrix3d v = svd.matrixV();
        if ((u * v.transpose()).determinant() < 0) u.col(2) *= -1; // a mirror goes into the stretch, not the pose
        const Eigen::Matrix3d rot = u * v.transpose();
        Pose pose;
        pose.stretch = rot.transpose() * lin;
        // Six-decimal rotation matrices deviate from orthonormal by ~1e-6; that is rounding, not a stretch.
        pose.baked = (pose.stretch - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() > 1e-5;
        if (!pose.baked) pose.stretch.setIdentity();
        pose.worldFromScan.linear() = rot;
        pose.worldFromScan.translation() = Eigen::Vector3d(f[3][0], f[3][1], f[3][2]);
        return pose;
    }

    Status readScan(Scan& scan, std::size_t scanNo) {
        const std::string scanLabel = "scan " + std::to_string(scanNo);
        int cols = 0, rows = 0;
        std::size_t colsLine = 0, lineNo = 0;
        if (auto s = dimension(scanLabel + " column count", cols, colsLine); !s) return s;
        if (auto s = dimension(scanLabel + " row count", rows, lineNo); !s) return s;
        const std::uint64_t cells = std::uint64_t(cols) * std::uint64_t(rows);
        if (cells > std::uint64_t(std::numeric_limits<std::int32_t>::max()))
            return bad(colsLine, std::to_string(cols) + " x " + std::to_string(rows) + " grid has more than 2^31-1 cells");
        // Before allocating: every cell needs a line of at least kMinPointLineBytes.
        if (cells * kMinPointLineBytes > sc_.remaining() + 1)
            return bad(colsLine, std::to_string(cols) + " x " + std::to_string(rows) + " grid needs at least " +
                                     std::to_string(cells * kMinPointLineBytes) + " bytes of points, only " +
                                     std::to_string(sc_.remaining()) + " bytes remain");

        if (auto s = headerLine(3, "scanner position", lineNo); !s) return s;
        const Eigen::Vector3d scannerWorld(nums_[0], nums_[1], nums_[2]);
        for (int i = 0; i < 3; ++i)
            if (auto s = headerLine(3, "scanner axis " + std::to_string(i + 1), lineNo); !s) return s;
        double f[4][4];
        std::size_t firstTransformLine = 0;
        for (int j = 0; j < 4; ++j) {
            if (auto s = headerLine(4, "transform line " + std::to_string(j + 1), lineNo); !s) return s;
            if (j == 0) firstTransformLine = lineNo;
            for (int i = 0; i < 4; ++i) f[j][i] = nums_[i];
        }
        auto poseR = transform(firstTransformLine, f);
        if (!poseR) return poseR.error();
        const Pose& pose = poseR.value();
        if (pose.baked)
            ctx_.warn(std::string(kPtxReader) + ": " + file_.filename().string() + ": line " + std::to_string(firstTransformLine) +
                      ": " + scanLabel + " transform is not rigid; its stretch is applied to the points and the pose keeps rotation and translation");
        scan.worldFromScan = pose.worldFromScan;
        scan.scannerOrigin = pose.worldFromScan.linear().transpose() * (scannerWorld - pose.worldFromScan.translation());

        Cloud& cloud = scan.cloud;
        cloud.grid.rows = rows;
        cloud.grid.cols = cols;
        cloud.grid.cellToPoint.assign(std::size_t(cells), -1);
        int fields = 0; // 4 or 7 once the first full point line is seen
        bool originSet = false;
        std::string_view badTok;
        for (std::uint64_t k = 0; k < cells; ++k) {
            if (k % kProgressStride == 0) {
                if (ctx_.cancelled()) return fileError(ErrorCode::Cancelled, kPtxReader, file_, {}, "cancelled");
                ctx_.report(double(sc_.offset()) / double(bytes_.size()));
            }
            sc_.skipWhitespace();
            const std::size_t line = sc_.line();
            if (sc_.atEnd())
                return bad(line, "file ends after " + std::to_string(k) + " of the " + std::to_string(cells) + " point lines of " +
                                     scanLabel + " (" + std::to_string(cols) + " x " + std::to_string(rows) + ")");
            const int n = sc_.lineNumbers(nums_, 16, badTok);
            if (n < 0) return bad(line, "'" + std::string(badTok.substr(0, 40)) + "' is not a number");
            const bool zeroXyz = n >= 3 && nums_[0] == 0 && nums_[1] == 0 && nums_[2] == 0;
            if (n == 3 && zeroXyz) continue; // some writers shorten missing points to "0 0 0"
            if (n != 4 && n != 7) return bad(line, "expected 4 or 7 numbers (x y z i [r g b]), got " + std::to_string(n));
            if (fields == 0) {
                fields = n;
                cloud.reserve(std::size_t(cells), true, fields == 7, false);
            } else if (n != fields) {
                return bad(line, "expected " + std::to_string(fields) + " numbers like the scan's first point line, got " + std::to_string(n));
            }
            if (zeroXyz) continue;
            Eigen::Vector3d p(nums_[0], nums_[1], nums_[2]);
            if (!p.allFinite() || !std::isfinite(nums_[3])) return bad(line, "non-finite number");
            if (pose.baked) p = pose.stretch * p;
            if (!originSet) {
                cloud.origin = chooseOrigin(p);
                originSet = true;
            }
            const Eigen::Vector3f rel = (p - cloud.origin).cast<float>();
            if (!rel.allFinite() || std::abs(nums_[3]) > 3e38)
                return bad(line, "number out of range (more than 3e38 from the first point)");
            const std::size_t col = std::size_t(k / std::uint64_t(rows)), row = std::size_t(k % std::uint64_t(rows));
            cloud.grid.cellToPoint[row * std::size_t(cols) + col] = std::int32_t(cloud.positions.size());
            cloud.positions.push_back(rel);
            cloud.intensity.push_back(float(nums_[3]));
            if (fields == 7) {
                Rgb8 c;
                for (int i = 0; i < 3; ++i) {
                    const double v = nums_[4 + i];
                    c[std::size_t(i)] = !(v > 0) ? 0 : v >= 255 ? 255 : std::uint8_t(v + 0.5);
                }
                cloud.rgb.push_back(c);
            }
        }
        if (auto s = cloud.validate(std::string(kPtxReader) + ": " + file_.filename().string() + ": " + scanLabel); !s) return s;
        return {};
    }

    TextScanner sc_;
    std::string_view bytes_;
    const fs::path& file_;
    const TaskContext& ctx_;
    double nums_[16] = {};
};

} // namespace

namespace detail {

Result<ReadOutcome> parsePtx(std::string_view bytes, const fs::path& file, const TaskContext& ctx) {
    return PtxParser(bytes, file, ctx).run();
}

} // namespace detail

Result<ReadOutcome> readPtx(const fs::path& file, const TaskContext& ctx) {
    auto bytes = readWholeFile(file, kPtxReader);
    if (!bytes) return bytes.error();
    return parsePtx(bytes->view(), file, ctx);
}

} // namespace scantag::io
