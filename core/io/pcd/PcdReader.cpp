// PCD data decoding. All three encodings feed one PointSink, so NaN handling, the origin offset,
// colour unpacking and the organised grid behave the same whatever the encoding. Binary values are
// read with memcpy (the records are packed, so nothing is aligned); PCD is little endian in
// practice (PCL writes host order and every PCL platform is little endian).
#include "core/io/PcdIO.h"

#include "core/io/IoSupport.h"
#include "core/io/TextScanner.h"
#include "core/io/pcd/Lzf.h"
#include "core/io/pcd/PcdHeader.h"

#include <charconv>
#include <cmath>
#include <cstring>
#include <memory>

namespace scantag::io {

namespace fs = std::filesystem;
using namespace detail;
using namespace pcd;

namespace {

using Loader = double (*)(const std::uint8_t*);

template <typename T>
double load(const std::uint8_t* p) {
    T v;
    std::memcpy(&v, p, sizeof v);
    return double(v);
}

Loader loaderFor(const PcdField& f) {
    switch (f.type) {
    case 'F': return f.size == 8 ? &load<double> : &load<float>;
    case 'U':
        switch (f.size) {
        case 1: return &load<std::uint8_t>;
        case 2: return &load<std::uint16_t>;
        case 4: return &load<std::uint32_t>;
        default: return &load<std::uint64_t>;
        }
    default:
        switch (f.size) {
        case 1: return &load<std::int8_t>;
        case 2: return &load<std::int16_t>;
        case 4: return &load<std::int32_t>;
        default: return &load<std::int64_t>;
        }
    }
}

// RR, RG, RB are colour stored as three separate fields (x y z r g b), used only when there is
// no packed rgb / rgba field.
enum Role { RX, RY, RZ, RI, RNX, RNY, RNZ, RR, RG, RB, kScalarRoles };

// Which header field plays which part; -1 when absent.
struct FieldMap {
    int field[kScalarRoles] = {-1, -1, -1, -1, -1, -1, -1, -1, -1, -1};
    int rgb = -1; // "rgb" or "rgba", 4 bytes, unpacked from its bits
    double channelScale[3] = {1, 1, 1}; // separate channels: to 0..255
    bool normals() const { return field[RNX] >= 0 && field[RNY] >= 0 && field[RNZ] >= 0; }
    bool channels() const { return field[RR] >= 0 && field[RG] >= 0 && field[RB] >= 0; }
};

Result<FieldMap> mapFields(const PcdHeader& h, const fs::path& file, const TaskContext& ctx) {
    static constexpr std::string_view kNames[kScalarRoles] = {"x", "y", "z", "intensity", "normal_x", "normal_y", "normal_z", "r", "g", "b"};
    static constexpr std::string_view kLongNames[3] = {"red", "green", "blue"};
    FieldMap m;
    auto usable = [&](int idx, std::string_view why) {
        if (idx < 0) return -1;
        if (h.fields[std::size_t(idx)].count != 1) {
            ctx.warn(std::string(kPcdReader) + ": " + file.filename().string() + ": line " + std::to_string(h.fieldsLine) + ": field '" +
                     h.fields[std::size_t(idx)].name + "' has COUNT " + std::to_string(h.fields[std::size_t(idx)].count) +
                     ", not 1; it is skipped" + std::string(why));
            return -1;
        }
        return idx;
    };
    for (int r = 0; r < kScalarRoles; ++r) m.field[r] = usable(h.find(kNames[r]), "");
    for (int r : {RR, RG, RB})
        if (m.field[r] < 0) m.field[r] = usable(h.find(kLongNames[r - RR]), "");
    for (int r : {RX, RY, RZ})
        if (m.field[r] < 0)
            return fileError(ErrorCode::MalformedFile, kPcdReader, file, "line " + std::to_string(h.fieldsLine),
                             "FIELDS has no usable '" + std::string(kNames[r]) + "' (COUNT 1) field");
    int rgb = h.find("rgb");
    if (rgb < 0) rgb = h.find("rgba");
    rgb = usable(rgb, "");
    if (rgb >= 0 && h.fields[std::size_t(rgb)].size != 4) {
        ctx.warn(std::string(kPcdReader) + ": " + file.filename().string() + ": line " + std::to_string(h.fieldsLine) + ": field '" +
                 h.fields[std::size_t(rgb)].name + "' is not 4 bytes, so it is not packed colour; it is skipped");
        rgb = -1;
    }
    m.rgb = rgb;
    if (rgb >= 0 || !m.channels()) {
        m.field[RR] = m.field[RG] = m.field[RB] = -1; // packed colour wins; a lone channel is not colour
    } else {
        for (int r : {RR, RG, RB}) {
            const PcdField& f = h.fields[std::size_t(m.field[r])];
            // 16-bit channels (as LAS-derived clouds carry) map 65535 to 255, like the PLY reader.
            m.channelScale[r - RR] = f.type != 'F' && f.size == 2 ? 1.0 / 257.0 : 1.0;
        }
    }
    return m;
}

std::uint32_t rgbBitsOf(const std::uint8_t* p) {
    std::uint32_t bits;
    std::memcpy(&bits, p, 4);
    return bits;
}

std::uint8_t toByte(double v) {
    if (!(v > 0)) return 0;
    if (v >= 255) return 255;
    return std::uint8_t(v + 0.5);
}

// Turns decoded values into the cloud: origin offset, NaN policy, grid cells.
class PointSink {
public:
    PointSink(const PcdHeader& h, const FieldMap& m, Cloud& cloud)
        : cloud_(cloud), hasI_(m.field[RI] >= 0), hasRgb_(m.rgb >= 0 || m.channels()), channels_(m.channels()), hasN_(m.normals()) {
        for (int k = 0; k < 3; ++k) channelScale_[k] = m.channelScale[k];
        if (h.height > 1) {
            cloud_.grid.rows = int(h.height);
            cloud_.grid.cols = int(h.width);
            cloud_.grid.cellToPoint.assign(std::size_t(h.points), -1);
        }
        cloud_.reserve(std::size_t(h.points), hasI_, hasRgb_, hasN_);
    }

