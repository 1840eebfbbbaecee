// libFuzzer entry point for the E57 reader: any byte string must give a value or an error, never a
// crash, hang or unbounded allocation. Build with clang -fsanitize=fuzzer,address and link
// scantag::core. The input is the file as it is, so real files seed the corpus unchanged (the
// first byte was once a flag, which made every real seed fail at the signature).
#include "core/io/E57IO.h"
#include "core/io/e57/E57Crc.h"

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>

namespace {

void check(const std::string& bytes) {
    auto read = scantag::io::parseE57Bytes(bytes, "fuzz.e57", {});
    if (read.ok()) {
        for (const auto& scan : read->scans)
            if (!scan.cloud.validate("fuzz").ok()) __builtin_trap(); // a returned cloud must be consistent
    }
    (void)scantag::io::inspectE57Bytes(bytes, "fuzz.e57");
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    std::string bytes(reinterpret_cast<const char*>(data), size);
    check(bytes);
    // Page CRCs stop most mutations at the first page, so the input runs again with every CRC
    // repaired when that changes it, which lets mutations reach the XML and binary-section parsers.
    bool repaired = false;
    for (std::size_t page = 0; (page + 1) * 1024 <= bytes.size(); ++page) {
        char* p = bytes.data() + page * 1024;
        const std::uint32_t c = scantag::io::e57::crc32c(p, 1020);
        const char crc[4] = {char(c >> 24), char(c >> 16), char(c >> 8), char(c)};
        if (std::memcmp(p + 1020, crc, 4) != 0) {
            std::memcpy(p + 1020, crc, 4);
            repaired = true;
        }
    }
    if (repaired) check(bytes);
    return 0;
}
