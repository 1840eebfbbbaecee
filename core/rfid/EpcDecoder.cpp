#include "core/rfid/EpcDecoder.h"

#include <array>
#include <vector>

namespace scantag::rfid {

namespace {

// TDS partition tables. Every scheme here splits the same 44..82 bits after the partition field
// between company prefix and a reference; the company side is identical across schemes.
constexpr std::array<int, 7> kCompanyBits{40, 37, 34, 30, 27, 24, 20};
constexpr std::array<int, 7> kCompanyDigits{12, 11, 10, 9, 8, 7, 6};

struct Scheme {
    EpcScheme id;
    std::uint8_t header;
    std::string_view name; // pure-identity URI scheme
    std::array<int, 7> refBits;
    std::array<int, 7> refDigits;
    bool padReference; // GIAI's asset reference is an integer without padding
    int serialBits;    // after the reference; 0 for none
};

constexpr std::array<Scheme, 5> kSchemes{{
    {EpcScheme::Sgtin96, 0x30, "sgtin", {4, 7, 10, 14, 17, 20, 24}, {1, 2, 3, 4, 5, 6, 7}, true, 38},
    // SSCC-96 ends with 24 unallocated bits, which decoding ignores.
    {EpcScheme::Sscc96, 0x31, "sscc", {18, 21, 24, 28, 31, 34, 38}, {5, 6, 7, 8, 9, 10, 11}, true, 0},
    {EpcScheme::Sgln96, 0x32, "sgln", {1, 4, 7, 11, 14, 17, 21}, {0, 1, 2, 3, 4, 5, 6}, true, 41},
    {EpcScheme::Grai96, 0x33, "grai", {4, 7, 10, 14, 17, 20, 24}, {0, 1, 2, 3, 4, 5, 6}, true, 38},
    {EpcScheme::Giai96, 0x34, "giai", {42, 45, 48, 52, 55, 58, 62}, {13, 14, 15, 16, 17, 18, 19}, false, 0},
}};

int hexValue(char c) {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
}

class BitReader {
public:
    explicit BitReader(const std::vector<std::uint8_t>& bytes) : bytes_(bytes) {}
    std::uint64_t read(int n) { // n <= 64
        std::uint64_t v = 0;
        for (int i = 0; i < n; ++i, ++pos_)
            v = (v << 1) | ((bytes_[pos_ / 8] >> (7 - pos_ % 8)) & 1u);
        return v;
    }

private:
    const std::vector<std::uint8_t>& bytes_;
    std::size_t pos_ = 0;
};

std::uint64_t pow10(int digits) {
    std::uint64_t p = 1;
    for (int i = 0; i < digits; ++i) p *= 10;
    return p;
}

std::string padded(std::uint64_t v, int digits) {
    std::string s = std::to_string(v);
    if (int(s.size()) < digits) s.insert(0, std::size_t(digits) - s.size(), '0');
    return s;
}

std::string gs1Keys(const Scheme& s, const EpcDecoded& d) {
    const std::string& cp = d.companyPrefix;
    const std::string& ref = d.reference;
    switch (s.id) {
    case EpcScheme::Sgtin96: {
        const std::string body = ref.substr(0, 1) + cp + ref.substr(1);
        return "gtin=" + body + gs1CheckDigit(body) + ";serial=" + d.serial;
    }
    case EpcScheme::Sscc96: {
        const std::string body = ref.substr(0, 1) + cp + ref.substr(1);
        return "sscc=" + body + gs1CheckDigit(body);
    }
    case EpcScheme::Sgln96: {
        const std::string body = cp + ref;
        return "gln=" + body + gs1CheckDigit(body) + (d.serial == "0" ? "" : ";ext=" + d.serial);
    }
    case EpcScheme::Grai96: {
        const std::string body = "0" + cp + ref;
        return "grai=" + body + gs1CheckDigit(body) + d.serial;
    }
    case EpcScheme::Giai96: return "giai=" + cp + ref;
    case EpcScheme::Raw: break;
    }
    return {};
}

} // namespace

std::string_view toString(EpcScheme s) {
    switch (s) {
    case EpcScheme::Sgtin96: return "sgtin-96";
    case EpcScheme::Sscc96: return "sscc-96";
    case EpcScheme::Sgln96: return "sgln-96";
    case EpcScheme::Grai96: return "grai-96";
    case EpcScheme::Giai96: return "giai-96";
    case EpcScheme::Raw: return "raw";
    }
    return "?";
}

char gs1CheckDigit(std::string_view digits) {
    int sum = 0;
    for (std::size_t i = 0; i < digits.size(); ++i) {
        const int d = digits[digits.size() - 1 - i] - '0';
        sum += (i % 2 == 0) ? 3 * d : d;
    }
    return char('0' + (10 - sum % 10) % 10);
}

Result<EpcDecoded> decodeEpc(std::string_view hex) {
    const std::string who = "EPC decoder: '" + std::string(hex.substr(0, 64)) + (hex.size() > 64 ? "...'" : "'") + ": ";
    if (hex.empty()) return makeError(ErrorCode::InvalidArgument, "EPC decoder: empty EPC");
    EpcDecoded d;
    std::vector<std::uint8_t> bytes((hex.size() + 1) / 2, 0);
    for (std::size_t i = 0; i < hex.size(); ++i) {
        const int v = hexValue(hex[i]);
        if (v < 0)
            return makeError(ErrorCode::InvalidArgument,
                             who + "character " + std::to_string(i + 1) + " is not a hex digit");
        d.hex += "0123456789ABCDEF"[v];
        bytes[i / 2] = std::uint8_t(bytes[i / 2] | (i % 2 == 0 ? v << 4 : v));
    }
    if (hex.size() % 4 != 0)
        return makeError(ErrorCode::InvalidArgument, who + std::to_string(hex.size()) +
                                                         " hex digits; an EPC is a whole number of 16-bit words");
    d.bits = int(hex.size()) * 4;
    d.header = bytes[0];

    const Scheme* scheme = nullptr;
    for (const auto& s : kSchemes)
        if (s.header == d.header) scheme = &s;
    if (!scheme) {
        d.scheme = EpcScheme::Raw;
        d.pureUri = d.tagUri = "urn:epc:raw:" + std::to_string(d.bits) + ".x" + d.hex;
        return d;
    }
    const std::string schemeName = std::string(scheme->name) + "-96";
    if (d.bits != 96)
        return makeError(ErrorCode::InvalidArgument, who + "header 0x" + d.hex.substr(0, 2) + " (" + schemeName +
                                                         ") needs 96 bits, got " + std::to_string(d.bits));
    d.scheme = scheme->id;
    BitReader r(bytes);
    r.read(8);
    d.filter = int(r.read(3));
    const int p = int(r.read(3));
    if (p == 7) return makeError(ErrorCode::InvalidArgument, who + schemeName + ": partition 7 is not defined");
    d.partition = p;
    const std::uint64_t company = r.read(kCompanyBits[std::size_t(p)]);
    const int cDigits = kCompanyDigits[std::size_t(p)];
    if (company >= pow10(cDigits))
        return makeError(ErrorCode::InvalidArgument, who + schemeName + ": company prefix " + std::to_string(company) +
                                                         " has more than the " + std::to_string(cDigits) +
                                                         " digits partition " + std::to_string(p) + " allows");
    d.companyPrefix = padded(company, cDigits);
    const std::uint64_t ref = r.read(scheme->refBits[std::size_t(p)]);
    const int rDigits = scheme->refDigits[std::size_t(p)];
    if (scheme->padReference && ref >= pow10(rDigits))
        return makeError(ErrorCode::InvalidArgument, who + schemeName + ": reference " + std::to_string(ref) +
                                                         " has more than the " + std::to_string(rDigits) +
                                                         " digits partition " + std::to_string(p) + " allows");
    d.reference = scheme->padReference ? (rDigits == 0 ? std::string() : padded(ref, rDigits)) : std::to_string(ref);
    if (scheme->serialBits > 0) d.serial = std::to_string(r.read(scheme->serialBits));

    std::string fields = d.companyPrefix + "." + d.reference;
    if (scheme->serialBits > 0) fields += "." + d.serial;
    d.pureUri = "urn:epc:id:" + std::string(scheme->name) + ":" + fields;
    d.tagUri = "urn:epc:tag:" + schemeName + ":" + std::to_string(d.filter) + "." + fields;
    d.gs1Keys = gs1Keys(*scheme, d);
    return d;
}

} // namespace scantag::rfid