    // v is indexed by Role; `cell` is the point's index in the file.
    void add(const double* v, std::uint32_t rgbBits, std::size_t cell) {
        const Eigen::Vector3d p(v[RX], v[RY], v[RZ]);
        if (!p.allFinite()) {
            ++dropped_;
            return;
        }
        if (!originSet_) {
            cloud_.origin = chooseOrigin(p);
            originSet_ = true;
        }
        const Eigen::Vector3f rel = (p - cloud_.origin).cast<float>();
        if (!rel.allFinite()) {
            ++dropped_; // beyond float range even relative to the first point
            return;
        }
        if (cloud_.isOrganised()) cloud_.grid.cellToPoint[cell] = std::int32_t(cloud_.positions.size());
        cloud_.positions.push_back(rel);
        if (hasI_) cloud_.intensity.push_back(float(v[RI]));
        if (channels_)
            cloud_.rgb.push_back({toByte(v[RR] * channelScale_[0]), toByte(v[RG] * channelScale_[1]), toByte(v[RB] * channelScale_[2])});
        else if (hasRgb_)
            cloud_.rgb.push_back({std::uint8_t(rgbBits >> 16), std::uint8_t(rgbBits >> 8), std::uint8_t(rgbBits)});
        if (hasN_) cloud_.normals.emplace_back(float(v[RNX]), float(v[RNY]), float(v[RNZ]));
    }
    std::size_t dropped() const { return dropped_; }

private:
    Cloud& cloud_;
    bool hasI_, hasRgb_, channels_, hasN_;
    double channelScale_[3] = {1, 1, 1};
    bool originSet_ = false;
    std::size_t dropped_ = 0;
};

class PcdDecoder {
public:
    PcdDecoder(std::string_view bytes, const fs::path& file, const TaskContext& ctx, const PcdHeader& h, const FieldMap& m)
        : bytes_(bytes), file_(file), ctx_(ctx), h_(h), m_(m) {}

