#pragma once
// CRC-16/IBM-3740 (often called CRC-16/CCITT-FALSE): polynomial 0x1021, initial value 0xFFFF,
// no reflection, no final XOR. Check value: crc16("123456789") == 0x29B1. Pure.
#include <cstdint>
#include <span>

namespace scantag::rfid {

std::uint16_t crc16Ccitt(std::span<const std::uint8_t> bytes);

} // namespace scantag::rfid
