#include "core/rfid/Crc16.h"

namespace scantag::rfid {

// Bitwise rather than table-driven: payloads are at most 512 bytes, so speed does not matter
// and there is no table to get wrong.
std::uint16_t crc16Ccitt(std::span<const std::uint8_t> bytes) {
    std::uint16_t crc = 0xffff;
    for (std::uint8_t b : bytes) {
        crc = std::uint16_t(crc ^ (std::uint16_t(b) << 8));
        for (int i = 0; i < 8; ++i)
            crc = (crc & 0x8000) ? std::uint16_t((crc << 1) ^ 0x1021) : std::uint16_t(crc << 1);
    }
    return crc;
}

} // namespace scantag::rfid
