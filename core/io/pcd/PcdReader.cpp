// PCD data decoding. All three encodings write point i of the file into slot i of the cloud, and
// share one origin rule, one colour unpacking and one pass that drops non-finite points and fills
// the organised grid, so these behave the same whatever the encoding. Binary values are
// read with memcpy (the records are packed, so nothing is aligned); PCD is little endian in
// practice (PCL writes host order and every PCL platform is little endian).
#include "core/io/PcdIO.h"

#include "core/io/IoSupport.h"
#include "core/io/RecordChunks.h"
#include "core/io/TextScanner.h"
#include "core/io/ascii/LineBlocks.h"
#include "core/io/pcd/Lzf.h"
#include "core/io/pcd/PcdHeader.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <memory>
#include <optional>

namespace scantag::io {

namespace fs = std::filesystem;
using namespace detail;
using namespace pcd;

namespace {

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

Rgb8 unpackRgb(std::uint32_t bits) { return {std::uint8_t(bits >> 16), std::uint8_t(bits >> 8), std::uint8_t(bits)}; }

std::uint8_t toByte(double v) {
    if (!(v > 0)) return 0;
    if (v >= 255) return 255;
    return std::uint8_t(v + 0.5);
}

// A buffer that is not value-initialised: a staging sized for the most points a block could hold
// (two bytes a number) only becomes resident where points land, about a fifth of it. Zeroed
// vectors took 3 MB per thread, 0.6 B/pt over the goal at 10 M points.
template <typename T>
struct Scratch {
    std::unique_ptr<T[]> data;
    std::size_t size = 0;
    void ensure(std::size_t n) {
        if (n <= size) return;
        data.reset(new T[n]);
        size = n;
    }
    T& operator[](std::size_t i) { return data[i]; }
    const T& operator[](std::size_t i) const { return data[i]; }
};

// One block of PCD ascii lines, parsed by either thread before it joins the cloud in file order.
// Positions stay double here: the origin is taken from the first finite value of each axis in file
// order, which only the in-order append knows.
struct AsciiStaging {
    Scratch<double> xyz;
    Scratch<float> intensity;
    Scratch<Rgb8> rgb;
    Scratch<Eigen::Vector3f> normals;
    std::size_t points = 0, lines = 0;
    std::size_t badPoint = 0, badLine = 0; // points and lines before the first bad line
    std::string badWhat;                   // empty: the block is clean
};

class PcdDecoder {
public:
    PcdDecoder(std::string_view bytes, const fs::path& file, const TaskContext& ctx, const PcdHeader& h, const FieldMap& m)
        : bytes_(bytes), file_(file), ctx_(ctx), h_(h), m_(m) {}

