#include "core/rfid/TagPayload.h"

#include "core/rfid/Crc16.h"

#include <cmath>
#include <limits>

namespace scantag::rfid {

namespace {

constexpr std::uint8_t kMagic0 = 'S', kMagic1 = 'T';

// Presence-mask bits: the eight dimensions in Field order, then these.
constexpr int kBitOpenings = 8, kBitColour = 9, kBitPosition = 10, kBitLabel = 11;
constexpr std::uint16_t kKnownBits = 0x0fff;

double scaleOf(Field f) {
    switch (f) {
    case Field::AreaM2: return 1e4;
    case Field::VolumeM3: return 1e6;
    default: return 1e3;
    }
}

std::string_view unitOf(Field f) {
    switch (f) {
    case Field::AreaM2: return "cm²";
    case Field::VolumeM3: return "cm³";
    default: return "mm";
    }
}

class Writer {
public:
    void u8(std::uint8_t v) { b.push_back(v); }
    void u16(std::uint16_t v) { u8(std::uint8_t(v >> 8)); u8(std::uint8_t(v)); }
    void u32(std::uint32_t v) { u16(std::uint16_t(v >> 16)); u16(std::uint16_t(v)); }
    std::vector<std::uint8_t> b;
};

class Reader {
public:
    Reader(std::span<const std::uint8_t> bytes, std::size_t end) : b_(bytes), end_(end) {}
    bool has(std::size_t n) const { return pos_ + n <= end_; }
    std::uint8_t u8() { return b_[pos_++]; }
    std::uint16_t u16() { const auto hi = u8(); return std::uint16_t(hi << 8 | u8()); }
    std::uint32_t u32() { const auto hi = u16(); return std::uint32_t(hi) << 16 | u16(); }
    std::size_t pos() const { return pos_; }
    void skip(std::size_t n) { pos_ += n; }

private:
    std::span<const std::uint8_t> b_;
    std::size_t end_;
    std::size_t pos_ = 0;
};

Error encodeError(std::string what) { return makeError(ErrorCode::InvalidArgument, "tag payload encoder: " + what); }
Error decodeError(std::string what) { return makeError(ErrorCode::MalformedFile, "tag payload: " + what); }

std::string hex16(std::uint16_t v) {
    static constexpr char d[] = "0123456789abcdef";
    return std::string("0x") + d[v >> 12] + d[(v >> 8) & 15] + d[(v >> 4) & 15] + d[v & 15];
}

} // namespace

double quantiseDimension(Field f, double value) {
    const double scale = scaleOf(f);
    return double(std::llround(value * scale)) / scale;
}

double quantisePositionM(double valueM) { return double(std::llround(valueM * 1e3)) / 1e3; }

Result<std::vector<std::uint8_t>> encodeTagPayload(const TagRecord& t) {
    if (auto issue = validateTag(t)) return encodeError(issue->column + ": " + issue->problem);
    // Unknown has no payload code: a payload exists to say which element the tag is on.
    if (t.element == Element::Unknown) return encodeError("element: a payload needs a known element");
    std::uint16_t mask = 0;
    for (int i = 0; i < kFieldCount; ++i)
        if (t.has(Field(i))) mask = std::uint16_t(mask | (1u << i));
    if (t.colour) mask |= 1u << kBitColour;
    if (t.position) mask |= 1u << kBitPosition;
    if (!t.label.empty()) mask |= 1u << kBitLabel;

    Writer w;
    w.u8(kMagic0);
    w.u8(kMagic1);
    w.u8(kPayloadVersion);
    w.u16(0); // length, patched below
    w.u8(std::uint8_t(t.element));
    w.u8(std::uint8_t(t.kind));
    w.u16(mask);
    for (int i = 0; i < kFieldCount - 1; ++i) {
        const Field f = Field(i);
        const auto& v = t.dimension(f);
        if (!v) continue;
        // Compare in double before converting: llround of a huge value is undefined.
        const double units = std::round(*v * scaleOf(f));
        if (units < 1 || units > double(std::numeric_limits<std::uint32_t>::max()))
            return encodeError(std::string(columnName(f)) + ": " + std::to_string(*v) + " is " + std::to_string(units) +
                               " " + std::string(unitOf(f)) + "; the payload holds 1..4294967295 " +
                               std::string(unitOf(f)));
        w.u32(std::uint32_t(units));
    }
    if (t.openings) {
        if (*t.openings > 255) return encodeError("openings: " + std::to_string(*t.openings) + " is more than 255");
        w.u8(std::uint8_t(*t.openings));
    }
    if (t.colour) {
        w.u8(t.colour->r);
        w.u8(t.colour->g);
        w.u8(t.colour->b);
    }
    if (t.position) {
        for (int k = 0; k < 3; ++k) {
            const double mm = std::round((*t.position)[k] * 1e3);
            if (mm < double(std::numeric_limits<std::int32_t>::min()) || mm > double(std::numeric_limits<std::int32_t>::max()))
                return encodeError(std::string(1, "xyz"[k]) + ": " + std::to_string((*t.position)[k]) +
                                   " m is outside +-2147483.647 m");
            w.u32(std::uint32_t(std::int32_t(mm)));
        }
    }
    if (!t.label.empty()) {
        w.u8(std::uint8_t(t.label.size())); // validateTag bounds it by kMaxLabelBytes
        for (char c : t.label) w.u8(std::uint8_t(c));
    }
    const std::size_t total = w.b.size() + 2;
    w.b[3] = std::uint8_t(total >> 8);
    w.b[4] = std::uint8_t(total);
    w.u16(crc16Ccitt(w.b));
    return std::move(w.b);
}

Result<TagRecord> decodeTagPayload(std::span<const std::uint8_t> bytes) {
    const std::size_t n = bytes.size();
    if (n > kPayloadMaxBytes)
        return decodeError("oversize: " + std::to_string(n) + " bytes; a payload is at most " +
                           std::to_string(kPayloadMaxBytes));
    if (n < kPayloadMinBytes)
        return decodeError("truncated: " + std::to_string(n) + " bytes; the smallest payload is " +
                           std::to_string(kPayloadMinBytes));
    if (bytes[0] != kMagic0 || bytes[1] != kMagic1)
        return decodeError("bad magic " + hex16(std::uint16_t(bytes[0] << 8 | bytes[1])) + " (expected 0x5354, \"ST\")");
    if (bytes[2] != kPayloadVersion)
        return decodeError("unsupported version " + std::to_string(bytes[2]) + " (this build reads version " +
                           std::to_string(kPayloadVersion) + ")");
    const std::size_t declared = std::size_t(bytes[3]) << 8 | bytes[4];
    if (declared < kPayloadMinBytes)
        return decodeError("declared length " + std::to_string(declared) + " is below the minimum " +
                           std::to_string(kPayloadMinBytes));
    if (declared > n)
        return decodeError("truncated: declares " + std::to_string(declared) + " bytes, got " + std::to_string(n));
    for (std::size_t i = declared; i < n; ++i)
        if (bytes[i] != 0)
            return decodeError(std::to_string(n - declared) + " bytes after the " + std::to_string(declared) +
                               "-byte payload are not zero padding");
    const std::uint16_t stored = std::uint16_t(bytes[declared - 2] << 8 | bytes[declared - 1]);
    const std::uint16_t computed = crc16Ccitt(bytes.first(declared - 2));
    if (stored != computed) return decodeError("CRC mismatch: stored " + hex16(stored) + ", computed " + hex16(computed));

    Reader r(bytes, declared - 2);
    r.skip(5);
    TagRecord t;
    const std::uint8_t element = r.u8(), kind = r.u8();
    if (element < 1 || element > kElementCount) return decodeError("unknown element code " + std::to_string(element));
    if (kind >= kKindCount) return decodeError("unknown kind code " + std::to_string(kind));
    t.element = Element(element);
    t.kind = Kind(kind);
    const std::uint16_t mask = r.u16();
    if (mask & ~kKnownBits) return decodeError("unknown field bits in mask " + hex16(mask));
    auto truncatedField = [&](std::string_view field) {
        return decodeError("truncated: " + std::string(field) + " runs past the CRC at byte " + std::to_string(declared - 2));
    };
    for (int i = 0; i < kFieldCount - 1; ++i) {
        if (!(mask & (1u << i))) continue;
        const Field f = Field(i);
        if (!r.has(4)) return truncatedField(columnName(f));
        const std::uint32_t units = r.u32();
        if (units == 0) return decodeError(std::string(columnName(f)) + ": 0 " + std::string(unitOf(f)) + " (must be > 0)");
        t.dimension(f) = double(units) / scaleOf(f);
    }
    if (mask & (1u << kBitOpenings)) {
        if (!r.has(1)) return truncatedField("openings");
        t.openings = r.u8();
    }
    if (mask & (1u << kBitColour)) {
        if (!r.has(3)) return truncatedField("colour");
        Rgb c;
        c.r = r.u8();
        c.g = r.u8();
        c.b = r.u8();
        t.colour = c;
    }
    if (mask & (1u << kBitPosition)) {
        if (!r.has(12)) return truncatedField("position");
        Eigen::Vector3d p;
        for (int k = 0; k < 3; ++k) p[k] = double(std::int32_t(r.u32())) / 1e3;
        t.position = p;
    }
    if (mask & (1u << kBitLabel)) {
        if (!r.has(1)) return truncatedField("label");
        const std::size_t len = r.u8();
        if (len == 0) return decodeError("label: length 0 (an empty label is left out of the mask)");
        if (len > kMaxLabelBytes)
            return decodeError("label: " + std::to_string(len) + " bytes; at most " + std::to_string(kMaxLabelBytes));
        if (!r.has(len)) return truncatedField("label");
        for (std::size_t i = 0; i < len; ++i) t.label += char(r.u8());
    }
    if (r.pos() != declared - 2)
        return decodeError(std::to_string(declared - 2 - r.pos()) + " bytes between the last field and the CRC");
    if (auto issue = validateTag(t)) return decodeError(issue->column + ": " + issue->problem);
    return t;
}

} // namespace scantag::rfid
