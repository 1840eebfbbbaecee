#include "core/sim/Epc.h"

#include <array>

namespace scantag::sim {

std::uint32_t elementClassCode(std::string_view element) {
    constexpr std::array<std::string_view, 10> names{"wall",   "floor", "ceiling",  "opening", "molding",
                                                     "column", "table", "wardrobe", "chair",   "sofa"};
    for (std::size_t i = 0; i < names.size(); ++i)
        if (names[i] == element) return std::uint32_t(i + 1);
    return 0;
}

std::string sgtin96(std::uint32_t itemReference, std::uint64_t serial) {
    // 96 bits as two words: hi holds the top 32 bits, lo the bottom 64.
    std::uint64_t hi = 0, lo = 0;
    auto put = [&](std::uint64_t value, int bits) {
        hi = (hi << bits) | (lo >> (64 - bits));
        lo = (lo << bits) | (value & ((std::uint64_t(1) << bits) - 1));
    };
    put(0x30, 8);                    // header: SGTIN-96
    put(1, 3);                       // filter: point-of-sale item
    put(5, 3);                       // partition 5: 24-bit company prefix, 20-bit item reference
    put(kSimCompanyPrefix, 24);
    put(itemReference, 20);
    put(serial, 38);
    static constexpr char digits[] = "0123456789abcdef";
    std::string out(24, '0');
    for (int i = 0; i < 8; ++i) out[std::size_t(7 - i)] = digits[(hi >> (4 * i)) & 0xf];
    for (int i = 0; i < 16; ++i) out[std::size_t(23 - i)] = digits[(lo >> (4 * i)) & 0xf];
    return out;
}

} // namespace scantag::sim
