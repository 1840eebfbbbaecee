// libFuzzer entry for the canonical tag-table reader (docs/formats/tags-csv.md). The input is
// tried as it is and under the canonical header, so the fuzzer reaches the row parser at once. A
// table that parses must write and read back to the same records.
#include "core/rfid/TagTableCsv.h"

#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

namespace {

void check(std::string_view text) {
    using namespace scantag::rfid;
    auto tags = parseTagTable(text, "fuzz.csv");
    if (!tags) return;
    auto written = formatTagTable(*tags);
    if (!written) std::abort();
    auto back = parseTagTable(*written, "fuzz.csv");
    if (!back || back->size() != tags->size()) std::abort();
    for (std::size_t i = 0; i < tags->size(); ++i)
        if (!((*back)[i] == (*tags)[i])) std::abort();
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view bytes(reinterpret_cast<const char*>(data), size);
    check(bytes);
    check(std::string(scantag::rfid::kTagTableHeader) + "\n" + std::string(bytes));
    return 0;
}
