// PLY reader: ASCII and both binary encodings, any scalar type for any property. The vertices of an
// unorganised binary file (fixed-size records) are decoded by two threads.
// The whole file is in memory; binary records are decoded with memcpy (no alignment or aliasing
// assumptions), ASCII numbers with std::from_chars. Elements other than the vertices are walked
// (not just skipped by offset) because list properties make their size data-dependent, and a file
// whose faces are cut short is a damaged file we should say so about.
#include "core/io/IoSupport.h"
#include "core/io/PlyFormat.h"
#include "core/io/RecordChunks.h"
#include "core/io/TextScanner.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <limits>

namespace scantag::io {

namespace fs = std::filesystem;
using namespace detail;

namespace {

enum Role : int { RX, RY, RZ, RI, RR, RG, RB, RNX, RNY, RNZ, RROW, RCOL, kRoleCount };

std::string lower(std::string_view s) {
    std::string out(s);
    for (char& c : out)
        if (c >= 'A' && c <= 'Z') c = char(c - 'A' + 'a');
    return out;
}

int roleOf(std::string_view rawName) {
    const std::string n = lower(rawName);
    if (n == "x") return RX;
    if (n == "y") return RY;
    if (n == "z") return RZ;
    if (n == "intensity" || n == "scalar_intensity") return RI;
    if (n == "red" || n == "diffuse_red") return RR;
    if (n == "green" || n == "diffuse_green") return RG;
    if (n == "blue" || n == "diffuse_blue") return RB;
    if (n == "nx" || n == "normal_x") return RNX;
    if (n == "ny" || n == "normal_y") return RNY;
    if (n == "nz" || n == "normal_z") return RNZ;
    if (n == "row") return RROW;
    if (n == "col") return RCOL;
    return -1;
}

using Loader = double (*)(const char*);

template <typename T, bool Swap>
double load(const char* p) {
    T v;
    if constexpr (Swap) {
        char b[sizeof(T)];
        for (std::size_t i = 0; i < sizeof(T); ++i) b[i] = p[sizeof(T) - 1 - i];
        std::memcpy(&v, b, sizeof v);
    } else {
        std::memcpy(&v, p, sizeof v);
    }
    return double(v);
}

template <bool Swap>
Loader loaderFor(PlyType t) {
    switch (t) {
    case PlyType::Int8: return &load<std::int8_t, Swap>;
    case PlyType::UInt8: return &load<std::uint8_t, Swap>;
    case PlyType::Int16: return &load<std::int16_t, Swap>;
    case PlyType::UInt16: return &load<std::uint16_t, Swap>;
    case PlyType::Int32: return &load<std::int32_t, Swap>;
    case PlyType::UInt32: return &load<std::uint32_t, Swap>;
    case PlyType::Float32: return &load<float, Swap>;
    case PlyType::Float64: return &load<double, Swap>;
    }
    return nullptr;
}

Loader loaderFor(PlyType t, bool swap) { return swap ? loaderFor<true>(t) : loaderFor<false>(t); }

bool isCount(double v, double limit) { return v >= 0 && v <= limit && v == std::floor(v); }

// Turns decoded vertex values into cloud points: origin offset, colour scaling, grid cells.
class VertexSink {
public:
    VertexSink(const PlyHeader& h, const PlyElement& vertex, const std::array<int, kRoleCount>& propOfRole, Cloud& cloud)
        : cloud_(cloud), propOfRole_(propOfRole) {
        hasI_ = propOfRole[RI] >= 0;
        hasRgb_ = propOfRole[RR] >= 0 && propOfRole[RG] >= 0 && propOfRole[RB] >= 0;
        hasN_ = propOfRole[RNX] >= 0 && propOfRole[RNY] >= 0 && propOfRole[RNZ] >= 0;
        if (hasRgb_) {
            for (int r : {RR, RG, RB}) {
                const PlyType t = vertex.props[std::size_t(propOfRole[r])].type;
                // 16-bit colour channels (as LAS-derived PLYs carry) map 65535 to 255.
                rgbScale_[r - RR] = (t == PlyType::UInt16 || t == PlyType::Int16) ? 1.0 / 257.0 : 1.0;
            }
        }
        if (h.origin) {
            // Our own files: the values are already relative to the stated origin.
            cloud_.origin = *h.origin;
            originFixed_ = true;
            relative_ = true;
        }
        if (h.grid) {
            cloud_.grid.rows = (*h.grid)[0];
            cloud_.grid.cols = (*h.grid)[1];
            cloud_.grid.cellToPoint.assign(std::size_t(cloud_.grid.rows) * std::size_t(cloud_.grid.cols), -1);
        }
        cloud_.reserve(std::size_t(vertex.count), hasI_, hasRgb_, hasN_);
    }