    Status run(Cloud& cloud) {
        // Each decoder checks POINTS against the bytes present before it builds the sink, whose
        // constructor reserves POINTS slots.
        Status s;
        switch (h_.encoding) {
        case PcdEncoding::Ascii: s = ascii(cloud); break;
        case PcdEncoding::Binary: s = binary(cloud); break;
        case PcdEncoding::BinaryCompressed: s = compressed(cloud); break;
        }
        if (!s) return s;
        if (dropped_ && !cloud.isOrganised())
            ctx_.warn(std::string(kPcdReader) + ": " + file_.filename().string() + ": " + std::to_string(dropped_) + " of " +
                      std::to_string(h_.points) + " points have a non-finite x, y or z and were dropped");
        return {};
    }

private:
    Error bad(std::string_view position, std::string_view what) const {
        return fileError(ErrorCode::MalformedFile, kPcdReader, file_, position, what);
    }
    Error byteError(std::size_t at, std::string_view what) const { return bad("byte " + std::to_string(at), what); }
    bool tick(std::size_t i, std::size_t pos) const {
        if (i % kProgressStride != 0) return true;
        ctx_.report(double(pos) / double(bytes_.size()));
        return !ctx_.cancelled();
    }
    Error cancelled() const { return fileError(ErrorCode::Cancelled, kPcdReader, file_, {}, "cancelled"); }

    // Field j of point i lives at base[j] + i * step[j]: packed records and planes differ only in
    // these two numbers.
    Status planes(Cloud& cloud, const std::uint8_t* const* base, const std::size_t* step, std::size_t progressBase,
                  std::size_t progressSpan) {
        PointSink sink(h_, m_, cloud);
        Loader load[kScalarRoles] = {};
        for (int r = 0; r < kScalarRoles; ++r)
            if (m_.field[r] >= 0) load[r] = loaderFor(h_.fields[std::size_t(m_.field[r])]);
        double v[kScalarRoles] = {};
        const std::size_t n = std::size_t(h_.points);
        for (std::size_t i = 0; i < n; ++i) {
            if (!tick(i, progressBase + (n ? progressSpan * i / n : 0))) return cancelled();
            for (int r = 0; r < kScalarRoles; ++r)
                if (load[r]) v[r] = load[r](base[r] + i * step[r]);
            const std::uint32_t bits = m_.rgb >= 0 ? rgbBitsOf(base[kScalarRoles] + i * step[kScalarRoles]) : 0;
            sink.add(v, bits, i);
        }
        dropped_ = sink.dropped();
        return {};
    }

    std::size_t need() const { return std::size_t(h_.points) * h_.recordBytes; }

    Status binary(Cloud& cloud) {
        const std::size_t avail = bytes_.size() - h_.dataOffset;
        if (h_.points && avail / h_.points < h_.recordBytes)
            return byteError(h_.dataOffset, "DATA binary needs " + std::to_string(h_.points) + " records of " + std::to_string(h_.recordBytes) +
                                                " bytes (" + std::to_string(need()) + "), only " + std::to_string(avail) + " bytes remain");
        const auto* data = reinterpret_cast<const std::uint8_t*>(bytes_.data()) + h_.dataOffset;
        const std::uint8_t* base[kScalarRoles + 1] = {};
        std::size_t step[kScalarRoles + 1] = {};
        for (int r = 0; r <= kScalarRoles; ++r) {
            const int f = r < kScalarRoles ? m_.field[r] : m_.rgb;
            if (f < 0) continue;
            base[r] = data + h_.fields[std::size_t(f)].offset;
            step[r] = h_.recordBytes;
        }
        return planes(cloud, base, step, h_.dataOffset, need());
    }

