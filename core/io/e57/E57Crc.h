#pragma once
// Private to the E57 reader: CRC-32C (Castagnoli, reflected polynomial 0x82F63B78), the checksum
// ASTM E2807 puts at the end of every physical page.
#include <cstddef>
#include <cstdint>

namespace scantag::io::e57 {

// CRC-32C of `size` bytes, with the usual pre- and post-inversion (crc32c("123456789") == 0xE3069283).
std::uint32_t crc32c(const void* data, std::size_t size);

} // namespace scantag::io::e57