    // v is indexed by Role. Returns false with message() set when the vertex breaks the grid.
    bool add(const double* v) {
        const Eigen::Vector3d p(v[RX], v[RY], v[RZ]);
        if (!p.allFinite()) {
            ++dropped_; // NaN positions mark "no return" in several writers; the cell stays empty
            return true;
        }
        if (!originFixed_) {
            cloud_.origin = chooseOrigin(p);
            originFixed_ = true;
        }
        const Eigen::Vector3f rel = relative_ ? Eigen::Vector3f(p.cast<float>()) : Eigen::Vector3f((p - cloud_.origin).cast<float>());
        if (!rel.allFinite()) {
            ++dropped_; // beyond float range even after the origin offset
            return true;
        }
        const std::size_t index = cloud_.positions.size();
        if (cloud_.isOrganised()) {
            const double r = v[RROW], c = v[RCOL];
            if (!(r == std::floor(r) && c == std::floor(c))) return fail("row/col are not integers");
            if (r >= 0 && c >= 0) {
                if (r >= cloud_.grid.rows || c >= cloud_.grid.cols)
                    return fail("cell (" + std::to_string(static_cast<long long>(r)) + ", " + std::to_string(static_cast<long long>(c)) +
                                ") lies outside the " + std::to_string(cloud_.grid.rows) + " x " +
                                std::to_string(cloud_.grid.cols) + " grid");
                std::int32_t& cell = cloud_.grid.cellToPoint[std::size_t(r) * std::size_t(cloud_.grid.cols) + std::size_t(c)];
                if (cell >= 0)
                    return fail("cell (" + std::to_string(static_cast<long long>(r)) + ", " + std::to_string(static_cast<long long>(c)) +
                                ") is already taken by point " + std::to_string(cell));
                cell = std::int32_t(index);
            }
        }
        cloud_.positions.push_back(rel);
        if (hasI_) cloud_.intensity.push_back(float(v[RI]));
        if (hasRgb_) cloud_.rgb.push_back({toByte(v[RR], rgbScale_[0]), toByte(v[RG], rgbScale_[1]), toByte(v[RB], rgbScale_[2])});
        if (hasN_) cloud_.normals.emplace_back(float(v[RNX]), float(v[RNY]), float(v[RNZ]));
        return true;
    }

    // Fixed-size records of an unorganised cloud, decoded by two threads (core/io/RecordChunks.h)
    // straight into the cloud's slots; the non-finite ones leave in one pass after.
    // load[r] reads role r from a record at off[r] (null when absent). False when cancelled.
    bool addRecords(const char* first, std::size_t rec, std::size_t count, const std::array<Loader, kRoleCount>& load,
                    const std::array<std::size_t, kRoleCount>& off, const TaskContext& ctx, std::size_t fileSize, std::size_t at) {
        auto decode = [&](const char* recp, double* v) {
            for (int r = 0; r < kRoleCount; ++r)
                if (load[r]) v[r] = load[r](recp + off[r]);
        };
        if (!originFixed_) {
            double v[kRoleCount] = {};
            for (std::size_t i = 0; i < count && !originFixed_; ++i) {
                decode(first + i * rec, v);
                if (const Eigen::Vector3d p(v[RX], v[RY], v[RZ]); p.allFinite()) {
                    cloud_.origin = chooseOrigin(p);
                    originFixed_ = true;
                }
            }
        }
        const std::size_t base = cloud_.positions.size();
        cloud_.positions.resize(base + count);
        if (hasI_) cloud_.intensity.resize(base + count);
        if (hasRgb_) cloud_.rgb.resize(base + count);
        if (hasN_) cloud_.normals.resize(base + count);
        const bool complete = forEachRecordChunk(count, rec, at, fileSize, ctx, [&](std::size_t from, std::size_t n) {
            double v[kRoleCount] = {};
            for (std::size_t i = from; i < from + n; ++i) {
                decode(first + i * rec, v);
                const std::size_t k = base + i;
                const Eigen::Vector3d p(v[RX], v[RY], v[RZ]);
                cloud_.positions[k] = relative_ ? Eigen::Vector3f(p.cast<float>()) : Eigen::Vector3f((p - cloud_.origin).cast<float>());
                if (hasI_) cloud_.intensity[k] = float(v[RI]);
                if (hasRgb_) cloud_.rgb[k] = {toByte(v[RR], rgbScale_[0]), toByte(v[RG], rgbScale_[1]), toByte(v[RB], rgbScale_[2])};
                if (hasN_) cloud_.normals[k] = Eigen::Vector3f(float(v[RNX]), float(v[RNY]), float(v[RNZ]));
            }
        });
        if (!complete) return false;
        // NaN positions mark "no return" in several writers; beyond float range after the origin
        // offset is no point either.
        dropped_ += dropNonFinitePoints(cloud_, base);
        return true;
    }