    Status compressed(Cloud& cloud) {
        const std::size_t at = h_.dataOffset;
        const std::size_t avail = bytes_.size() - at;
        if (avail < 8) return byteError(at, "DATA binary_compressed needs an 8-byte size header, only " + std::to_string(avail) + " bytes remain");
        std::uint32_t packed = 0, raw = 0;
        std::memcpy(&packed, bytes_.data() + at, 4);
        std::memcpy(&raw, bytes_.data() + at + 4, 4);
        if (packed > avail - 8)
            return byteError(at, "compressed size " + std::to_string(packed) + " exceeds the " + std::to_string(avail - 8) + " bytes that remain");
        if (raw != need())
            return byteError(at + 4, "uncompressed size " + std::to_string(raw) + " differs from POINTS x record size = " +
                                         std::to_string(need()));
        if (std::uint64_t(raw) > kLzfMaxExpansion * std::uint64_t(packed) + 8)
            return byteError(at + 4, "uncompressed size " + std::to_string(raw) + " is impossible for " + std::to_string(packed) +
                                         " bytes of LZF data");
        return decodePlanes(cloud, bytes_.data() + at + 8, packed, raw, at + 8);
    }

    // PCL stores each field as a plane: all points' values of field 0, then of field 1, ... The
    // LZF stream is decoded in windows and each piece of a plane goes straight to its attribute
    // array at the point's file index; a last pass drops non-finite points and closes the gaps.
    // No buffer of the decoded size exists, so the load costs about the cloud, in time and memory.
    // x, y and z come in separate planes, long before a point is whole, so each axis takes its
    // origin offset from its own first finite value (the chooseOrigin rule applied per axis).
    Status decodePlanes(Cloud& cloud, const char* packedData, std::size_t packed, std::size_t raw, std::size_t at) {
        const std::size_t n = std::size_t(h_.points);
        const bool hasI = m_.field[RI] >= 0, channels = m_.channels(), hasRgb = m_.rgb >= 0 || channels, hasN = m_.normals();
        if (h_.height > 1) {
            cloud.grid.rows = int(h_.height);
            cloud.grid.cols = int(h_.width);
            cloud.grid.cellToPoint.assign(n, -1);
        }
        cloud.reserve(n, hasI, hasRgb, hasN);
        cloud.positions.resize(n);
        if (hasI) cloud.intensity.resize(n);
        if (hasRgb) cloud.rgb.resize(n);
        if (hasN) cloud.normals.resize(n);

        std::vector<Plane> planes;
        for (std::size_t f = 0; f < h_.fields.size(); ++f) {
            const PcdField& fd = h_.fields[f];
            Plane p{fd.offset * n, (fd.offset + fd.bytes()) * n, fd.bytes(), -1, fd};
            for (int r = 0; r < kScalarRoles; ++r)
                if (m_.field[r] == int(f)) p.role = r;
            if (m_.rgb == int(f)) p.role = kScalarRoles;
            if (p.begin < p.end) planes.push_back(p);
        }
        std::size_t plane = 0;
        const LzfChunkFn take = [&](const std::uint8_t* data, std::size_t offset, std::size_t len) -> std::ptrdiff_t {
            ctx_.report((double(at) + double(packed) * double(offset) / double(raw)) / double(bytes_.size()));
            if (ctx_.cancelled()) return -1;
            const std::size_t stop = offset + len;
            std::size_t cur = offset;
            while (cur < stop && plane < planes.size()) {
                const Plane& p = planes[plane];
                const std::size_t upTo = std::min(stop, p.end);
                if (p.role < 0) {
                    cur = upTo; // a field we do not keep: no value boundaries to respect
                } else {
                    const std::size_t values = (upTo - cur) / p.valueBytes;
                    if (values == 0) break; // a value straddles the chunk end: it comes again
                    scatter(cloud, p, data + (cur - offset), (cur - p.begin) / p.valueBytes, values);
                    cur += values * p.valueBytes;
                }
                if (cur == p.end) ++plane;
            }
            return std::ptrdiff_t(cur - offset);
        };
        std::string problem;
        std::size_t problemAt = 0;
        const auto* in = reinterpret_cast<const std::uint8_t*>(packedData);
        const std::ptrdiff_t got = raw ? lzfDecodeStream(in, packed, raw, take, problem, problemAt) : 0;
        if (got == kLzfStopped) return cancelled();
        if (got < 0) return byteError(at + problemAt, "LZF data is corrupt: " + problem);
        if (std::size_t(got) != raw || plane != planes.size())
            return byteError(at, "LZF data decodes to " + std::to_string(got) + " bytes, the header says " + std::to_string(raw));
        cloud.origin = Eigen::Vector3d(axisOrigin_[0], axisOrigin_[1], axisOrigin_[2]);
        dropNonFinite(cloud);
        return {};
    }

