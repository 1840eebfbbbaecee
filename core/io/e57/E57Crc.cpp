#include "core/io/e57/E57Crc.h"

#include <array>
#include <bit>
#include <cstring>

namespace scantag::io::e57 {

namespace {

static_assert(std::endian::native == std::endian::little, "the slicing loads assume little-endian words");

// Slicing-by-8: eight tables let us fold eight bytes per step, several times faster than the
// byte-wise loop; a large scan is mostly checksummed pages, so this is on the hot path.
struct Tables {
    std::array<std::array<std::uint32_t, 256>, 8> t{};
    Tables() {
        for (std::uint32_t i = 0; i < 256; ++i) {
            std::uint32_t c = i;
            for (int k = 0; k < 8; ++k) c = (c & 1) ? (c >> 1) ^ 0x82F63B78u : c >> 1;
            t[0][i] = c;
        }
        for (std::uint32_t i = 0; i < 256; ++i)
            for (int s = 1; s < 8; ++s) t[s][i] = (t[s - 1][i] >> 8) ^ t[0][t[s - 1][i] & 0xFF];
    }
};

const Tables& tables() {
    static const Tables instance;
    return instance;
}

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
// SSE 4.2 has CRC-32C as an instruction; every x86-64 CPU of the last decade has it, and the check
// below keeps the tables for those without. One instruction takes 3 cycles but a new one can start
// every cycle, so a single chain of them runs at a third of the speed: three lanes over three
// consecutive stretches run side by side and are joined with shift tables.
constexpr std::size_t kLane = 336; // bytes per lane: three lanes fill most of a 1020-byte page

__attribute__((target("sse4.2"))) std::uint32_t advanceZerosSlow(std::uint32_t r, std::size_t bytes) {
    std::uint64_t c = r;
    for (std::size_t i = 0; i < bytes / 8; ++i) c = __builtin_ia32_crc32di(c, 0);
    return std::uint32_t(c);
}

// The CRC register after `Bytes` zero bytes is linear in the register before it, so four byte
// tables give it for any register.
template <std::size_t Bytes>
struct ZeroShift {
    std::array<std::array<std::uint32_t, 256>, 4> t{};
    ZeroShift() {
        std::uint32_t basis[32];
        for (int i = 0; i < 32; ++i) basis[i] = advanceZerosSlow(std::uint32_t(1) << i, Bytes);
        for (int k = 0; k < 4; ++k)
            for (std::uint32_t b = 0; b < 256; ++b) {
                std::uint32_t v = 0;
                for (int j = 0; j < 8; ++j)
                    if (b >> j & 1) v ^= basis[8 * k + j];
                t[std::size_t(k)][b] = v;
            }
    }
    std::uint32_t operator()(std::uint32_t r) const { return t[0][r & 0xFF] ^ t[1][(r >> 8) & 0xFF] ^ t[2][(r >> 16) & 0xFF] ^ t[3][r >> 24]; }
};

__attribute__((target("sse4.2"))) std::uint32_t crc32cHardware(const unsigned char* p, std::size_t size) {
    static const ZeroShift<kLane> shiftOne;
    static const ZeroShift<2 * kLane> shiftTwo;
    std::uint64_t c = 0xFFFFFFFFu;
    while (size >= 3 * kLane) {
        std::uint64_t a = c, b = 0, d = 0;
        for (std::size_t i = 0; i < kLane; i += 8) {
            std::uint64_t wa, wb, wd;
            std::memcpy(&wa, p + i, 8);
            std::memcpy(&wb, p + kLane + i, 8);
            std::memcpy(&wd, p + 2 * kLane + i, 8);
            a = __builtin_ia32_crc32di(a, wa);
            b = __builtin_ia32_crc32di(b, wb);
            d = __builtin_ia32_crc32di(d, wd);
        }
        c = shiftTwo(std::uint32_t(a)) ^ shiftOne(std::uint32_t(b)) ^ std::uint32_t(d);
        p += 3 * kLane;
        size -= 3 * kLane;
    }
    while (size >= 8) {
        std::uint64_t w;
        std::memcpy(&w, p, 8);
        c = __builtin_ia32_crc32di(c, w);
        p += 8;
        size -= 8;
    }
    auto c32 = std::uint32_t(c);
    while (size--) c32 = __builtin_ia32_crc32qi(c32, *p++);
    return c32 ^ 0xFFFFFFFFu;
}

bool hasHardwareCrc() {
    static const bool has = __builtin_cpu_supports("sse4.2");
    return has;
}
#endif

} // namespace

std::uint32_t crc32c(const void* data, std::size_t size) {
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
    if (hasHardwareCrc()) return crc32cHardware(static_cast<const unsigned char*>(data), size);
#endif
    const auto& t = tables().t;
    const auto* p = static_cast<const unsigned char*>(data);
    std::uint32_t c = 0xFFFFFFFFu;
    while (size >= 8) {
        std::uint32_t lo, hi;
        std::memcpy(&lo, p, 4);
        std::memcpy(&hi, p + 4, 4);
        lo ^= c;
        c = t[7][lo & 0xFF] ^ t[6][(lo >> 8) & 0xFF] ^ t[5][(lo >> 16) & 0xFF] ^ t[4][lo >> 24] ^ t[3][hi & 0xFF] ^
            t[2][(hi >> 8) & 0xFF] ^ t[1][(hi >> 16) & 0xFF] ^ t[0][hi >> 24];
        p += 8;
        size -= 8;
    }
    while (size--) c = t[0][(c ^ *p++) & 0xFF] ^ (c >> 8);
    return c ^ 0xFFFFFFFFu;
}

} // namespace scantag::io::e57
