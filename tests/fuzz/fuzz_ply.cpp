// libFuzzer entry: the PLY parser on arbitrary bytes. Any result is fine; a crash, a leak, a hang
// or undefined behaviour is a bug.
#include "core/io/ScanIO.h"

#include <cstddef>
#include <cstdint>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    (void)scantag::io::readScanBytes(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.ply");
    return 0;
}
