#pragma once
// SGTIN-96 EPC codes for simulated RFID tags: header 0x30, filter 1, partition 5 (7-digit company
// prefix, 6-digit item reference), a made-up company prefix, the element class as item
// reference and a running serial. Pure functions.
#include <cstdint>
#include <string>
#include <string_view>

namespace scantag::sim {

inline constexpr std::uint32_t kSimCompanyPrefix = 614141; // GS1's documentation example prefix

// Item reference per element class (wall 1, floor 2, ceiling 3, opening 4, molding 5, column 6,
// table 7, wardrobe 8, chair 9, sofa 10); 0 for anything else.
std::uint32_t elementClassCode(std::string_view element);

// 24 lowercase hex digits. serial must fit in 38 bits.
std::string sgtin96(std::uint32_t itemReference, std::uint64_t serial);

} // namespace scantag::sim
