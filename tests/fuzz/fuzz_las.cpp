// libFuzzer entry for the LAS reader: any bytes must give a value or an error, never a crash, a
// hang or a huge allocation. Internal errors (caught bugs) abort so the fuzzer records them.
#include "core/io/LasIO.h"

#include <cstdint>
#include <cstdlib>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view bytes(reinterpret_cast<const char*>(data), size);
    auto r = scantag::io::parseLasBytes(bytes, "fuzz.las");
    if (!r.ok()) {
        if (r.error().code == scantag::ErrorCode::Internal) std::abort();
        return 0;
    }
    for (const auto& scan : r.value().scans)
        if (!scan.cloud.validate("fuzz").ok()) std::abort();
    return 0;
}
