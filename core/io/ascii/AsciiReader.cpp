// ASCII point tables. The text is parsed in place (no line copies): a memchr-based newline count
// sizes the output once, then each half of the data is parsed straight into its slice of the final
// arrays, and the second slice is moved down over the gap the first left (its blank and bad lines).
// That keeps one allocation per attribute and a result independent of the thread count.
#include "core/io/AsciiIO.h"

#include "core/io/IoSupport.h"
#include "core/io/ascii/AsciiLayout.h"
#include "core/io/ascii/AsciiLine.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <thread>

namespace scantag::io {

namespace fs = std::filesystem;
using namespace detail;
using namespace ascii;

namespace {

// Below this much text a second thread costs more than it saves.
constexpr std::size_t kParallelBytes = 1u << 20;
constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();

std::size_t countNewlines(const char* p, const char* end) {
    std::size_t n = 0;
    while (p < end) {
        const void* q = std::memchr(p, '\n', std::size_t(end - p));
        if (!q) break;
        ++n;
        p = static_cast<const char*>(q) + 1;
    }
    return n;
}

struct Chunk {
    const char* begin = nullptr;
    const char* end = nullptr;
    std::size_t newlines = 0;
    std::size_t capacity = 0; // upper bound on the points this chunk can hold
    std::size_t outBase = 0;  // first output slot
    // Results.
    std::size_t points = 0, badLines = 0, numberLines = 0, nonFinite = 0;
    std::size_t firstBadRel = kNone; // 0-based line within the chunk
    std::string firstBadWhat;
    float iMin = std::numeric_limits<float>::infinity(), iMax = -std::numeric_limits<float>::infinity();
    bool cancelled = false;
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

        const char* begin = bytes_.data() + L_.dataOffset;
        const char* end = bytes_.data() + bytes_.size();
        Chunk chunks[2];
        int nChunks = 1;
        chunks[0].begin = begin;
        chunks[0].end = end;
        if (std::size_t(end - begin) >= kParallelBytes && std::thread::hardware_concurrency() >= 2) {
            const void* nl = std::memchr(begin + (end - begin) / 2, '\n', std::size_t(end - (begin + (end - begin) / 2)));
            if (nl) {
                chunks[0].end = static_cast<const char*>(nl) + 1;
                chunks[1].begin = chunks[0].end;
                chunks[1].end = end;
                nChunks = chunks[1].begin < end ? 2 : 1;
                if (nChunks == 1) chunks[0].end = end;
            }
        }
        forEachChunk(chunks, nChunks, [](Chunk& c) { c.newlines = countNewlines(c.begin, c.end); });

        // Each point line holds `columns` numbers and a gap between each: at least 2*columns bytes
        // with its '\n'. Bounding by bytes as well as by lines keeps a file of blank lines from
        // reserving 20 bytes per byte.
        std::size_t total = 0;
        for (int i = 0; i < nChunks; ++i) {
            Chunk& c = chunks[i];
            const std::size_t byBytes = (std::size_t(c.end - c.begin) + 1) / (2 * std::size_t(L_.columns));
            c.capacity = std::min(c.newlines + 1, byBytes);
            c.outBase = total;
            total += c.capacity;
        }
        cloud.reserve(total, L_.has(CI), L_.hasRgb(), L_.hasNormals());
        cloud.positions.resize(total);
        if (L_.has(CI)) cloud.intensity.resize(total);
        if (L_.hasRgb()) cloud.rgb.resize(total);
        if (L_.hasNormals()) cloud.normals.resize(total);
        cloud_ = &cloud;

        forEachChunk(chunks, nChunks, [this, &chunks](Chunk& c) { parse(c, &c == &chunks[0]); });

        for (int i = 0; i < nChunks; ++i)
            if (chunks[i].cancelled) return fileError(ErrorCode::Cancelled, kAsciiReader, file_, {}, "cancelled");

        std::size_t points = chunks[0].points, bad = chunks[0].badLines, lines = chunks[0].numberLines + chunks[0].badLines;
        std::size_t nonFinite = chunks[0].nonFinite;
        std::size_t firstBadLine = chunks[0].firstBadRel == kNone ? kNone : L_.dataLine + chunks[0].firstBadRel;
        std::string firstBadWhat = chunks[0].firstBadWhat;
        float iMin = chunks[0].iMin, iMax = chunks[0].iMax;
        if (nChunks == 2) {
            const Chunk& c = chunks[1];
            compact(c.outBase, points, c.points);
            points += c.points;
            bad += c.badLines;
            lines += c.numberLines + c.badLines;
            nonFinite += c.nonFinite;
            if (firstBadLine == kNone && c.firstBadRel != kNone) {
                firstBadLine = L_.dataLine + chunks[0].newlines + c.firstBadRel;
                firstBadWhat = c.firstBadWhat;
            }
            iMin = std::min(iMin, c.iMin);
            iMax = std::max(iMax, c.iMax);
        }
        truncate(points);

