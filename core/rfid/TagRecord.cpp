#include "core/rfid/TagRecord.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace scantag::rfid {

namespace {

constexpr std::array<std::string_view, kElementCount> kElementNames{
    "wall", "floor", "ceiling", "opening", "molding", "column", "table", "wardrobe", "chair", "sofa"};
constexpr std::array<std::string_view, kKindCount> kKindNames{
    "", "door", "window", "closet", "hole", "wall", "cylinder", "square", "chair", "sofa"};
constexpr std::array<std::string_view, kFieldCount> kFieldNames{
    "length_m", "width_m", "height_m", "depth_m", "area_m2", "volume_m3", "leg_length_m", "leg_separation_m", "openings"};

constexpr Kind kOpeningKinds[] = {Kind::Door, Kind::Window, Kind::Closet, Kind::Hole};
constexpr Kind kMoldingKinds[] = {Kind::Door, Kind::Window, Kind::WallMolding};
constexpr Kind kColumnKinds[] = {Kind::Cylinder, Kind::Square};
constexpr Kind kChairKinds[] = {Kind::Chair};
constexpr Kind kSofaKinds[] = {Kind::Sofa};

using F = Field;
using Mask = std::array<bool, kFieldCount>;

constexpr Mask mask(std::initializer_list<Field> fields) {
    Mask m{};
    for (Field f : fields) m[std::size_t(f)] = true;
    return m;
}

// Table 1 of the paper, made precise. Where the paper lists "dimension" loosely, the required set
// is what the detection stage needs to find the element; extra measures a surveyor may record
// are allowed but optional (a molding's profile, a wall's opening count).
const std::array<ElementRule, kElementCount> kRules{{
    {Element::Wall, {}, false, mask({F::LengthM, F::HeightM}), mask({F::LengthM, F::HeightM, F::Openings})},
    {Element::Floor, {}, false, mask({F::AreaM2}), mask({F::AreaM2})},
    {Element::Ceiling, {}, false, mask({F::AreaM2}), mask({F::AreaM2})},
    {Element::Opening, kOpeningKinds, true, mask({F::WidthM, F::HeightM}), mask({F::WidthM, F::HeightM})},
    {Element::Molding, kMoldingKinds, true, mask({F::LengthM}), mask({F::LengthM, F::WidthM, F::DepthM})},
    {Element::Column, kColumnKinds, true, mask({F::WidthM, F::HeightM}), mask({F::WidthM, F::HeightM})},
    {Element::Table, {}, false, mask({F::HeightM, F::AreaM2}), mask({F::HeightM, F::AreaM2})},
    {Element::Wardrobe, {}, false, mask({F::WidthM, F::DepthM, F::HeightM}), mask({F::WidthM, F::DepthM, F::HeightM})},
    {Element::Chair, kChairKinds, false, mask({F::LegLengthM, F::LegSeparationM}),
     mask({F::LegLengthM, F::LegSeparationM})},
    {Element::Sofa, kSofaKinds, false, mask({F::AreaM2, F::VolumeM3}), mask({F::AreaM2, F::VolumeM3})},
}};

int hexDigit(char c) {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
}

std::string num(double v) {
    char buf[32];
    const int n = std::snprintf(buf, sizeof buf, "%g", v);
    return std::string(buf, std::size_t(n));
}

} // namespace

std::string_view toString(Element e) {
    if (e == Element::Unknown) return {};
    const int i = int(e) - 1;
    return i >= 0 && i < kElementCount ? kElementNames[std::size_t(i)] : std::string_view("?");
}

std::string_view toString(Kind k) {
    const int i = int(k);
    return i >= 0 && i < kKindCount ? kKindNames[std::size_t(i)] : std::string_view("?");
}

std::optional<Element> parseElement(std::string_view name) {
    if (name.empty()) return Element::Unknown;
    for (std::size_t i = 0; i < kElementNames.size(); ++i)
        if (kElementNames[i] == name) return Element(i + 1);
    return std::nullopt;
}

