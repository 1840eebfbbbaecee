// libFuzzer entry for the ASCII point reader (PTS/XYZ/TXT/CSV): any bytes must yield a clean error
// or a valid cloud. The extension is taken from the first byte so both the PTS intensity mapping
// and the plain-table path are explored.
#include "core/io/AsciiIO.h"

#include <cstdint>
#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size == 0) return 0;
    const char* name = (data[0] & 1) ? "fuzz.pts" : "fuzz.csv";
    const std::string_view bytes(reinterpret_cast<const char*>(data) + 1, size - 1);
    auto r = scantag::io::parseAsciiPointsBytes(bytes, name);
    if (r.ok() && !r->scans.at(0).cloud.validate("fuzz").ok()) std::abort();
    return 0;
}
