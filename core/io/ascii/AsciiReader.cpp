// ASCII point tables. The text is parsed in place (no line copies), by the two-thread block parse
// of core/io/ascii/LineBlocks.h.
#include "core/io/AsciiIO.h"

#include "core/io/IoSupport.h"
#include "core/io/ascii/AsciiLayout.h"
#include "core/io/ascii/AsciiLine.h"
#include "core/io/ascii/LineBlocks.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

namespace scantag::io {

namespace fs = std::filesystem;
using namespace detail;
using namespace ascii;

namespace {

constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();

// One thread's parse of one block, before it joins the cloud.
struct Staging {
    std::vector<Eigen::Vector3f> positions;
    std::vector<float> intensity;
    std::vector<Rgb8> rgb;
    std::vector<Eigen::Vector3f> normals;
    std::size_t points = 0, lines = 0, badLines = 0, numberLines = 0, nonFinite = 0;
    std::size_t firstBadRel = kNone; // 0-based line within the block
    std::string firstBadWhat;
    float iMin = std::numeric_limits<float>::infinity(), iMax = -std::numeric_limits<float>::infinity();
};

class AsciiParser {
public:
    AsciiParser(std::string_view bytes, const fs::path& file, const TaskContext& ctx, const AsciiLayout& L)
        : bytes_(bytes), file_(file), ctx_(ctx), L_(L) {}

    Result<ReadOutcome> run(std::string format) {
        Scan scan;
        scan.name = file_.stem().string();
        scan.sourceFile = file_;
        Cloud& cloud = scan.cloud;
        cloud.origin = chooseOrigin(Eigen::Vector3d(L_.firstPoint[0], L_.firstPoint[1], L_.firstPoint[2]));
        origin_ = cloud.origin;
        cloud_ = &cloud;

        const char* begin = bytes_.data() + L_.dataOffset;
        const char* end = bytes_.data() + bytes_.size();
        // Each point line holds `columns` numbers and a gap between each: at least 2*columns bytes
        // with its '\n' (the last line of each block may lack it: one byte per block more), so
        // this bounds the points of any text of that size. Reserving only claims address space;
        // pages become resident as the points arrive.
        const std::size_t bytes = std::size_t(end - begin);
        const std::size_t bound = (bytes + bytes / kLineBlockBytes + 2) / (2 * std::size_t(L_.columns)) + 1;
        cloud.reserve(bound, L_.has(CI), L_.hasRgb(), L_.hasNormals());

        const bool complete = forEachLineBlock<Staging>(
            begin, end, [this](const char* b, const char* e, Staging& st) { parse(b, e, st); },
            [this](const char*, const char* e, const Staging& st) { return append(e, st); });
        if (!complete) return fileError(ErrorCode::Cancelled, kAsciiReader, file_, {}, "cancelled");

        const std::string where = std::string(kAsciiReader) + ": " + file_.filename().string() + ": ";
        if (bad_ * 2 > lines_)
            return fileError(ErrorCode::MalformedFile, kAsciiReader, file_, "line " + std::to_string(firstBadLine_),
                             firstBadWhat_ + "; " + std::to_string(bad_) + " of " + std::to_string(lines_) +
                                 " point lines are malformed, so this is not a point table of " + std::to_string(L_.columns) + " columns");
        if (bad_)
            ctx_.warn(where + "skipped " + std::to_string(bad_) + " malformed line" + (bad_ == 1 ? "" : "s") + ", the first at line " +
                      std::to_string(firstBadLine_) + " (" + firstBadWhat_ + ")");
        if (nonFinite_)
            ctx_.warn(where + "dropped " + std::to_string(nonFinite_) + " point" + (nonFinite_ == 1 ? "" : "s") +
                      " with a non-finite or out of range x, y or z");
        const std::size_t points = cloud.size();
        if (L_.countLine && L_.declaredCount != points + nonFinite_)
            ctx_.warn(where + "line " + std::to_string(L_.dataLine - 1) + ": the PTS count line says " + std::to_string(L_.declaredCount) +
                      " points, the file holds " + std::to_string(points + nonFinite_));

        if (L_.has(CI)) normaliseIntensity(cloud.intensity, format == "pts", iMin_, iMax_);
        if (auto s = cloud.validate(where.substr(0, where.size() - 2)); !s) return s.error();
        ReadOutcome out;
        out.format = std::move(format);
        out.scans.push_back(std::move(scan));
        ctx_.report(1.0);
        return out;
    }

private:
    void parse(const char* p, const char* const end, Staging& c) {
        const char sep = L_.separator;
        const int columns = L_.columns, keep = L_.neededColumns;
        const int cx = L_.column[CX], cy = L_.column[CY], cz = L_.column[CZ], ci = L_.column[CI];
        const bool rgb = L_.hasRgb(), normals = L_.hasNormals();
        const std::size_t cap = (std::size_t(end - p) + 1) / (2 * std::size_t(columns)) + 1;
        if (c.positions.size() < cap) {
            c.positions.resize(cap);
            if (ci >= 0) c.intensity.resize(cap);
            if (rgb) c.rgb.resize(cap);
            if (normals) c.normals.resize(cap);
        }
        c.points = c.lines = c.badLines = c.numberLines = c.nonFinite = 0;
        c.firstBadRel = kNone;
        double v[64];
        std::string_view badTok;
        std::size_t line = 0, k = 0;
        for (; p < end; ++line) {
            int n = 0;
            const LineKind kind = scanLine(p, end, sep, v, keep, n, badTok);
            if (kind == LineKind::Blank) continue;
            if (kind == LineKind::Bad || n != columns) {
                if (c.firstBadRel == kNone) {
                    c.firstBadRel = line;
                    c.firstBadWhat = kind == LineKind::Bad ? "'" + std::string(badTok.substr(0, 40)) + "' is not a number"
                                                           : "expected " + std::to_string(columns) + " numbers, got " + std::to_string(n);
                }
                ++c.badLines;
                continue;
            }
            ++c.numberLines;
            const Eigen::Vector3f rel(float(v[cx] - origin_.x()), float(v[cy] - origin_.y()), float(v[cz] - origin_.z()));
            if (!rel.allFinite()) {
                ++c.nonFinite;
                continue;
            }
            if (k >= cap) break; // cannot happen (cap is a proven bound); never write past the staging
            c.positions[k] = rel;
            if (ci >= 0) {
                const float i = float(v[ci]);
                c.intensity[k] = i;
                if (std::isfinite(i)) {
                    c.iMin = std::min(c.iMin, i);
                    c.iMax = std::max(c.iMax, i);
                }
            }
            if (rgb) c.rgb[k] = {toByte(v[L_.column[CR]]), toByte(v[L_.column[CG]]), toByte(v[L_.column[CB]])};
            if (normals) c.normals[k] = Eigen::Vector3f(float(v[L_.column[CNX]]), float(v[L_.column[CNY]]), float(v[L_.column[CNZ]]));
            ++k;
        }
        c.points = k;
        c.lines = line;
    }

