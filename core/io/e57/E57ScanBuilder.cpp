#include "core/io/e57/E57ScanBuilder.h"

#include "core/io/IoSupport.h"
#include "core/io/e57/E57RecordReader.h"

#include <algorithm>
#include <cmath>
#include <limits>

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
    double lo = 0, span = 1;
};

Mapping mappingFor(const Limits& limits, const Field& field) {
    if (limits.present && limits.maximum > limits.minimum && std::isfinite(limits.maximum - limits.minimum))
        return {true, limits.minimum, limits.maximum - limits.minimum};
    double lo = 0, hi = 0;
    if (field.declaredRange(lo, hi) && hi > lo && std::isfinite(hi - lo)) return {true, lo, hi - lo};
    return {};
}

float unitClamp(double v) { return float(std::clamp(std::isfinite(v) ? v : 0.0, 0.0, 1.0)); }

std::uint8_t toByte(double v) {
    if (!(v > 0)) return 0;
    if (v >= 255) return 255;
    return std::uint8_t(v + 0.5);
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

    std::vector<std::vector<double>> cols;
    bool originChosen = false;
    std::size_t invalid = 0, nonFinite = 0, badIndex = 0;
    ctx.report(0.0);
    while (rr.recordsLeft() > 0) {
        if (ctx.cancelled()) return file.error({}, subject + ": cancelled", ErrorCode::Cancelled);
        auto got = rr.next(detail::kProgressStride, wanted, cols);
        if (!got) return got.error();
        const std::size_t n = got.value();
        const double* a = cols[std::size_t(cartesian ? ix : ir)].data();
        const double* b = cols[std::size_t(cartesian ? iy : iaz)].data();
        const double* c = cols[std::size_t(cartesian ? iz : iel)].data();
        const double* inv = iInvalid >= 0 ? cols[std::size_t(iInvalid)].data() : nullptr;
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
                const double v = cols[std::size_t(ii)][i];
                cloud.intensity.push_back(intensityMap.ok ? unitClamp((v - intensityMap.lo) / intensityMap.span) : float(v));
            }
            if (hasRgb) {
                Rgb8 px;
                const int idx[3] = {ired, igreen, iblue};
                for (int ch = 0; ch < 3; ++ch) {
                    const double v = cols[std::size_t(idx[ch])][i];
                    px[std::size_t(ch)] = toByte(colourMap[ch].ok ? (v - colourMap[ch].lo) / colourMap[ch].span * 255.0 : v);
                }
                cloud.rgb.push_back(px);
            }
            if (hasN)
                cloud.normals.emplace_back(float(cols[std::size_t(inx)][i]), float(cols[std::size_t(iny)][i]), float(cols[std::size_t(inz)][i]));
        }
        ctx.report(rr.fractionDone());
    }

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
