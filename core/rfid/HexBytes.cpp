#include "core/rfid/HexBytes.h"

namespace scantag::rfid {

std::string toHexString(std::span<const std::uint8_t> bytes) {
    static constexpr char digits[] = "0123456789abcdef";
    std::string s;
    s.reserve(bytes.size() * 2);
    for (std::uint8_t b : bytes) {
        s += digits[b >> 4];
        s += digits[b & 15];
    }
    return s;
}

Result<std::vector<std::uint8_t>> parseHexBytes(std::string_view text, std::string_view what) {
    std::size_t start = 0;
    if (text.size() >= 2 && text[0] == '0' && (text[1] == 'x' || text[1] == 'X')) start = 2;
    std::vector<std::uint8_t> out;
    int pending = -1;
    for (std::size_t i = start; i < text.size(); ++i) {
        const char c = text[i];
        int v = -1;
        if (c >= '0' && c <= '9') v = c - '0';
        else if (c >= 'a' && c <= 'f') v = c - 'a' + 10;
        else if (c >= 'A' && c <= 'F') v = c - 'A' + 10;
        else if ((c == ' ' || c == '\t' || c == ':' || c == '-') && pending < 0) continue;
        if (v < 0)
            return makeError(ErrorCode::InvalidArgument, std::string(what) + ": character " + std::to_string(i + 1) +
                                                             " ('" + std::string(1, c) + "') is not a hex digit");
        if (pending < 0) pending = v;
        else {
            out.push_back(std::uint8_t(pending * 16 + v));
            pending = -1;
        }
    }
    if (pending >= 0) return makeError(ErrorCode::InvalidArgument, std::string(what) + ": odd number of hex digits");
    if (out.empty()) return makeError(ErrorCode::InvalidArgument, std::string(what) + ": no hex digits");
    return out;
}

} // namespace scantag::rfid