std::optional<Kind> parseKind(std::string_view name) {
    for (std::size_t i = 0; i < kKindNames.size(); ++i)
        if (kKindNames[i] == name) return Kind(i);
    return std::nullopt;
}

std::string toHex(Rgb c) {
    static constexpr char digits[] = "0123456789abcdef";
    std::string s = "#";
    for (std::uint8_t v : {c.r, c.g, c.b}) {
        s += digits[v >> 4];
        s += digits[v & 15];
    }
    return s;
}

std::optional<Rgb> parseHexColour(std::string_view s) {
    if (s.size() != 7 || s[0] != '#') return std::nullopt;
    std::uint8_t v[3];
    for (int i = 0; i < 3; ++i) {
        const int hi = hexDigit(s[std::size_t(1 + 2 * i)]), lo = hexDigit(s[std::size_t(2 + 2 * i)]);
        if (hi < 0 || lo < 0) return std::nullopt;
        v[i] = std::uint8_t(hi * 16 + lo);
    }
    return Rgb{v[0], v[1], v[2]};
}

std::string_view columnName(Field f) { return kFieldNames[std::size_t(f)]; }

bool TagRecord::operator==(const TagRecord& o) const {
    // Eigen's == on vectors is elementwise-all, which is what we want; spelled out because
    // optional<Vector3d> has no defaulted comparison.
    const bool samePos = position.has_value() == o.position.has_value() && (!position || *position == *o.position);
    return samePos && epc == o.epc && element == o.element && kind == o.kind && lengthM == o.lengthM &&
           widthM == o.widthM && heightM == o.heightM && depthM == o.depthM && areaM2 == o.areaM2 &&
           volumeM3 == o.volumeM3 && legLengthM == o.legLengthM && legSeparationM == o.legSeparationM &&
           openings == o.openings && colour == o.colour && label == o.label && rssiDbm == o.rssiDbm &&
           antenna == o.antenna && readCount == o.readCount && firstSeenUs == o.firstSeenUs &&
           lastSeenUs == o.lastSeenUs;
}

std::optional<double>& TagRecord::dimension(Field f) {
    return const_cast<std::optional<double>&>(static_cast<const TagRecord&>(*this).dimension(f));
}

const std::optional<double>& TagRecord::dimension(Field f) const {
    switch (f) {
    case Field::LengthM: return lengthM;
    case Field::WidthM: return widthM;
    case Field::HeightM: return heightM;
    case Field::DepthM: return depthM;
    case Field::AreaM2: return areaM2;
    case Field::VolumeM3: return volumeM3;
    case Field::LegLengthM: return legLengthM;
    case Field::LegSeparationM: return legSeparationM;
    case Field::Openings: break;
    }
    throw std::logic_error("TagRecord::dimension: not a dimension field");
}

bool TagRecord::has(Field f) const { return f == Field::Openings ? openings.has_value() : dimension(f).has_value(); }

const ElementRule& elementRule(Element e) {
    static const ElementRule kUnknownRule{Element::Unknown, {}, false, Mask{}, Mask{}};
    if (e == Element::Unknown) return kUnknownRule;
    const int i = int(e) - 1;
    if (i < 0 || i >= kElementCount) throw std::logic_error("elementRule: element code out of range");
    return kRules[std::size_t(i)];
}

