// The ASCII reader's number fast path against std::from_chars: on every input both must accept the
// same characters and give the same double, bit for bit (the fast path only takes decimals it can
// round exactly; anything else is handed to from_chars).
#include "core/io/ParseDecimal.h"

#include <gtest/gtest.h>

#include <bit>
#include <cstdlib>
#include <cstring>
#include <random>
#include <string>

namespace {

using scantag::io::detail::parseDecimal;

void expectSame(const std::string& s) {
    const char* b = s.data();
    const char* e = b + s.size();
    double fast = 12345, ref = 12345;
    const auto a = parseDecimal(b, e, fast);
    const auto r = std::from_chars(b, e, ref);
    ASSERT_EQ(a.ec, r.ec) << "'" << s << "'";
    if (r.ec != std::errc()) return;
    ASSERT_EQ(a.ptr - b, r.ptr - b) << "'" << s << "'";
    ASSERT_EQ(std::bit_cast<std::uint64_t>(fast), std::bit_cast<std::uint64_t>(ref)) << "'" << s << "': " << fast << " vs " << ref;
}

TEST(AsciiNumbers, EdgeCasesMatchFromChars) {
    for (const char* s : {"0", "-0", "0.0", "-0.000", "1", "-1", "1.", ".5", "-.5", ".", "-", "-.", "", "e5", "1e", "1e+",
                          "1e-", "1e5", "1E5", "1e+05", "1e-22", "1e22", "1e23", "1e-23", "123456789012345678", "1234567890123456789",
                          "12345678901234567890", "9007199254740992", "9007199254740993", "0.1", "0.2", "0.3",
                          "3.14159265358979323846", "00000000000000000000000001.5", "0.00000000000000000000000000123",
                          "1.2.3", "1-2", "1e5e5", "0x1A", "inf", "-inf", "nan", "infinity", "1e400", "1e-400", "4.9e-324",
                          "1.7976931348623157e308", "123.456 789", "12\n", "-12.3456,7", "1e0000000000000000000002",
                          "0e999999", "2.2250738585072014e-308",
                          // Eight fraction digits at a time: windows that hold a non-digit next to
                          // '0' or '9' (':', '/'), and totals of 19 and 20 digits.
                          "0.12345678", "-0.63656414", "0.1234567:", "0.1234567/", "0.12345678/9", "0.99999999",
                          "0.00000000123456789", "12345678901.12345678", "123456789012.12345678", "1234567890.123456789",
                          "0.1234567890123456789", "0.12345678901234567890", "0.1234567812345678e-5"})
        expectSame(s);
}

// Scanner-like decimals (the fast path) and awkward ones (long mantissas, big exponents, stray
// characters after the number), 200,000 of each.
TEST(AsciiNumbers, RandomDecimalsMatchFromCharsBitForBit) {
    std::mt19937_64 rng(20261219);
    std::uniform_int_distribution<int> len(0, 24), digit(0, 9), coin(0, 3), expo(-330, 330);
    const std::string tails[] = {"", " ", ",", "\n", "x", ".", "e", "-", "5"};
    for (int i = 0; i < 400000; ++i) {
        std::string s;
        if (coin(rng) == 0) s += '-';
        const int intDigits = i % 2 ? len(rng) % 8 : len(rng);
        for (int k = 0; k < intDigits; ++k) s += char('0' + digit(rng));
        if (coin(rng) != 0) {
            s += '.';
            const int frac = i % 2 ? len(rng) % 10 : len(rng);
            for (int k = 0; k < frac; ++k) s += char('0' + digit(rng));
        }
        if (coin(rng) == 0) {
            s += coin(rng) ? 'e' : 'E';
            const int e = i % 2 ? expo(rng) % 30 : expo(rng);
            if (e < 0) s += '-';
            else if (coin(rng) == 0) s += '+';
            s += std::to_string(std::abs(e));
        }
        s += tails[std::size_t(i) % std::size(tails)];
        expectSame(s);
        if (HasFatalFailure()) return;
    }
}

} // namespace
