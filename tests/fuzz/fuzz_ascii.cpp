// libFuzzer entry for the ASCII point reader (PTS/XYZ/TXT/CSV): any bytes must yield a clean error
// or a valid cloud. Every input runs as a .pts and as a .csv, so both the PTS intensity mapping and
// the plain-table path see real files unchanged.
#include "core/io/AsciiIO.h"

#include <cstdint>
#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view bytes(reinterpret_cast<const char*>(data), size);
    for (const char* name : {"fuzz.pts", "fuzz.csv"}) {
        auto r = scantag::io::parseAsciiPointsBytes(bytes, name);
        if (r.ok() && !r->scans.at(0).cloud.validate("fuzz").ok()) std::abort();
    }
    return 0;
}
