#pragma once
// Bytes <-> hex text, for payloads and EPCs on the command line and in files. Pure.
#include "core/base/Result.h"

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace scantag::rfid {

// Lowercase, two digits per byte, no separators.
std::string toHexString(std::span<const std::uint8_t> bytes);

// Either case; an optional "0x" prefix; blanks (space, tab), ':' and '-' between digit pairs are
// ignored so pasted reader output works. Odd digit counts and other characters are errors that
// name `what` and the offending position.
Result<std::vector<std::uint8_t>> parseHexBytes(std::string_view text, std::string_view what);

} // namespace scantag::rfid