    struct Plane {
        std::size_t begin, end, valueBytes;
        int role; // a Role, kScalarRoles for packed rgb, -1 when unused
        const PcdField& field;
    };

    template <typename F>
    static void visitType(const PcdField& f, F&& fn) {
        switch (f.type) {
        case 'F': f.size == 8 ? fn(double{}) : fn(float{}); return;
        case 'U':
            switch (f.size) {
            case 1: fn(std::uint8_t{}); return;
            case 2: fn(std::uint16_t{}); return;
            case 4: fn(std::uint32_t{}); return;
            default: fn(std::uint64_t{}); return;
            }
        default:
            switch (f.size) {
            case 1: fn(std::int8_t{}); return;
            case 2: fn(std::int16_t{}); return;
            case 4: fn(std::int32_t{}); return;
            default: fn(std::int64_t{}); return;
            }
        }
    }

    // Values [first, first + count) of one plane into their attribute slots.
    void scatter(Cloud& cloud, const Plane& p, const std::uint8_t* src, std::size_t first, std::size_t count) {
        if (p.role == kScalarRoles) {
            Rgb8* out = cloud.rgb.data() + first;
            for (std::size_t i = 0; i < count; ++i) {
                const std::uint32_t bits = rgbBitsOf(src + 4 * i);
                out[i] = {std::uint8_t(bits >> 16), std::uint8_t(bits >> 8), std::uint8_t(bits)};
            }
            return;
        }
        visitType(p.field, [&](auto tag) {
            using T = decltype(tag);
            auto each = [&](auto&& put) {
                for (std::size_t i = 0; i < count; ++i) {
                    T v;
                    std::memcpy(&v, src + i * sizeof(T), sizeof(T));
                    put(first + i, double(v));
                }
            };
            switch (p.role) {
            case RX:
            case RY:
            case RZ: {
                const int a = p.role - RX;
                each([&](std::size_t k, double v) {
                    if (!axisOriginSet_[a] && std::isfinite(v)) {
                        axisOrigin_[a] = chooseOrigin(Eigen::Vector3d(v, 0, 0)).x();
                        axisOriginSet_[a] = true;
                    }
                    cloud.positions[k][a] = float(v - axisOrigin_[a]);
                });
                break;
            }
            case RI: each([&](std::size_t k, double v) { cloud.intensity[k] = float(v); }); break;
            case RNX:
            case RNY:
            case RNZ: {
                const int a = p.role - RNX;
                each([&](std::size_t k, double v) { cloud.normals[k][a] = float(v); });
                break;
            }
            case RR:
            case RG:
            case RB: {
                const int c = p.role - RR;
                const double scale = m_.channelScale[c];
                each([&](std::size_t k, double v) { cloud.rgb[k][std::size_t(c)] = toByte(v * scale); });
                break;
            }
            default: break;
            }
        });
    }

    // Points whose x, y or z is not finite (in the file, or past float range from the origin)
    // leave the cloud; the others move down over the gaps, and grid cells learn their index.
    void dropNonFinite(Cloud& cloud) {
        const std::size_t n = cloud.positions.size();
        const bool organised = cloud.isOrganised();
        std::size_t k = 0;
        for (std::size_t i = 0; i < n; ++i) {
            if (!cloud.positions[i].allFinite()) continue;
            if (k != i) {
                cloud.positions[k] = cloud.positions[i];
                if (cloud.hasIntensity()) cloud.intensity[k] = cloud.intensity[i];
                if (cloud.hasRgb()) cloud.rgb[k] = cloud.rgb[i];
                if (cloud.hasNormals()) cloud.normals[k] = cloud.normals[i];
            }
            if (organised) cloud.grid.cellToPoint[i] = std::int32_t(k);
            ++k;
        }
        dropped_ = n - k;
        cloud.positions.resize(k);
        if (cloud.hasIntensity()) cloud.intensity.resize(k);
        if (cloud.hasRgb()) cloud.rgb.resize(k);
        if (cloud.hasNormals()) cloud.normals.resize(k);
    }

