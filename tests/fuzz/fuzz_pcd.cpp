// libFuzzer entry for the PCD reader: any bytes must yield a clean error or a valid cloud.
#include "core/io/PcdIO.h"

#include <cstdint>
#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view bytes(reinterpret_cast<const char*>(data), size);
    auto r = scantag::io::parsePcdBytes(bytes, "fuzz.pcd");
    if (r.ok() && !r->scans.at(0).cloud.validate("fuzz").ok()) std::abort();
    (void)scantag::io::looksLikePcd(bytes);
    return 0;
}
