#pragma once
// What one RFID tag says about the element it is stuck on, after Valero et al. 2012, Table 1:
// the element class, its kind, the dimensions that apply to that class, colour, and where the
// tag is. Read metadata (RSSI, antenna, counts, times) describes a reading, not the element.
//
// Which fields apply to which element is data (elementRule), shared by the tag-table CSV, the
// payload codec and the CLI, so all three accept and reject the same records. Pure values;
// all functions are reentrant.
#include "core/base/Result.h"

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace scantag::rfid {

// The codes are the payload's element byte and the simulator's item reference; never renumber.
// Unknown (0, written as an empty `element` cell) is a tag that was read but whose user memory
// was not: reader exports and inventory items carry an EPC and read metadata only. It takes no
// kind and no dimensions, and has no payload code (encodeTagPayload refuses it).
enum class Element : std::uint8_t {
    Unknown = 0, Wall = 1, Floor, Ceiling, Opening, Molding, Column, Table, Wardrobe, Chair, Sofa
};
inline constexpr int kElementCount = 10; // the known elements, codes 1..kElementCount

// One enum for all kinds; each element accepts a subset (elementRule). The codes are the
// payload's kind byte; never renumber. Molding's "wall" kind is Kind::WallMolding, named "wall".
enum class Kind : std::uint8_t {
    None = 0, Door, Window, Closet, Hole, WallMolding, Cylinder, Square, Chair, Sofa
};
inline constexpr int kKindCount = 10; // including None

std::string_view toString(Element e); // "" for Unknown
std::string_view toString(Kind k); // "" for None; "wall" for WallMolding
std::optional<Element> parseElement(std::string_view name); // "" gives Element::Unknown
std::optional<Kind> parseKind(std::string_view name); // "" gives Kind::None

struct Rgb {
    std::uint8_t r = 0, g = 0, b = 0;
    bool operator==(const Rgb&) const = default;
};
std::string toHex(Rgb c);                           // "#rrggbb", lowercase
std::optional<Rgb> parseHexColour(std::string_view s); // exactly "#rrggbb", either case

// The optional numeric fields an element may carry, in canonical column order.
enum class Field : std::uint8_t {
    LengthM, WidthM, HeightM, DepthM, AreaM2, VolumeM3, LegLengthM, LegSeparationM, Openings
};
inline constexpr int kFieldCount = 9;
std::string_view columnName(Field f); // "length_m", ..., "openings"

struct TagRecord {
    std::string epc; // hex digits, lowercase; empty when unknown (e.g. decoded from user memory)
    Element element = Element::Wall;
    Kind kind = Kind::None;
    // Dimensions in metres (areas m², volumes m³); empty = does not apply. All > 0 when present.
    std::optional<double> lengthM, widthM, heightM, depthM, areaM2, volumeM3, legLengthM, legSeparationM;
    std::optional<int> openings; // number of openings in a wall, >= 0
    std::optional<Rgb> colour;
    std::optional<Eigen::Vector3d> position; // where the tag is stuck, world metres
    std::string label;                       // free UTF-8 text, no line breaks
    // Read metadata. first/last seen are UTC microseconds since 1970; the canonical CSV has no
    // columns for them (they belong to reader logs), so they survive only in memory.
    std::optional<double> rssiDbm;
    std::optional<int> antenna;   // >= 1 (LLRP antenna ids start at 1)
    std::optional<int> readCount; // >= 1
    std::optional<std::int64_t> firstSeenUs, lastSeenUs;

    bool operator==(const TagRecord& o) const;

    std::optional<double>& dimension(Field f);             // f must not be Field::Openings
    const std::optional<double>& dimension(Field f) const; // (a bug: throws std::logic_error)
    bool has(Field f) const;
};

// Which kinds and fields an element takes.
struct ElementRule {
    Element element;
    std::span<const Kind> kinds; // accepted non-None kinds; empty: kind must be None
    bool kindRequired;           // false: None is accepted too
    std::array<bool, kFieldCount> required;
    std::array<bool, kFieldCount> allowed; // required implies allowed
};
const ElementRule& elementRule(Element e);

inline constexpr std::size_t kMaxLabelBytes = 128;

// A broken rule: which column it concerns (a canonical CSV column name) and what is wrong.
struct TagIssue {
    std::string column;
    std::string problem;
};

// Checks a record against its element's rule and the value ranges stated above, including the
// EPC (hex digits, a whole number of 16-bit words, or empty), the label (valid UTF-8, no line
// breaks, at most kMaxLabelBytes) and finite numbers. Returns the first issue found.
std::optional<TagIssue> validateTag(const TagRecord& tag);

// True when s is well-formed UTF-8 (no overlongs, surrogates or code points past U+10FFFF).
bool isValidUtf8(std::string_view s);

} // namespace scantag::rfid
