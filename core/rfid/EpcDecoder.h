#pragma once
// Decoding of 96-bit EPCs per the GS1 EPC Tag Data Standard (TDS 1.x/2.x, §14 "EPC binary
// encodings"): SGTIN-96 (header 0x30), SSCC-96 (0x31), SGLN-96 (0x32), GRAI-96 (0x33) and
// GIAI-96 (0x34). Any other header decodes to the raw URI "urn:epc:raw:BITS.xHEX" (TDS §12.3.2,
// hex digits uppercase), so callers can still show and match the tag. Pure and reentrant.
//
// Errors (never a guess): empty or non-hex input, a length that is not a whole number of 16-bit
// words, one of the five headers with a length other than 96 bits, partition value 7, or a
// company prefix / reference field whose binary value has more decimal digits than its
// partition allows (TDS decoding procedure: "decoding fails").
#include "core/base/Result.h"

#include <cstdint>
#include <string>
#include <string_view>

namespace scantag::rfid {

enum class EpcScheme { Sgtin96, Sscc96, Sgln96, Grai96, Giai96, Raw };

// "sgtin-96", ..., "giai-96", "raw".
std::string_view toString(EpcScheme s);

struct EpcDecoded {
    EpcScheme scheme = EpcScheme::Raw;
    std::string hex;          // the input, uppercase
    int bits = 0;             // 4 per hex digit
    std::uint8_t header = 0;  // first byte
    // The fields below are set for the five schemes and empty (-1) for Raw.
    int filter = -1;          // 0..7
    int partition = -1;       // 0..6
    std::string companyPrefix; // decimal, zero-padded to the partition's digit count
    // SGTIN: indicator digit + item reference; SSCC: extension digit + serial reference;
    // SGLN: location reference (may be empty, partition 0); GRAI: asset type (may be empty);
    // GIAI: individual asset reference (no padding). Zero-padded where the TDS pads.
    std::string reference;
    // SGTIN and GRAI: serial; SGLN: extension; SSCC and GIAI: empty. Decimal, no padding.
    std::string serial;
    std::string pureUri; // urn:epc:id:sgtin:0614141.812345.6789 (Raw: the raw URI)
    std::string tagUri;  // urn:epc:tag:sgtin-96:3.0614141.812345.6789 (Raw: the raw URI)
    // The GS1 keys it stands for, as "gtin=80614141123458;serial=6789", "sscc=...",
    // "gln=...;ext=..." (ext omitted when 0, as TDS maps extension 0 to "no AI 254"),
    // "grai=...", "giai=..."; empty for Raw.
    std::string gs1Keys;
};

Result<EpcDecoded> decodeEpc(std::string_view hex);

// GS1 mod-10 check digit of a string of decimal digits (weights 3,1,3,... from the right).
char gs1CheckDigit(std::string_view digits);

} // namespace scantag::rfid