    template <typename T>
    static void appendFirst(std::vector<T>& to, const std::vector<T>& from, std::size_t n) {
        to.insert(to.end(), from.begin(), from.begin() + std::ptrdiff_t(n));
    }

    // Runs in block order, one block at a time, so the totals and progress need no lock. False
    // stops the parse: cancelled.
    bool append(const char* blockEnd, const Staging& c) {
        Cloud& cloud = *cloud_;
        appendFirst(cloud.positions, c.positions, c.points);
        if (L_.has(CI)) appendFirst(cloud.intensity, c.intensity, c.points);
        if (L_.hasRgb()) appendFirst(cloud.rgb, c.rgb, c.points);
        if (L_.hasNormals()) appendFirst(cloud.normals, c.normals, c.points);
        if (firstBadLine_ == kNone && c.firstBadRel != kNone) {
            firstBadLine_ = L_.dataLine + linesBefore_ + c.firstBadRel;
            firstBadWhat_ = c.firstBadWhat;
        }
        linesBefore_ += c.lines;
        bad_ += c.badLines;
        lines_ += c.numberLines + c.badLines;
        nonFinite_ += c.nonFinite;
        iMin_ = std::min(iMin_, c.iMin);
        iMax_ = std::max(iMax_, c.iMax);
        // Progress is the fraction of the bytes consumed, which Importer::read also uses to let
        // the pages behind leave the resident set.
        ctx_.report(double(blockEnd - bytes_.data()) / double(bytes_.size()));
        return !ctx_.cancelled();
    }

    static std::uint8_t toByte(double v) {
        if (!(v > 0)) return 0;
        if (v >= 255) return 255;
        return std::uint8_t(v + 0.5);
    }

    static void normaliseIntensity(std::vector<float>& in, bool pts, float lo, float hi) {
        if (pts) {
            for (float& i : in) i = std::clamp((i + 2048.0f) / 4095.0f, 0.0f, 1.0f);
            return;
        }
        if (!(lo <= hi) || (lo >= 0 && hi <= 1)) return;
        float offset = 0, scale = 1;
        if (lo >= 0 && hi <= 255) scale = 1.0f / 255.0f;
        else if (lo >= 0 && hi <= 4095) scale = 1.0f / 4095.0f;
        else if (lo >= 0 && hi <= 65535) scale = 1.0f / 65535.0f;
        else {
            offset = lo;
            scale = hi > lo ? 1.0f / (hi - lo) : 0.0f;
        }
        for (float& i : in) i = (i - offset) * scale;
    }

    std::string_view bytes_;
    const fs::path& file_;
    const TaskContext& ctx_;
    const AsciiLayout& L_;
    Eigen::Vector3d origin_ = Eigen::Vector3d::Zero();
    Cloud* cloud_ = nullptr;
    // Totals, written by append() only.
    std::size_t linesBefore_ = 0, bad_ = 0, lines_ = 0, nonFinite_ = 0;
    std::size_t firstBadLine_ = kNone;
    std::string firstBadWhat_;
    float iMin_ = std::numeric_limits<float>::infinity(), iMax_ = -std::numeric_limits<float>::infinity();
};

std::string formatFor(const fs::path& file, bool countLine) {
    std::string ext = file.extension().string();
    for (char& c : ext)
        if (c >= 'A' && c <= 'Z') c = char(c - 'A' + 'a');
    if (ext == ".pts" || countLine) return "pts";
    if (ext == ".csv") return "csv";
    if (ext == ".txt") return "txt";
    return "xyz";
}

} // namespace

Result<ReadOutcome> parseAsciiPointsBytes(std::string_view bytes, const fs::path& file, const TaskContext& ctx) {
    auto layout = detectAsciiLayout(bytes, file, ctx);
    if (!layout) return layout.error();
    return AsciiParser(bytes, file, ctx, layout.value()).run(formatFor(file, layout->countLine));
}

Result<ReadOutcome> readAsciiPoints(const fs::path& file, const TaskContext& ctx) {
    auto bytes = readWholeFile(file, kAsciiReader);
    if (!bytes) return bytes.error();
    return parseAsciiPointsBytes(bytes->view(), file, ctx);
}

} // namespace scantag::io