bool isValidUtf8(std::string_view s) {
    std::size_t i = 0;
    while (i < s.size()) {
        const auto c = static_cast<unsigned char>(s[i]);
        int extra = 0;
        std::uint32_t cp = 0;
        if (c < 0x80) { ++i; continue; }
        if ((c & 0xe0) == 0xc0) { extra = 1; cp = c & 0x1f; }
        else if ((c & 0xf0) == 0xe0) { extra = 2; cp = c & 0x0f; }
        else if ((c & 0xf8) == 0xf0) { extra = 3; cp = c & 0x07; }
        else return false;
        if (i + std::size_t(extra) >= s.size()) return false; // truncated sequence
        for (int k = 1; k <= extra; ++k) {
            const auto cc = static_cast<unsigned char>(s[i + std::size_t(k)]);
            if ((cc & 0xc0) != 0x80) return false;
            cp = (cp << 6) | (cc & 0x3f);
        }
        constexpr std::uint32_t kMin[] = {0, 0x80, 0x800, 0x10000};
        if (cp < kMin[extra] || cp > 0x10ffff || (cp >= 0xd800 && cp <= 0xdfff)) return false;
        i += std::size_t(extra) + 1;
    }
    return true;
}

std::optional<TagIssue> validateTag(const TagRecord& t) {
    if (!t.epc.empty()) {
        for (char c : t.epc)
            if (hexDigit(c) < 0) return TagIssue{"epc", "'" + t.epc + "' is not hexadecimal"};
        if (t.epc.size() % 4 != 0)
            return TagIssue{"epc", "'" + t.epc + "' is " + std::to_string(t.epc.size()) +
                                       " hex digits; an EPC is a whole number of 16-bit words (a multiple of 4 digits)"};
    }
    if (int(t.element) > kElementCount)
        return TagIssue{"element", "element code " + std::to_string(int(t.element)) + " is not an element"};
    const ElementRule& rule = elementRule(t.element);
    const std::string el = t.element == Element::Unknown ? std::string("an unknown element") : std::string(toString(t.element));
    if (t.kind == Kind::None) {
        if (rule.kindRequired) return TagIssue{"kind", el + " needs a kind"};
    } else {
        bool ok = false;
        for (Kind k : rule.kinds) ok = ok || k == t.kind;
        if (!ok) {
            std::string allowed;
            for (Kind k : rule.kinds) allowed += (allowed.empty() ? "" : "|") + std::string(toString(k));
            return TagIssue{"kind", "'" + std::string(toString(t.kind)) + "' is not a kind of " + el +
                                        (allowed.empty() ? " (it takes no kind)" : " (expected " + allowed + ")")};
        }
    }
    for (int i = 0; i < kFieldCount; ++i) {
        const Field f = Field(i);
        const std::string col(columnName(f));
        const bool present = t.has(f);
        if (!present && rule.required[std::size_t(i)]) return TagIssue{col, el + " needs " + col};
        if (present && !rule.allowed[std::size_t(i)]) return TagIssue{col, col + " does not apply to " + el};
        if (!present) continue;
        if (f == Field::Openings) {
            if (*t.openings < 0) return TagIssue{col, "must be >= 0, got " + std::to_string(*t.openings)};
        } else {
            const double v = *t.dimension(f);
            if (!std::isfinite(v) || v <= 0) return TagIssue{col, "must be a finite number > 0, got " + num(v)};
        }
    }
    if (t.position && !t.position->allFinite()) return TagIssue{"x", "position must be finite"};
    if (t.label.size() > kMaxLabelBytes)
        return TagIssue{"label", "is " + std::to_string(t.label.size()) + " bytes; at most " +
                                     std::to_string(kMaxLabelBytes) + " allowed"};
    if (t.label.find_first_of("\r\n") != std::string::npos) return TagIssue{"label", "must not contain line breaks"};
    if (!isValidUtf8(t.label)) return TagIssue{"label", "is not valid UTF-8"};
    if (t.rssiDbm && !std::isfinite(*t.rssiDbm)) return TagIssue{"rssi_dbm", "must be finite"};
    if (t.antenna && *t.antenna < 1) return TagIssue{"antenna", "must be >= 1, got " + std::to_string(*t.antenna)};
    if (t.readCount && *t.readCount < 1)
        return TagIssue{"read_count", "must be >= 1, got " + std::to_string(*t.readCount)};
    return std::nullopt;
}

} // namespace scantag::rfid
