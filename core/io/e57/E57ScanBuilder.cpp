#include "core/io/e57/E57ScanBuilder.h"

#include "core/io/IoSupport.h"
#include "core/io/e57/E57RecordReader.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <optional>
#include <semaphore>
#include <thread>
#include <utility>

namespace scantag::io::e57 {

namespace {

int findField(const ScanDesc& d, std::string_view name) {
    for (std::size_t i = 0; i < d.fields.size(); ++i) {
        const std::string& n = d.fields[i].name;
        if (n == name) return int(i);
        // Extension fields carry whatever namespace prefix the writer declared ("nor:normalX").
        if (n.size() > name.size() + 1 && n.compare(n.size() - name.size(), name.size(), name) == 0 && n[n.size() - name.size() - 1] == ':')
            return int(i);
    }
    return -1;
}

// Linear map of [lo, hi] onto [0, scale]; `ok` false when no usable range is known.
struct Mapping {
    bool ok = false;
    double lo = 0;
    double perSpan = 1; // 1 / (hi - lo): a multiply per value, as a divide per channel and point
                        // was a fifth of an E57 load
};

Mapping mappingFor(const Limits& limits, const Field& field) {
    if (limits.present && limits.maximum > limits.minimum && std::isfinite(limits.maximum - limits.minimum))
        return {true, limits.minimum, 1.0 / (limits.maximum - limits.minimum)};
    double lo = 0, hi = 0;
    if (field.declaredRange(lo, hi) && hi > lo && std::isfinite(hi - lo)) return {true, lo, 1.0 / (hi - lo)};
    return {};
}

float unitClamp(double v) { return float(std::clamp(std::isfinite(v) ? v : 0.0, 0.0, 1.0)); }

std::uint8_t toByte(double v) {
    if (!(v > 0)) return 0;
    if (v >= 255) return 255;
    return std::uint8_t(v + 0.5);
}

// Decodes the records batch by batch on a worker thread, one batch ahead of use(cols, n, done),
// which runs on the calling thread in record order; done is the fraction of the section decoded.
// use returns false to stop (it sets `failure`); a decoding error stops too and lands in `failure`.
// Returns whether every record was used.
template <typename Use>
bool forEachBatch(RecordReader& rr, const std::vector<bool>& wanted, Use&& use, std::optional<Error>& failure) {
    struct Batch {
        std::vector<std::vector<double>> cols;
        std::size_t n = 0;
        double done = 0;
        std::optional<Error> error;
        bool last = false;
    };
    Batch batch[2];
    std::binary_semaphore empty[2]{std::binary_semaphore(1), std::binary_semaphore(1)};
    std::binary_semaphore full[2]{std::binary_semaphore(0), std::binary_semaphore(0)};
    std::atomic<bool> stop{false};
    if (rr.recordsLeft() == 0) return true;
    std::thread producer([&] {
        for (std::size_t i = 0;; ++i) {
            Batch& b = batch[i % 2];
            empty[i % 2].acquire();
            if (stop.load()) return;
            auto got = rr.next(detail::kProgressStride, wanted, b.cols);
            if (got) b.n = got.value();
            else b.error = got.error();
            b.done = rr.fractionDone();
            b.last = !got || rr.recordsLeft() == 0;
            full[i % 2].release();
            if (b.last) return;
        }
    });
    bool ok = true;
    for (std::size_t i = 0;; ++i) {
        Batch& b = batch[i % 2];
        full[i % 2].acquire();
        if (b.error) {
            failure = std::move(b.error);
            ok = false;
        } else if (!use(std::as_const(b.cols), b.n, b.done)) {
            ok = false;
        }
        const bool last = b.last;
        // The producer is at most one batch ahead, so the slot freed here is the only one it can
        // be waiting for; it sees `stop` once it has it.
        if (!ok) stop.store(true);
        empty[i % 2].release();
        if (!ok || last) break;
    }
    producer.join();
    return ok;
}

} // namespace

Result<Scan> buildScan(PagedFile& file, const ScanDesc& d, std::string scanName, const TaskContext& ctx) {
    const std::string subject = scanName.empty() ? "scan" : "scan '" + scanName + "'";
    Scan scan;
    scan.name = std::move(scanName);
    scan.sourceFile = file.file();
    scan.worldFromScan = d.pose;

    auto reader = RecordReader::open(file, d);
    if (!reader) return reader.error();
    RecordReader& rr = reader.value();

    const int ix = findField(d, "cartesianX"), iy = findField(d, "cartesianY"), iz = findField(d, "cartesianZ");
    const int ir = findField(d, "sphericalRange"), iaz = findField(d, "sphericalAzimuth"), iel = findField(d, "sphericalElevation");
    const bool cartesian = ix >= 0 && iy >= 0 && iz >= 0;
    const bool spherical = !cartesian && ir >= 0 && iaz >= 0 && iel >= 0;
    if (!cartesian && !spherical) {
        if (rr.recordsLeft() == 0) return scan; // nothing to place, nothing wrong
        return file.error("XML byte " + std::to_string(d.xmlOffset),
                          subject + " has neither cartesianX/Y/Z nor sphericalRange/Azimuth/Elevation fields", ErrorCode::UnsupportedFormat);
    }
    const int iInvalid = findField(d, cartesian ? "cartesianInvalidState" : "sphericalInvalidState");
    const int ii = findField(d, "intensity");
    const int ired = findField(d, "colorRed"), igreen = findField(d, "colorGreen"), iblue = findField(d, "colorBlue");
    const int inx = findField(d, "normalX"), iny = findField(d, "normalY"), inz = findField(d, "normalZ");
    const int irow = findField(d, "rowIndex"), icol = findField(d, "columnIndex");
    const bool hasI = ii >= 0, hasRgb = ired >= 0 && igreen >= 0 && iblue >= 0, hasN = inx >= 0 && iny >= 0 && inz >= 0;
    const bool hasGrid = irow >= 0 && icol >= 0;

    std::vector<bool> wanted(d.fields.size(), false);
    for (int k : {cartesian ? ix : ir, cartesian ? iy : iaz, cartesian ? iz : iel, iInvalid})
        if (k >= 0) wanted[std::size_t(k)] = true;
    if (hasI) wanted[std::size_t(ii)] = true;
    if (hasRgb) wanted[std::size_t(ired)] = wanted[std::size_t(igreen)] = wanted[std::size_t(iblue)] = true;
    if (hasN) wanted[std::size_t(inx)] = wanted[std::size_t(iny)] = wanted[std::size_t(inz)] = true;
    if (hasGrid) wanted[std::size_t(irow)] = wanted[std::size_t(icol)] = true;

    const Mapping intensityMap = hasI ? mappingFor(d.intensity, d.fields[std::size_t(ii)]) : Mapping{};
    Mapping colourMap[3];
    if (hasRgb) {
        colourMap[0] = mappingFor(d.red, d.fields[std::size_t(ired)]);
        colourMap[1] = mappingFor(d.green, d.fields[std::size_t(igreen)]);
        colourMap[2] = mappingFor(d.blue, d.fields[std::size_t(iblue)]);
    }
    const double colourByte[3] = {255.0 * colourMap[0].perSpan, 255.0 * colourMap[1].perSpan, 255.0 * colourMap[2].perSpan};

    Cloud& cloud = scan.cloud;
    // plausibleRecords() is bounded by the section's bytes; the cap keeps a file of zero-bit
    // fields from reserving far ahead of what it decodes (push_back grows beyond it if needed).
    const std::size_t expected = std::size_t(std::min<std::uint64_t>(rr.plausibleRecords(), 1u << 24));
    cloud.reserve(expected, hasI, hasRgb, hasN);
    std::vector<std::int32_t> rowOf, colOf; // dropped once the grid is built
    if (hasGrid) {
        rowOf.reserve(expected);
        colOf.reserve(expected);
    }

    bool originChosen = false;
    std::size_t invalid = 0, nonFinite = 0, badIndex = 0;
    ctx.report(0.0);
    // Unpacking the records (page checksums, bit streams) runs on a second thread, one batch ahead
    // of the conversion below: the two stages cost about the same.
    std::optional<Error> failure;
    const bool complete = forEachBatch(rr, wanted, [&](const std::vector<std::vector<double>>& cols, std::size_t n, double done) {
        if (ctx.cancelled()) {
            failure = file.error({}, subject + ": cancelled", ErrorCode::Cancelled);
            return false;
        }
        const double* a = cols[std::size_t(cartesian ? ix : ir)].data();
        const double* b = cols[std::size_t(cartesian ? iy : iaz)].data();
        const double* c = cols[std::size_t(cartesian ? iz : iel)].data();
        const double* inv = iInvalid >= 0 ? cols[std::size_t(iInvalid)].data() : nullptr;
        const double* in = hasI ? cols[std::size_t(ii)].data() : nullptr;
        const double* colour[3] = {};
        if (hasRgb)
            for (int ch = 0; ch < 3; ++ch) colour[ch] = cols[std::size_t(ch == 0 ? ired : ch == 1 ? igreen : iblue)].data();
        for (std::size_t i = 0; i < n; ++i) {
            if (inv && inv[i] != 0) {
                ++invalid;
                continue;
            }
            Eigen::Vector3d p;
            if (cartesian) {
                p = {a[i], b[i], c[i]};
            } else {
                const double ce = std::cos(c[i]);
                p = {a[i] * ce * std::cos(b[i]), a[i] * ce * std::sin(b[i]), a[i] * std::sin(c[i])};
            }
            if (!p.allFinite()) {
                ++nonFinite;
                continue;
            }
            if (!originChosen) {
                cloud.origin = detail::chooseOrigin(p);
                originChosen = true;
            }
            const Eigen::Vector3f rel = (p - cloud.origin).cast<float>();
            if (!rel.allFinite()) {
                ++nonFinite;
                continue;
            }
            if (hasGrid) {
                const double r = cols[std::size_t(irow)][i], q = cols[std::size_t(icol)][i];
                // Integer fields are integral by construction; the limit keeps the cell arithmetic in range.
                if (std::abs(r) > 2e9 || std::abs(q) > 2e9) {
                    ++badIndex;
                    continue;
                }
                rowOf.push_back(std::int32_t(r));
                colOf.push_back(std::int32_t(q));
            }
            cloud.positions.push_back(rel);
            if (hasI) {
                const double v = in[i];
                cloud.intensity.push_back(intensityMap.ok ? unitClamp((v - intensityMap.lo) * intensityMap.perSpan) : float(v));
            }
            if (hasRgb) {
                Rgb8 px;
                for (int ch = 0; ch < 3; ++ch) {
                    const double v = colour[ch][i];
                    px[std::size_t(ch)] = toByte(colourMap[ch].ok ? (v - colourMap[ch].lo) * colourByte[ch] : v);
                }
                cloud.rgb.push_back(px);
            }
            if (hasN)
                cloud.normals.emplace_back(float(cols[std::size_t(inx)][i]), float(cols[std::size_t(iny)][i]), float(cols[std::size_t(inz)][i]));
        }
        ctx.report(done);
        return true;
    }, failure);
    if (!complete) return *failure;

    if (hasI && !intensityMap.ok && !cloud.intensity.empty()) {
        const auto [lo, hi] = std::minmax_element(cloud.intensity.begin(), cloud.intensity.end());
        const double l = *lo, span = double(*hi) - double(*lo);
        for (float& v : cloud.intensity) v = span > 0 && std::isfinite(span) ? unitClamp((v - l) / span) : unitClamp(v);
    }

    std::size_t duplicateCells = 0;
    if (hasGrid && !cloud.empty()) {
        const auto [rlo, rhi] = std::minmax_element(rowOf.begin(), rowOf.end());
        const auto [clo, chi] = std::minmax_element(colOf.begin(), colOf.end());
        std::int64_t r0 = *rlo, r1 = *rhi, c0 = *clo, c1 = *chi;
        const IndexBounds& ib = d.indexBounds;
        if (ib.present && ib.rowMin <= r0 && ib.rowMax >= r1 && ib.colMin <= c0 && ib.colMax >= c1) {
            r0 = ib.rowMin;
            r1 = ib.rowMax;
            c0 = ib.colMin;
            c1 = ib.colMax;
        }
        const std::uint64_t rows = std::uint64_t(r1 - r0 + 1), colsN = std::uint64_t(c1 - c0 + 1);
        const std::uint64_t cells = rows * colsN;
        if (rows > std::uint64_t(std::numeric_limits<int>::max()) || colsN > std::uint64_t(std::numeric_limits<int>::max()) ||
            cells > 64 * std::uint64_t(cloud.size()) + (1u << 20)) {
            ctx.warn(file.error({}, subject + ": row/column indices span " + std::to_string(rows) + " x " + std::to_string(colsN) +
                                        " cells for " + std::to_string(cloud.size()) + " points; the grid is not kept")
                         .message);
        } else {
            GridLayout& g = cloud.grid;
            g.rows = int(rows);
            g.cols = int(colsN);
            g.cellToPoint.assign(std::size_t(cells), -1);
            for (std::size_t i = 0; i < cloud.size(); ++i) {
                std::int32_t& cell = g.cellToPoint[std::size_t(rowOf[i] - r0) * std::size_t(colsN) + std::size_t(colOf[i] - c0)];
                if (cell >= 0) ++duplicateCells;
                else cell = std::int32_t(i);
            }
        }
    }
    if (invalid || nonFinite || badIndex || duplicateCells)
        ctx.info(std::string(kReader) + ": " + file.file().filename().string() + ": " + subject + ": skipped " + std::to_string(invalid) +
                 " records flagged invalid, " + std::to_string(nonFinite) + " with non-finite coordinates, " + std::to_string(badIndex) +
                 " with absurd row/column indices; " + std::to_string(duplicateCells) + " points share a grid cell with an earlier one");
    if (auto s = cloud.validate(std::string(kReader) + ": " + file.file().filename().string() + ": " + subject); !s) return s.error();
    ctx.report(1.0);
    return scan;
}

} // namespace scantag::io::e57
