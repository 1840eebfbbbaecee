// libFuzzer entry for the LLRP capture reader (docs/formats/llrp.md). Every read kept must be
// whole (an EPC of whole 16-bit words, count >= 1, antenna >= 1, a byte offset inside the input),
// and nothing may crash, hang or read out of bounds.
#include "core/rfid/LlrpReader.h"

#include <cstdint>
#include <cstdlib>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace scantag::rfid;
    const std::string_view bytes(reinterpret_cast<const char*>(data), size);
    (void)llrpConfidence("fuzz.bin", bytes.substr(0, 4096));
    auto log = parseLlrpCapture(bytes, "fuzz.bin");
    if (!log) return 0;
    for (const TagRead& r : log->reads) {
        if (r.epc.empty() || r.epc.size() % 4 != 0 || r.count < 1) std::abort();
        if (r.antenna && *r.antenna < 1) std::abort();
        if (r.byte < 0 || std::size_t(r.byte) >= size) std::abort();
        if (r.payload && validateTag(*r.payload)) std::abort();
    }
    for (const ReadProblem& p : log->skipped)
        if (p.byte < 0 || std::size_t(p.byte) > size) std::abort();
    return 0;
}