    // Every encoding writes point i of the file into slot i (POINTS slots, after each decoder has
    // checked POINTS against the bytes present), then one pass drops the non-finite points.
    Status run(Cloud& cloud) {
        if (ctx_.cancelled()) return cancelled();
        Status s;
        switch (h_.encoding) {
        case PcdEncoding::Ascii: s = ascii(cloud); break;
        case PcdEncoding::Binary: s = binary(cloud); break;
        case PcdEncoding::BinaryCompressed: s = compressed(cloud); break;
        }
        if (!s) return s;
        cloud.origin = Eigen::Vector3d(axisOrigin_[0], axisOrigin_[1], axisOrigin_[2]);
        // Slot i is file point i, which is grid cell i of an organised cloud.
        dropped_ = dropNonFinitePoints(cloud, 0, cloud.isOrganised() ? cloud.grid.cellToPoint.data() : nullptr);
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
    Error cancelled() const { return fileError(ErrorCode::Cancelled, kPcdReader, file_, {}, "cancelled"); }

    std::size_t need() const { return std::size_t(h_.points) * h_.recordBytes; }

    void prepareSlots(Cloud& cloud) const {
        const std::size_t n = std::size_t(h_.points);
        const bool hasI = m_.field[RI] >= 0, hasRgb = m_.rgb >= 0 || m_.channels(), hasN = m_.normals();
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
    }

    struct Plane {
        std::size_t begin, end, valueBytes;
        int role; // a Role, kScalarRoles for packed rgb, -1 when unused
        const PcdField& field;
    };

    // A normal component alone is not kept (the cloud has normals only when all three are there).
    bool usedRole(int r) const { return (r < RNX || r > RNZ) || m_.normals(); }

    // The fields as planes of n values each, in file order (binary_compressed's layout); binary
    // records use the same list with begin as the offset within a record.
    std::vector<Plane> planesOf(std::size_t n) const {
        std::vector<Plane> planes;
        for (std::size_t f = 0; f < h_.fields.size(); ++f) {
            const PcdField& fd = h_.fields[f];
            Plane p{fd.offset * n, (fd.offset + fd.bytes()) * n, fd.bytes(), -1, fd};
            for (int r = 0; r < kScalarRoles; ++r)
                if (m_.field[r] == int(f) && usedRole(r)) p.role = r;
            if (m_.rgb == int(f)) p.role = kScalarRoles;
            if (p.begin < p.end) planes.push_back(p);
        }
        return planes;
    }

    // Records are fixed size, so two threads decode them (core/io/RecordChunks.h), each field of a
    // chunk by its own typed loop.
    Status binary(Cloud& cloud) {
        const std::size_t avail = bytes_.size() - h_.dataOffset;
        if (h_.points && avail / h_.points < h_.recordBytes)
            return byteError(h_.dataOffset, "DATA binary needs " + std::to_string(h_.points) + " records of " + std::to_string(h_.recordBytes) +
                                                " bytes (" + std::to_string(need()) + "), only " + std::to_string(avail) + " bytes remain");
        const auto* data = reinterpret_cast<const std::uint8_t*>(bytes_.data()) + h_.dataOffset;
        const std::size_t n = std::size_t(h_.points), stride = h_.recordBytes;
        prepareSlots(cloud);
        std::vector<Plane> planes;
        for (const Plane& p : planesOf(1))
            if (p.role >= 0) planes.push_back(p);
        for (const Plane& p : planes)
            if (p.role >= RX && p.role <= RZ) setAxisOrigin(p, data + p.begin, stride, n);

        const bool complete = forEachRecordChunk(n, stride, h_.dataOffset, bytes_.size(), ctx_, [&](std::size_t first, std::size_t count) {
            for (const Plane& p : planes) scatter(cloud, p, data + p.begin + first * stride, stride, first, count);
        });
        return complete ? Status{} : Status(cancelled());
    }

    // The first finite value of an axis, in file order, picks that axis's origin offset (the
    // chooseOrigin rule applied per axis: binary_compressed has x, y and z in separate planes, long
    // before a point is whole, and every encoding follows the same rule).
    void setAxisOrigin(const Plane& p, const std::uint8_t* src, std::size_t stride, std::size_t n) {
        visitType(p.field, [&](auto tag) {
            using T = decltype(tag);
            for (std::size_t i = 0; i < n; ++i) {
                T v;
                std::memcpy(&v, src + i * stride, sizeof(T));
                if (std::isfinite(double(v))) {
                    noteAxisValue(p.role - RX, double(v));
                    return;
                }
            }
        });
    }
    void noteAxisValue(int axis, double v) {
        if (axisOriginSet_[axis]) return;
        axisOrigin_[axis] = chooseOrigin(Eigen::Vector3d(v, 0, 0)).x();
        axisOriginSet_[axis] = true;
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
    // array at the point's file index. No buffer of the decoded size exists, so the load costs
    // about the cloud, in time and memory.
    Status decodePlanes(Cloud& cloud, const char* packedData, std::size_t packed, std::size_t raw, std::size_t at) {
        const std::size_t n = std::size_t(h_.points);
        prepareSlots(cloud);
        const std::vector<Plane> planes = planesOf(n);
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
                    const std::uint8_t* src = data + (cur - offset);
                    // Pieces of a plane arrive in order, so its first finite value comes first.
                    if (p.role >= RX && p.role <= RZ && !axisOriginSet_[p.role - RX]) setAxisOrigin(p, src, p.valueBytes, values);
                    scatter(cloud, p, src, p.valueBytes, (cur - p.begin) / p.valueBytes, values);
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
        return {};
    }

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

    // Values [first, first + count) of one field, `stride` bytes apart from src, into their
    // attribute slots. The axes' origins are set before.
    void scatter(Cloud& cloud, const Plane& p, const std::uint8_t* src, std::size_t stride, std::size_t first, std::size_t count) const {
        if (p.role == kScalarRoles) {
            Rgb8* out = cloud.rgb.data() + first;
            for (std::size_t i = 0; i < count; ++i) out[i] = unpackRgb(rgbBitsOf(src + stride * i));
            return;
        }
        visitType(p.field, [&](auto tag) {
            using T = decltype(tag);
            auto each = [&](auto&& put) {
                for (std::size_t i = 0; i < count; ++i) {
                    T v;
                    std::memcpy(&v, src + i * stride, sizeof(T));
                    put(first + i, v);
                }
            };
            switch (p.role) {
            case RX:
            case RY:
            case RZ: {
                const int a = p.role - RX;
                const double o = axisOrigin_[a];
                if (o == 0) each([&](std::size_t k, T v) { cloud.positions[k][a] = float(v); });
                else each([&](std::size_t k, T v) { cloud.positions[k][a] = float(double(v) - o); });
                break;
            }
            case RI: each([&](std::size_t k, T v) { cloud.intensity[k] = float(v); }); break;
            case RNX:
            case RNY:
            case RNZ: {
                const int a = p.role - RNX;
                each([&](std::size_t k, T v) { cloud.normals[k][a] = float(v); });
                break;
            }
            case RR:
            case RG:
            case RB: {
                const int c = p.role - RR;
                const double scale = m_.channelScale[c];
                each([&](std::size_t k, T v) { cloud.rgb[k][std::size_t(c)] = toByte(double(v) * scale); });
                break;
            }
            default: break;
            }
        });
    }

    static bool isSep(char c) { return c == ' ' || c == '\t' || c == '\r' || c == ',' || c == '\v' || c == '\f'; }

    // PCD ascii goes through the two-thread block parse (core/io/ascii/LineBlocks.h). It is strict,
    // as PCL is: the first malformed point line is an error. Blank lines are tolerated
    // (hand-edited files); whatever follows the POINTS-th point is not read.
    Status ascii(Cloud& cloud) {
        // Every point line holds at least one character per token plus a separator.
        const std::size_t avail = bytes_.size() - h_.dataOffset;
        if (h_.points && avail / h_.points < 2 * h_.tokensPerPoint - 1)
            return bad("line " + std::to_string(h_.dataLine), "DATA ascii: " + std::to_string(h_.points) + " points of " +
                                                               std::to_string(h_.tokensPerPoint) + " numbers cannot fit in the " +
                                                               std::to_string(avail) + " bytes that remain");
        // The role of each token on a line: a Role, kScalarRoles for packed rgb, -1 for unused.
        tokenRole_.assign(h_.tokensPerPoint, -1);
        std::size_t firstToken = 0;
        for (std::size_t f = 0; f < h_.fields.size(); ++f) {
            for (int r = 0; r <= kScalarRoles; ++r)
                if ((r < kScalarRoles ? m_.field[r] == int(f) && usedRole(r) : m_.rgb == int(f))) tokenRole_[firstToken] = std::int8_t(r);
            firstToken += std::size_t(h_.fields[f].count);
        }
        rgbIsUnsigned_ = m_.rgb >= 0 && h_.fields[std::size_t(m_.rgb)].type != 'F';
        prepareSlots(cloud);

        const char* begin = bytes_.data() + h_.dataOffset;
        const char* end = bytes_.data() + bytes_.size();
        std::size_t points = 0, lines = 0;
        std::optional<Error> failure;
        const bool complete = forEachLineBlock<AsciiStaging>(
            begin, end, [this](const char* b, const char* e, AsciiStaging& st) { parseAscii(b, e, st); },
            [&](const char*, const char* e, const AsciiStaging& st) {
                const std::size_t n = std::size_t(h_.points);
                const std::size_t take = std::min(st.points, n - points);
                appendAscii(cloud, st, points, take);
                if (!st.badWhat.empty() && points + st.badPoint < n) {
                    failure = bad("line " + std::to_string(h_.dataLine + lines + st.badLine), st.badWhat);
                    return false;
                }
                points += take;
                lines += st.lines;
                ctx_.report(double(e - bytes_.data()) / double(bytes_.size()));
                return points < n && !ctx_.cancelled();
            });
        if (failure) return *failure;
        if (!complete && points < h_.points && ctx_.cancelled()) return cancelled();
        if (points < h_.points)
            return bad("line " + std::to_string(h_.dataLine + lines),
                       "file ends after " + std::to_string(points) + " of the " + std::to_string(h_.points) + " points");
        return {};
    }

    void parseAscii(const char* p, const char* end, AsciiStaging& st) const {
        const std::size_t tokens = h_.tokensPerPoint;
        // A point line holds at least 2 * tokens - 1 bytes, and one more for its '\n' but the last.
        const std::size_t cap = std::size_t(end - p) / (2 * tokens) + 1;
        const bool hasI = m_.field[RI] >= 0, hasRgb = m_.rgb >= 0 || m_.channels(), hasN = m_.normals();
        st.xyz.ensure(3 * cap);
        if (hasI) st.intensity.ensure(cap);
        if (hasRgb) st.rgb.ensure(cap);
        if (hasN) st.normals.ensure(cap);
        st.points = st.lines = 0;
        st.badWhat.clear();
        double v[kScalarRoles] = {};
        while (p < end) {
            while (p < end && isSep(*p)) ++p;
            if (p < end && *p == '\n') {
                ++p;
                ++st.lines;
                continue;
            }
            if (p >= end) break;
            std::uint32_t bits = 0;
            std::size_t tok = 0;
            while (p < end && *p != '\n') {
                const char* t = p;
                const int role = tok < tokens ? tokenRole_[tok] : -1;
                bool ok;
                if (role == kScalarRoles) {
                    // Plain digits (what PCL writes) are the bits; anything else takes rgbToken.
                    const char* q = p + (*p == '+');
                    const char* const digits = q;
                    std::uint64_t u = 0;
                    while (q < end && q - digits < 10 && unsigned(*q - '0') < 10) u = u * 10 + unsigned(*q++ - '0');
                    if (q > digits && (q == end || isSep(*q) || *q == '\n') && u <= 0xffffffffu) {
                        bits = std::uint32_t(u);
                        p = q;
                        ok = true;
                    } else {
                        while (p < end && !isSep(*p) && *p != '\n') ++p;
                        ok = rgbToken(std::string_view(t, std::size_t(p - t)), rgbIsUnsigned_, bits);
                    }
                } else {
                    if (*p == '+') ++p;
                    double d;
                    auto [q, ec] = parseDecimal(p, end, d);
                    ok = ec == std::errc() && q > p && (q == end || isSep(*q) || *q == '\n');
                    p = q;
                    if (role >= 0) v[role] = d;
                }
                if (!ok) {
                    while (p < end && !isSep(*p) && *p != '\n') ++p;
                    st.badWhat = "'" + std::string(std::string_view(t, std::size_t(p - t)).substr(0, 40)) + "' is not a number";
                    st.badPoint = st.points;
                    st.badLine = st.lines;
                    return;
                }
                ++tok;
                while (p < end && isSep(*p)) ++p;
            }
            if (tok != tokens) {
                st.badWhat = "expected " + std::to_string(tokens) + " numbers (FIELDS x COUNT), got " + std::to_string(tok);
                st.badPoint = st.points;
                st.badLine = st.lines;
                return;
            }
            if (p < end) ++p;
            const std::size_t k = st.points++;
            ++st.lines;
            st.xyz[3 * k] = v[RX];
            st.xyz[3 * k + 1] = v[RY];
            st.xyz[3 * k + 2] = v[RZ];
            if (hasI) st.intensity[k] = float(v[RI]);
            if (m_.channels())
                st.rgb[k] = {toByte(v[RR] * m_.channelScale[0]), toByte(v[RG] * m_.channelScale[1]), toByte(v[RB] * m_.channelScale[2])};
            else if (hasRgb)
                st.rgb[k] = unpackRgb(bits);
            if (hasN) st.normals[k] = Eigen::Vector3f(float(v[RNX]), float(v[RNY]), float(v[RNZ]));
        }
    }

    // The first `take` points of a block into slots [at, at + take), in file order.
    void appendAscii(Cloud& cloud, const AsciiStaging& st, std::size_t at, std::size_t take) {
        for (std::size_t k = 0; k < take; ++k) {
            Eigen::Vector3f& out = cloud.positions[at + k];
            for (int a = 0; a < 3; ++a) {
                const double d = st.xyz[3 * k + std::size_t(a)];
                if (!axisOriginSet_[a] && std::isfinite(d)) noteAxisValue(a, d);
                out[a] = float(d - axisOrigin_[a]);
            }
        }
        if (cloud.hasIntensity()) std::copy_n(st.intensity.data.get(), take, cloud.intensity.begin() + std::ptrdiff_t(at));
        if (cloud.hasRgb()) std::copy_n(st.rgb.data.get(), take, cloud.rgb.begin() + std::ptrdiff_t(at));
        if (cloud.hasNormals()) std::copy_n(st.normals.data.get(), take, cloud.normals.begin() + std::ptrdiff_t(at));
    }

    // PCL >= 1.8 writes a float rgb field as its uint32 bits in decimal (opaque colours are NaN
    // floats); older writers printed the float. A token without '.', exponent or "nan" is the bits.
    static bool rgbToken(std::string_view tok, bool unsignedField, std::uint32_t& bits) {
        // A plain loop: find_first_of calls memchr once per character, a fifth of an ascii load.
        bool integer = true;
        for (char c : tok)
            if (c == '.' || c == 'e' || c == 'E' || c == 'n' || c == 'N' || c == 'i' || c == 'I') integer = false;
        if (unsignedField || integer) {
            std::uint64_t u = 0;
            if (!tok.empty() && tok.front() == '+') tok.remove_prefix(1);
            auto [q, ec] = std::from_chars(tok.data(), tok.data() + tok.size(), u);
            if (ec != std::errc() || q != tok.data() + tok.size() || tok.empty() || u > 0xffffffffu) return false;
            bits = std::uint32_t(u);
            return true;
        }
        double d = 0;
        if (!TextScanner::toDouble(tok, d)) return false;
        const float f = float(d);
        std::memcpy(&bits, &f, 4);
        return true;
    }

    std::string_view bytes_;
    const fs::path& file_;
    const TaskContext& ctx_;
    const PcdHeader& h_;
    const FieldMap& m_;
    std::size_t dropped_ = 0;
    double axisOrigin_[3] = {0, 0, 0};
    bool axisOriginSet_[3] = {false, false, false};
    std::vector<std::int8_t> tokenRole_; // ascii
    bool rgbIsUnsigned_ = false;         // ascii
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