    static bool isSep(char c) { return c == ' ' || c == '\t' || c == '\r' || c == ',' || c == '\v' || c == '\f'; }

    Status ascii(Cloud& cloud) {
        // Token index of each used field, and whether rgb is stored as integer bits.
        std::size_t tokenOf[kScalarRoles + 1] = {};
        std::size_t firstToken = 0;
        std::vector<std::size_t> firstOfField(h_.fields.size());
        for (std::size_t f = 0; f < h_.fields.size(); ++f) {
            firstOfField[f] = firstToken;
            firstToken += std::size_t(h_.fields[f].count);
        }
        for (int r = 0; r <= kScalarRoles; ++r) {
            const int f = r < kScalarRoles ? m_.field[r] : m_.rgb;
            tokenOf[r] = f >= 0 ? firstOfField[std::size_t(f)] : std::size_t(-1);
        }
        const bool rgbIsUnsigned = m_.rgb >= 0 && h_.fields[std::size_t(m_.rgb)].type != 'F';
        // Every point line holds at least one character per token plus a separator.
        const std::size_t avail = bytes_.size() - h_.dataOffset;
        if (h_.points && avail / h_.points < 2 * h_.tokensPerPoint - 1)
            return bad("line " + std::to_string(h_.dataLine), "DATA ascii: " + std::to_string(h_.points) + " points of " +
                                                               std::to_string(h_.tokensPerPoint) + " numbers cannot fit in the " +
                                                               std::to_string(avail) + " bytes that remain");
        PointSink sink(h_, m_, cloud);
        const char* p = bytes_.data() + h_.dataOffset;
        const char* end = bytes_.data() + bytes_.size();
        std::size_t line = h_.dataLine;
        double v[kScalarRoles] = {};
        const std::size_t n = std::size_t(h_.points);
        for (std::size_t i = 0; i < n; ++i) {
            if (!tick(i, std::size_t(p - bytes_.data()))) return cancelled();
            // Blank lines between points are tolerated (hand-edited files).
            for (;;) {
                while (p < end && isSep(*p)) ++p;
                if (p < end && *p == '\n') {
                    ++p;
                    ++line;
                    continue;
                }
                break;
            }
            if (p >= end)
                return bad("line " + std::to_string(line), "file ends after " + std::to_string(i) + " of the " + std::to_string(n) + " points");
            std::uint32_t bits = 0;
            std::size_t tok = 0;
            while (p < end && *p != '\n') {
                const char* t = p;
                while (p < end && !isSep(*p) && *p != '\n') ++p;
                const std::string_view token(t, std::size_t(p - t));
                double d = 0;
                if (tok == tokenOf[kScalarRoles]) {
                    if (!rgbToken(token, rgbIsUnsigned, bits)) return badToken(line, token);
                } else {
                    bool wanted = false;
                    for (int r = 0; r < kScalarRoles; ++r)
                        if (tok == tokenOf[r]) {
                            if (!number(token, d)) return badToken(line, token);
                            v[r] = d;
                            wanted = true;
                        }
                    if (!wanted && !number(token, d)) return badToken(line, token);
                }
                ++tok;
                while (p < end && isSep(*p)) ++p;
            }
            if (tok != h_.tokensPerPoint)
                return bad("line " + std::to_string(line), "expected " + std::to_string(h_.tokensPerPoint) + " numbers (FIELDS x COUNT), got " +
                                                             std::to_string(tok));
            if (p < end) {
                ++p;
                ++line;
            }
            sink.add(v, bits, i);
        }
        dropped_ = sink.dropped();
        return {};
    }