    const std::string& message() const { return message_; }
    std::size_t dropped() const { return dropped_; }

private:
    static std::uint8_t toByte(double v, double scale) {
        v *= scale;
        if (!(v > 0)) return 0;
        if (v >= 255) return 255;
        return std::uint8_t(v + 0.5);
    }
    bool fail(std::string m) {
        message_ = std::move(m);
        return false;
    }

    Cloud& cloud_;
    std::array<int, kRoleCount> propOfRole_;
    bool hasI_ = false, hasRgb_ = false, hasN_ = false, originFixed_ = false, relative_ = false;
    double rgbScale_[3] = {1, 1, 1};
    std::size_t dropped_ = 0;
    std::string message_;
};

struct Walk {
    std::string_view bytes;
    const PlyHeader& header;
    std::size_t vertexElement;
    std::array<int, kRoleCount> propOfRole;
    VertexSink& sink;
    const TaskContext& ctx;
    const fs::path& file;

    Error at(std::size_t byteOrLine, bool isLine, std::string_view what) const {
        return fileError(ErrorCode::MalformedFile, kPlyReader, file,
                         (isLine ? "line " : "byte ") + std::to_string(byteOrLine), what);
    }
    Error cancelled() const { return fileError(ErrorCode::Cancelled, kPlyReader, file, {}, "cancelled"); }
    std::string where(const PlyElement& e, std::uint64_t i) const {
        return "element '" + e.name + "' record " + std::to_string(i + 1) + " of " + std::to_string(e.count);
    }
    bool tick(std::uint64_t i, std::size_t pos) const {
        if (i % kProgressStride != 0) return true;
        ctx.report(double(pos) / double(bytes.size()));
        return !ctx.cancelled();
    }