        const std::string where = std::string(kAsciiReader) + ": " + file_.filename().string() + ": ";
        if (bad * 2 > lines)
            return fileError(ErrorCode::MalformedFile, kAsciiReader, file_, "line " + std::to_string(firstBadLine),
                             firstBadWhat + "; " + std::to_string(bad) + " of " + std::to_string(lines) +
                                 " point lines are malformed, so this is not a point table of " + std::to_string(L_.columns) + " columns");
        if (bad)
            ctx_.warn(where + "skipped " + std::to_string(bad) + " malformed line" + (bad == 1 ? "" : "s") + ", the first at line " +
                      std::to_string(firstBadLine) + " (" + firstBadWhat + ")");
        if (nonFinite)
            ctx_.warn(where + "dropped " + std::to_string(nonFinite) + " point" + (nonFinite == 1 ? "" : "s") + " with a non-finite or out of range x, y or z");
        if (L_.countLine && L_.declaredCount != points + nonFinite)
            ctx_.warn(where + "line " + std::to_string(L_.dataLine - 1) + ": the PTS count line says " + std::to_string(L_.declaredCount) +
                      " points, the file holds " + std::to_string(points + nonFinite));

        if (L_.has(CI)) normaliseIntensity(cloud.intensity, format == "pts", iMin, iMax);
        if (auto s = cloud.validate(where.substr(0, where.size() - 2)); !s) return s.error();
        ReadOutcome out;
        out.format = std::move(format);
        out.scans.push_back(std::move(scan));
        ctx_.report(1.0);
        return out;
    }

private:
    template <typename F>
    static void forEachChunk(Chunk* chunks, int n, F f) {
        if (n == 1) {
            f(chunks[0]);
            return;
        }
        std::thread worker([&] { f(chunks[1]); });
        f(chunks[0]);
        worker.join();
    }

    // Runs on the calling thread for chunk 0 (which alone reports progress) and on a worker for
    // chunk 1; each writes only its own slots [outBase, outBase + capacity).
    void parse(Chunk& c, bool reports) {
        const char* p = c.begin;
        const char* const end = c.end;
        const char sep = L_.separator;
        const int columns = L_.columns, keep = L_.neededColumns;
        const int cx = L_.column[CX], cy = L_.column[CY], cz = L_.column[CZ], ci = L_.column[CI];
        const bool rgb = L_.hasRgb(), normals = L_.hasNormals();
        Cloud& cloud = *cloud_;
        double v[64];
        std::string_view badTok;
        std::size_t line = 0, k = c.outBase;
        const std::size_t limit = c.outBase + c.capacity;
        for (std::size_t tick = 0; p < end; ++line) {
            if (++tick == kProgressStride) {
                tick = 0;
                if (ctx_.cancelled()) {
                    c.cancelled = true;
                    return;
                }
                if (reports) ctx_.report(double(p - c.begin) / double(end - c.begin));
            }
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
            if (k >= limit) break; // cannot happen (capacity is a proven bound); never write past the slice
            cloud.positions[k] = rel;
            if (ci >= 0) {
                const float i = float(v[ci]);
                cloud.intensity[k] = i;
                if (std::isfinite(i)) {
                    c.iMin = std::min(c.iMin, i);
                    c.iMax = std::max(c.iMax, i);
                }
            }
            if (rgb) cloud.rgb[k] = {toByte(v[L_.column[CR]]), toByte(v[L_.column[CG]]), toByte(v[L_.column[CB]])};
            if (normals) cloud.normals[k] = Eigen::Vector3f(float(v[L_.column[CNX]]), float(v[L_.column[CNY]]), float(v[L_.column[CNZ]]));
            ++k;
        }
        c.points = k - c.outBase;
    }

    static std::uint8_t toByte(double v) {
        if (!(v > 0)) return 0;
        if (v >= 255) return 255;
        return std::uint8_t(v + 0.5);
    }

    template <typename T>
    static void moveDown(std::vector<T>& a, std::size_t from, std::size_t to, std::size_t n) {
        if (!a.empty() && from != to) std::copy(a.begin() + std::ptrdiff_t(from), a.begin() + std::ptrdiff_t(from + n), a.begin() + std::ptrdiff_t(to));
    }
    void compact(std::size_t from, std::size_t to, std::size_t n) {
        moveDown(cloud_->positions, from, to, n);
        moveDown(cloud_->intensity, from, to, n);
        moveDown(cloud_->rgb, from, to, n);
        moveDown(cloud_->normals, from, to, n);
    }
    void truncate(std::size_t n) {
        cloud_->positions.resize(n);
        if (cloud_->hasIntensity()) cloud_->intensity.resize(n);
        if (cloud_->hasRgb()) cloud_->rgb.resize(n);
        if (cloud_->hasNormals()) cloud_->normals.resize(n);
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
