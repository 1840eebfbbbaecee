#pragma once
// The binary record written into a tag's user memory (docs/formats/tag-payload.md, version 1):
// magic "ST", version, length, element, kind, a presence mask, the present fields in fixed-point
// big-endian form, and a CRC-16/IBM-3740 over everything before it. Pure and reentrant.
//
// What survives: element, kind, dimensions, openings, colour, position and label. Dimensions
// are quantised: decode(encode(t)) equals t with lengths rounded to whole millimetres, areas to
// whole cm² and volumes to whole cm³ (round half away from zero), position to whole mm. The EPC
// (it lives in the EPC bank) and read metadata are not part of the payload and come back empty.
#include "core/base/Result.h"
#include "core/rfid/TagRecord.h"

#include <cstdint>
#include <span>
#include <vector>

namespace scantag::rfid {

inline constexpr std::uint8_t kPayloadVersion = 1;
inline constexpr std::size_t kPayloadMaxBytes = 512;  // a generous user-memory bank
inline constexpr std::size_t kPayloadMinBytes = 11;   // header, mask and CRC, no fields

// Errors (InvalidArgument, naming the field): the record fails validateTag or its element is Unknown, or a value does not
// fit its field after rounding (a dimension rounding to 0 or past 2^32-1 units, a position past
// +-2^31-1 mm, more than 255 openings).
Result<std::vector<std::uint8_t>> encodeTagPayload(const TagRecord& tag);

// Accepts exactly one payload, optionally followed by zero bytes (user memory is read in whole
// words and banks are larger than the payload). Errors (MalformedFile, with the reason):
// truncated, longer than kPayloadMaxBytes, bad magic, unknown version, CRC mismatch, unknown
// element/kind codes or mask bits, field bytes that disagree with the mask, and any record that
// fails validateTag (e.g. a wall without a height).
Result<TagRecord> decodeTagPayload(std::span<const std::uint8_t> bytes);

// The documented rounding, i.e. what decodeTagPayload returns for a value that encoded:
// round(value * scale) / scale with scale 1000 per metre (lengths and positions), 10000 per m²
// (areas, in cm²) and 1e6 per m³ (volumes, in cm³). f must be a dimension field.
double quantiseDimension(Field f, double value);
double quantisePositionM(double valueM);

} // namespace scantag::rfid