    Status binary() const {
        const bool swap = (header.encoding == PlyEncoding::BinaryBigEndian) != (std::endian::native == std::endian::big);
        const char* data = bytes.data();
        const std::size_t size = bytes.size();
        std::size_t pos = header.dataOffset;
        for (std::size_t ei = 0; ei < header.elements.size(); ++ei) {
            const PlyElement& e = header.elements[ei];
            const bool isVertex = ei == vertexElement;
            std::vector<Loader> itemLoad, countLoad;
            std::vector<std::size_t> itemBytes, countBytes;
            for (const auto& p : e.props) {
                itemLoad.push_back(loaderFor(p.type, swap));
                itemBytes.push_back(plyTypeBytes(p.type));
                countLoad.push_back(loaderFor(p.countType, swap));
                countBytes.push_back(plyTypeBytes(p.countType));
            }
            std::array<Loader, kRoleCount> roleLoad{};
            for (int r = 0; r < kRoleCount; ++r)
                if (isVertex && propOfRole[r] >= 0) roleLoad[r] = itemLoad[std::size_t(propOfRole[r])];
            double v[kRoleCount] = {};

            if (!e.hasLists()) {
                const std::size_t rec = e.minBinaryBytes();
                if (rec == 0) continue;
                if (e.count > (size - pos) / rec)
                    return at(pos, false, "file ends inside element '" + e.name + "': " + std::to_string(e.count) +
                                              " records of " + std::to_string(rec) + " bytes need " +
                                              std::to_string(e.count * rec) + " bytes, " + std::to_string(size - pos) + " remain");
                if (isVertex) {
                    std::array<std::size_t, kRoleCount> roleOff{};
                    std::vector<std::size_t> propOff(e.props.size(), 0);
                    for (std::size_t k = 1; k < e.props.size(); ++k) propOff[k] = propOff[k - 1] + itemBytes[k - 1];
                    for (int r = 0; r < kRoleCount; ++r)
                        if (propOfRole[r] >= 0) roleOff[r] = propOff[std::size_t(propOfRole[r])];
                    if (!header.grid) {
                        if (!sink.addRecords(data + pos, rec, std::size_t(e.count), roleLoad, roleOff, ctx, size, pos)) return cancelled();
                        pos += e.count * rec;
                        continue;
                    }
                    for (std::uint64_t i = 0; i < e.count; ++i) {
                        const char* recp = data + pos + i * rec;
                        for (int r = 0; r < kRoleCount; ++r)
                            if (roleLoad[r]) v[r] = roleLoad[r](recp + roleOff[r]);
                        if (!sink.add(v)) return at(pos + i * rec, false, where(e, i) + ": " + sink.message());
                        if (!tick(i, pos + i * rec)) return cancelled();
                    }
                }
                pos += e.count * rec;
                continue;
            }

            std::vector<std::size_t> propOff(e.props.size(), 0);
            for (std::uint64_t i = 0; i < e.count; ++i) {
                const std::size_t recStart = pos;
                for (std::size_t k = 0; k < e.props.size(); ++k) {
                    if (e.props[k].isList) {
                        if (countBytes[k] > size - pos)
                            return at(pos, false, "file ends inside " + where(e, i) + ", list '" + e.props[k].name + "'");
                        const double n = countLoad[k](data + pos);
                        pos += countBytes[k];
                        if (!isCount(n, double(size - pos)) || std::uint64_t(n) > (size - pos) / itemBytes[k])
                            return at(pos - countBytes[k], false,
                                      "file ends inside " + where(e, i) + ": list '" + e.props[k].name + "' claims " +
                                          std::to_string(std::uint64_t(std::min(n, 1e18))) + " items of " +
                                          std::to_string(itemBytes[k]) + " bytes, only " + std::to_string(size - pos) +
                                          " bytes remain");
                        pos += std::size_t(n) * itemBytes[k];
                    } else {
                        if (itemBytes[k] > size - pos)
                            return at(pos, false, "file ends inside " + where(e, i) + ", property '" + e.props[k].name + "'");
                        propOff[k] = pos;
                        pos += itemBytes[k];
                    }
                }
                if (isVertex) {
                    for (int r = 0; r < kRoleCount; ++r)
                        if (roleLoad[r]) v[r] = roleLoad[r](data + propOff[std::size_t(propOfRole[r])]);
                    if (!sink.add(v)) return at(recStart, false, where(e, i) + ": " + sink.message());
                }
                if (!tick(i, pos)) return cancelled();
            }
        }
        return {};
    }

