#pragma once
// Private to core/io: the one decimal-to-double conversion of the text readers (ASCII tables, PCD
// and PLY ascii, PTX, rig logs), locale-independent.
#include <bit>
#include <charconv>
#include <cstdint>
#include <cstring>
#include <system_error>

namespace scantag::io::detail {

// Eight ASCII digits at once (SWAR, as fast_float does), for the long fractions scanners print
// ("0.63656414"): the byte loop spent a third of a PCD ascii load on them. Little endian only.
[[gnu::always_inline]] inline bool eightDigitsAt(const char* p, std::uint32_t& value) {
    std::uint64_t v;
    std::memcpy(&v, p, 8);
    if ((((v & 0xF0F0F0F0F0F0F0F0u) | (((v + 0x0606060606060606u) & 0xF0F0F0F0F0F0F0F0u) >> 4)) != 0x3333333333333333u)) return false;
    v = (v & 0x0F0F0F0F0F0F0F0Fu) * 2561 >> 8;
    v = (v & 0x00FF00FF00FF00FFu) * 6553601 >> 16;
    value = std::uint32_t((v & 0x0000FFFF0000FFFFu) * 42949672960001u >> 32);
    return true;
}

// std::from_chars(double), with a fast path for the plain decimals scanners write
// ("-12.3456", "1.5e-3"): at most 19 significant digits and a decimal exponent within +-22, with the
// digits exact in a double (< 2^53), are exactly m * 10^e or m / 10^-e, one correctly rounded
// operation (Clinger 1990). libstdc++ 12's from_chars spent most of an ASCII import in its general
// path. Everything else (more digits, inf, nan, huge exponents, malformed text) goes to from_chars
// itself from the same start, so both accept, reject and round exactly alike.
[[gnu::always_inline]] inline std::from_chars_result parseDecimal(const char* first, const char* end, double& out) {
    static constexpr double kPow10[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,  1e8,  1e9,  1e10, 1e11,
                                        1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
    const char* p = first;
    const bool negative = p < end && *p == '-';
    if (negative) ++p;
    std::uint64_t m = 0;
    int digits = 0, exp10 = 0;
    bool any = false;
    while (p < end && *p == '0') { ++p; any = true; }
    while (p < end && unsigned(*p - '0') < 10) {
        m = m * 10 + unsigned(*p - '0');
        ++digits;
        ++p;
        any = true;
    }
    if (p < end && *p == '.') {
        ++p;
        if (digits == 0)
            while (p < end && *p == '0') { ++p; --exp10; any = true; }
        if constexpr (std::endian::native == std::endian::little) {
            // m < 10^11 before, so m * 10^8 + eight digits < 10^19 still fits.
            std::uint32_t eight;
            while (end - p >= 8 && digits <= 11 && eightDigitsAt(p, eight)) {
                m = m * 100000000u + eight;
                digits += 8;
                exp10 -= 8;
                p += 8;
                any = true;
            }
        }
        while (p < end && unsigned(*p - '0') < 10) {
            m = m * 10 + unsigned(*p - '0');
            ++digits;
            --exp10;
            ++p;
            any = true;
        }
    }
    if (!any || digits > 19) return std::from_chars(first, end, out);
    if (p < end && (*p == 'e' || *p == 'E')) {
        const char* q = p + 1;
        const bool eneg = q < end && *q == '-';
        if (q < end && (*q == '-' || *q == '+')) ++q;
        if (q < end && unsigned(*q - '0') < 10) {
            int e = 0;
            while (q < end && unsigned(*q - '0') < 10) {
                if (e > 10000) return std::from_chars(first, end, out);
                e = e * 10 + (*q - '0');
                ++q;
            }
            exp10 += eneg ? -e : e;
            p = q;
        } // else the 'e' is not part of the number, as for from_chars
    }
    if (m > (std::uint64_t(1) << 53) || exp10 < -22 || exp10 > 22) return std::from_chars(first, end, out);
    double v = double(m);
    v = exp10 < 0 ? v / kPow10[-exp10] : v * kPow10[exp10];
    out = negative ? -v : v;
    return {p, std::errc()};
}

} // namespace scantag::io::detail