    static bool number(std::string_view tok, double& out) { return TextScanner::toDouble(tok, out); }

    // PCL >= 1.8 writes a float rgb field as its uint32 bits in decimal (opaque colours are NaN
    // floats); older writers printed the float. A token without '.', exponent or "nan" is the bits.
    static bool rgbToken(std::string_view tok, bool unsignedField, std::uint32_t& bits) {
        const bool integer = tok.find_first_of(".eEnNiI") == std::string_view::npos;
        if (unsignedField || integer) {
            std::uint64_t u = 0;
            if (!tok.empty() && tok.front() == '+') tok.remove_prefix(1);
            auto [q, ec] = std::from_chars(tok.data(), tok.data() + tok.size(), u);
            if (ec != std::errc() || q != tok.data() + tok.size() || tok.empty() || u > 0xffffffffu) return false;
            bits = std::uint32_t(u);
            return true;
        }
        double d = 0;
        if (!number(tok, d)) return false;
        const float f = float(d);
        std::memcpy(&bits, &f, 4);
        return true;
    }

    Error badToken(std::size_t line, std::string_view tok) const {
        return bad("line " + std::to_string(line), "'" + std::string(tok.substr(0, 40)) + "' is not a number");
    }

    std::string_view bytes_;
    const fs::path& file_;
    const TaskContext& ctx_;
    const PcdHeader& h_;
    const FieldMap& m_;
    std::size_t dropped_ = 0;
    double axisOrigin_[3] = {0, 0, 0};
    bool axisOriginSet_[3] = {false, false, false};
};

Eigen::Isometry3d viewpointPose(const PcdHeader& h) {
    const auto& v = h.viewpoint;
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.linear() = Eigen::Quaterniond(v[3], v[4], v[5], v[6]).normalized().toRotationMatrix();
    pose.translation() = Eigen::Vector3d(v[0], v[1], v[2]);
    return pose;
}

} // namespace

bool looksLikePcd(std::string_view b) {
    b = b.substr(0, 1024);
    std::size_t pos = 0;
    for (int lines = 0; lines < 16 && pos < b.size(); ++lines) {
        while (pos < b.size() && (b[pos] == ' ' || b[pos] == '\t' || b[pos] == '\r' || b[pos] == '\n')) ++pos;
        const std::size_t eol = std::min(b.find('\n', pos), b.size());
        const std::string_view line = b.substr(pos, eol - pos);
        if (line.starts_with("#")) {
            if (line.find(".PCD") != std::string_view::npos) return true;
        } else {
            return line.starts_with("VERSION") || line.starts_with("FIELDS");
        }
        pos = eol;
    }
    return false;
}

Result<ReadOutcome> parsePcdBytes(std::string_view bytes, const fs::path& file, const TaskContext& ctx) {
    auto header = parsePcdHeader(bytes, file);
    if (!header) return header.error();
    const PcdHeader& h = header.value();
    auto fields = mapFields(h, file, ctx);
    if (!fields) return fields.error();
    Scan scan;
    scan.name = file.stem().string();
    scan.sourceFile = file;
    scan.worldFromScan = viewpointPose(h);
    if (auto s = PcdDecoder(bytes, file, ctx, h, fields.value()).run(scan.cloud); !s) return s.error();
    if (auto s = scan.cloud.validate(std::string(kPcdReader) + ": " + file.filename().string()); !s) return s.error();
    ReadOutcome out;
    out.format = h.encoding == PcdEncoding::Ascii ? "pcd-ascii" : h.encoding == PcdEncoding::Binary ? "pcd-binary" : "pcd-binary-compressed";
    out.scans.push_back(std::move(scan));
    ctx.report(1.0);
    return out;
}

Result<ReadOutcome> readPcd(const fs::path& file, const TaskContext& ctx) {
    auto bytes = readWholeFile(file, kPcdReader);
    if (!bytes) return bytes.error();
    return parsePcdBytes(bytes->view(), file, ctx);
}

} // namespace scantag::io
