// libFuzzer entry point for the E57 reader: any byte string must give a value or an error, never a
// crash, hang or unbounded allocation. Build with clang -fsanitize=fuzzer,address and link
// scantag::core; seed the corpus with shared/data/e57/**/*.e57. Page CRCs stop most random
// mutations at the first page, so half the inputs get their CRCs repaired before parsing, which
// lets mutations reach the XML and binary-section parsers.
#include "core/io/E57IO.h"
#include "core/io/e57/E57Crc.h"

#include <cstddef>
#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size == 0) return 0;
    std::string bytes(reinterpret_cast<const char*>(data + 1), size - 1);
    if (data[0] & 1) {
        for (std::size_t page = 0; (page + 1) * 1024 <= bytes.size(); ++page) {
            char* p = bytes.data() + page * 1024;
            const std::uint32_t c = scantag::io::e57::crc32c(p, 1020);
            p[1020] = char(c >> 24);
            p[1021] = char(c >> 16);
            p[1022] = char(c >> 8);
            p[1023] = char(c);
        }
    }
    auto read = scantag::io::parseE57Bytes(bytes, "fuzz.e57", {});
    if (read.ok()) {
        for (const auto& scan : read->scans)
            if (!scan.cloud.validate("fuzz").ok()) __builtin_trap(); // a returned cloud must be consistent
    }
    (void)scantag::io::inspectE57Bytes(bytes, "fuzz.e57");
    return 0;
}
