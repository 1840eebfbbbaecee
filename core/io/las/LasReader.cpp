// LAS point decoding. The header parser has already proved that every declared record lies in the
// buffer, so the loop indexes records directly; it runs in blocks of kProgressStride points with
// the progress report and the cancel check between blocks, which keeps the inner loop tight.
#include "core/io/LasIO.h"

#include "core/io/IoSupport.h"
#include "core/io/las/LasFormat.h"
#include "core/io/las/LasHeader.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace scantag::io {

namespace fs = std::filesystem;
using namespace las;
using detail::fileError;

namespace {

std::string formatRange(double lo, double hi) {
    std::string s;
    detail::appendShortest(s, lo);
    s += "..";
    detail::appendShortest(s, hi);
    return s;
}

// The colour depth is a property of the writer, not of each point: a file is 8-bit only if no
// channel anywhere exceeds 255 (OR-ing all values answers that without a branch per point). The
// scan stops at the first block that proves 16-bit colour, which in practice is the first: reading
// every record ahead of the decode would make the whole file resident at once.
int colourShift(const char* base, std::size_t stride, std::size_t n, int rgbOffset) {
    constexpr std::size_t kBlock = 4096;
    std::uint16_t any = 0;
    for (std::size_t begin = 0; begin < n && any <= 255; begin += kBlock) {
        const std::size_t end = std::min(n, begin + kBlock);
        for (std::size_t i = begin; i < end; ++i) {
            const char* p = base + i * stride + rgbOffset;
            any |= std::uint16_t(loadLe<std::uint16_t>(p) | loadLe<std::uint16_t>(p + 2) | loadLe<std::uint16_t>(p + 4));
        }
    }
    return any > 255 ? 8 : 0;
}

struct IntBounds {
    std::int32_t lo[3] = {std::numeric_limits<std::int32_t>::max(), std::numeric_limits<std::int32_t>::max(),
                          std::numeric_limits<std::int32_t>::max()};
    std::int32_t hi[3] = {std::numeric_limits<std::int32_t>::min(), std::numeric_limits<std::int32_t>::min(),
                          std::numeric_limits<std::int32_t>::min()};
};

// Compares the stated header bounds with the decoded ones; a writer that forgot to update them
// is common enough that this is a warning, and we never use the stated values.
void crossCheckBounds(const LasHeader& h, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, const fs::path& file,
                      const TaskContext& ctx) {
    bool agree = true;
    for (int k = 0; k < 3; ++k) {
        const double tol = std::abs(h.scale[k]) + 1e-6; // one quantisation step, plus a micrometre for rounding
        if (!(std::abs(h.boundsMin[k] - lo[k]) <= tol && std::abs(h.boundsMax[k] - hi[k]) <= tol)) agree = false;
    }
    if (agree) return;
    std::string msg = std::string(kLasReader) + ": " + file.filename().string() + ": header: stated bounds";
    for (int k = 0; k < 3; ++k) msg += std::string(k ? ", " : " ") + "xyz"[k] + " " + formatRange(h.boundsMin[k], h.boundsMax[k]);
    msg += " disagree with the points'";
    for (int k = 0; k < 3; ++k) msg += std::string(k ? ", " : " ") + "xyz"[k] + " " + formatRange(lo[k], hi[k]);
    ctx.warn(msg + "; the header bounds are ignored");
}

Status decodePoints(std::string_view bytes, const LasHeader& h, const fs::path& file, const TaskContext& ctx, Cloud& cloud) {
    const std::size_t n = std::size_t(h.pointCount);
    if (n == 0) return {};
    const char* base = bytes.data() + h.pointDataOffset;
    const std::size_t stride = h.recordLength;
    const int rgbOffset = kPointFormats[std::size_t(h.pointFormat)].rgbOffset;

    auto world = [&](const char* rec, int k) { return double(loadLe<std::int32_t>(rec + kXOffset + 4 * k)) * h.scale[k] + h.offset[k]; };
    cloud.origin = detail::chooseOrigin(Eigen::Vector3d(world(base, 0), world(base, 1), world(base, 2)));
    const Eigen::Vector3d shift = h.offset - cloud.origin;

    cloud.reserve(n, true, rgbOffset >= 0, false);
    cloud.positions.resize(n);
    cloud.intensity.resize(n);
    if (rgbOffset >= 0) cloud.rgb.resize(n);
    const int colourBits = rgbOffset >= 0 ? colourShift(base, stride, n, rgbOffset) : 0;

    IntBounds ib;
    constexpr float kIntensityScale = 1.0f / 65535.0f;
    for (std::size_t begin = 0; begin < n; begin += detail::kProgressStride) {
        if (ctx.cancelled())
            return fileError(ErrorCode::Cancelled, kLasReader, file,
                             "point record " + std::to_string(begin + 1) + " of " + std::to_string(n), "cancelled");
        ctx.report(double(begin) / double(n));
        const std::size_t end = std::min(n, begin + detail::kProgressStride);
        for (std::size_t i = begin; i < end; ++i) {
            const char* rec = base + i * stride;
            Eigen::Vector3f& p = cloud.positions[i];
            for (int k = 0; k < 3; ++k) {
                const std::int32_t v = loadLe<std::int32_t>(rec + kXOffset + 4 * k);
                ib.lo[k] = std::min(ib.lo[k], v);
                ib.hi[k] = std::max(ib.hi[k], v);
                p[k] = float(double(v) * h.scale[k] + shift[k]);
            }
            cloud.intensity[i] = float(loadLe<std::uint16_t>(rec + kIntensityOffset)) * kIntensityScale;
            if (rgbOffset >= 0) {
                const char* c = rec + rgbOffset;
                cloud.rgb[i] = {std::uint8_t(loadLe<std::uint16_t>(c) >> colourBits), std::uint8_t(loadLe<std::uint16_t>(c + 2) >> colourBits),
                                std::uint8_t(loadLe<std::uint16_t>(c + 4) >> colourBits)};
            }
        }
    }

    // Scaling is monotonic, so the extreme integers give the extreme coordinates (a negative
    // scale swaps them), and if those are finite floats after the origin shift, so is every point.
    Eigen::Vector3d lo, hi;
    for (int k = 0; k < 3; ++k) {
        const double a = double(ib.lo[k]) * h.scale[k] + h.offset[k], b = double(ib.hi[k]) * h.scale[k] + h.offset[k];
        lo[k] = std::min(a, b);
        hi[k] = std::max(a, b);
        constexpr double kFloatMax = double(std::numeric_limits<float>::max());
        if (!(std::abs(lo[k] - cloud.origin[k]) < kFloatMax && std::abs(hi[k] - cloud.origin[k]) < kFloatMax))
            return fileError(ErrorCode::MalformedFile, kLasReader, file, "header",
                             std::string("the ") + "xyz"[k] + " scale and offset put points at " + formatRange(lo[k], hi[k]) +
                                 ", beyond the range a point cloud can hold");
    }
    crossCheckBounds(h, lo, hi, file, ctx);
    return {};
}

} // namespace

bool looksLikeLas(std::string_view firstBytes) { return firstBytes.size() >= 4 && firstBytes.substr(0, 4) == "LASF"; }

Result<ReadOutcome> parseLasBytes(std::string_view bytes, const fs::path& nameForMessages, const TaskContext& ctx) {
    auto header = parseLasHeader(bytes, nameForMessages, ctx);
    if (!header) return header.error();
    Scan scan;
    scan.name = nameForMessages.stem().string();
    scan.sourceFile = nameForMessages;
    ctx.report(0.0);
    if (auto s = decodePoints(bytes, header.value(), nameForMessages, ctx, scan.cloud); !s) return s.error();
    if (auto s = scan.cloud.validate(std::string(kLasReader) + ": " + nameForMessages.filename().string()); !s) return s.error();
    ctx.report(1.0);
    ReadOutcome out;
    out.format = header->formatName();
    out.scans.push_back(std::move(scan));
    return out;
}

Result<ReadOutcome> readLas(const fs::path& file, const TaskContext& ctx) {
    auto bytes = detail::readWholeFile(file, kLasReader);
    if (!bytes) return bytes.error();
    return parseLasBytes(bytes->view(), file, ctx);
}

} // namespace scantag::io