    Status ascii() const {
        TextScanner sc(bytes.substr(header.dataOffset), header.dataLine);
        std::vector<double> vals;
        for (std::size_t ei = 0; ei < header.elements.size(); ++ei) {
            const PlyElement& e = header.elements[ei];
            const bool isVertex = ei == vertexElement;
            vals.assign(e.props.size(), 0.0);
            double v[kRoleCount] = {};
            for (std::uint64_t i = 0; i < e.count; ++i) {
                for (std::size_t k = 0; k < e.props.size(); ++k) {
                    auto number = [&](double& out) -> Status {
                        sc.skipWhitespace();
                        const std::string_view tok = sc.token();
                        if (tok.empty())
                            return at(sc.line(), true, "file ends inside " + where(e, i) + ", property '" + e.props[k].name + "'");
                        if (!TextScanner::toDouble(tok, out))
                            return at(sc.line(), true, "'" + std::string(tok.substr(0, 40)) + "' is not a number (" + where(e, i) +
                                                           ", property '" + e.props[k].name + "')");
                        return {};
                    };
                    double d = 0;
                    if (auto s = number(d); !s) return s;
                    if (e.props[k].isList) {
                        if (!isCount(d, double(sc.remaining()) / 2 + 1))
                            return at(sc.line(), true, where(e, i) + ": list '" + e.props[k].name + "' count '" +
                                                           std::to_string(d) + "' is negative, fractional or larger than the rest of the file");
                        for (std::uint64_t j = 0, n = std::uint64_t(d); j < n; ++j) {
                            double item = 0;
                            if (auto s = number(item); !s) return s;
                        }
                    } else {
                        vals[k] = d;
                    }
                }
                if (isVertex) {
                    for (int r = 0; r < kRoleCount; ++r)
                        if (propOfRole[r] >= 0) v[r] = vals[std::size_t(propOfRole[r])];
                    if (!sink.add(v)) return at(sc.line(), true, where(e, i) + ": " + sink.message());
                }
                if (!tick(i, header.dataOffset + sc.offset())) return cancelled();
            }
        }
        return {};
    }
};

} // namespace

namespace detail {

Result<ReadOutcome> parsePly(std::string_view bytes, const fs::path& file, const TaskContext& ctx) {
    auto headerR = parsePlyHeader(bytes, file);
    if (!headerR) return headerR.error();
    const PlyHeader& h = headerR.value();

    auto bad = [&](std::size_t line, std::string_view what) {
        return fileError(ErrorCode::MalformedFile, kPlyReader, file, line ? "line " + std::to_string(line) : "", what);
    };
    std::size_t vertexElement = h.elements.size();
    for (std::size_t i = 0; i < h.elements.size(); ++i)
        if (h.elements[i].name == "vertex") {
            vertexElement = i;
            break;
        }
    if (vertexElement == h.elements.size()) return bad(0, "header declares no 'vertex' element");
    const PlyElement& vertex = h.elements[vertexElement];
    if (vertex.count > std::uint64_t(std::numeric_limits<std::int32_t>::max()))
        return bad(vertex.headerLine, "more than 2^31-1 vertices are not supported");

    std::array<int, kRoleCount> propOfRole;
    propOfRole.fill(-1);
    for (std::size_t k = 0; k < vertex.props.size(); ++k) {
        const int r = roleOf(vertex.props[k].name);
        if (r >= 0 && !vertex.props[k].isList && propOfRole[r] < 0) propOfRole[r] = int(k);
    }
    for (int r : {RX, RY, RZ})
        if (propOfRole[r] < 0)
            return bad(vertex.headerLine, std::string("vertex element has no scalar '") + "xyz"[r] + "' property");
    if (h.grid) {
        if (propOfRole[RROW] < 0 || propOfRole[RCOL] < 0)
            return bad(0, "scantag_grid comment without int properties 'row' and 'col'");
        // A sparse scan has more cells than points, but not thousands of times more; this keeps a
        // damaged comment from making us allocate gigabytes for a small file.
        const std::uint64_t cells = std::uint64_t((*h.grid)[0]) * std::uint64_t((*h.grid)[1]);
        if (cells > 64 * vertex.count + (1u << 20))
            return bad(0, "scantag_grid " + std::to_string((*h.grid)[0]) + " x " + std::to_string((*h.grid)[1]) +
                              " has far more cells than the " + std::to_string(vertex.count) + " vertices");
    } else {
        propOfRole[RROW] = propOfRole[RCOL] = -1;
    }

    Scan scan;
    scan.name = file.stem().string();
    scan.sourceFile = file;
    if (h.scannerOrigin) scan.scannerOrigin = *h.scannerOrigin;
    if (h.worldFromScan) {
        auto pose = fromRowMajor(*h.worldFromScan, std::string(kPlyReader) + ": " + file.filename().string() +
                                                       ": scantag_world_from_scan");
        if (!pose) return makeError(ErrorCode::MalformedFile, pose.error().message);
        scan.worldFromScan = pose.value();
    }

    ctx.report(0.0);
    VertexSink sink(h, vertex, propOfRole, scan.cloud);
    Walk walk{bytes, h, vertexElement, propOfRole, sink, ctx, file};
    if (auto s = h.encoding == PlyEncoding::Ascii ? walk.ascii() : walk.binary(); !s) return s.error();
    if (sink.dropped() > 0)
        ctx.warn(std::string(kPlyReader) + ": " + file.filename().string() + ": skipped " + std::to_string(sink.dropped()) +
                 " vertices with non-finite coordinates");
    if (auto s = scan.cloud.validate(std::string(kPlyReader) + ": " + file.filename().string()); !s) return s.error();
    ctx.report(1.0);

    ReadOutcome out;
    out.format = h.encoding == PlyEncoding::Ascii ? "ply-ascii"
                 : h.encoding == PlyEncoding::BinaryLittleEndian ? "ply-binary-le"
                                                                 : "ply-binary-be";
    out.scans.push_back(std::move(scan));
    return out;
}

} // namespace detail

Result<ReadOutcome> readPly(const fs::path& file, const TaskContext& ctx) {
    auto bytes = readWholeFile(file, kPlyReader);
    if (!bytes) return bytes.error();
    return parsePly(bytes->view(), file, ctx);
}

} // namespace scantag::io
