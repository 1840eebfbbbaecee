// libFuzzer entry for the tag user-memory payload decoder (docs/formats/tag-payload.md). A payload
// that decodes must validate, re-encode, and decode again to the same record: anything else, or
// a crash, is a finding.
#include "core/rfid/TagPayload.h"

#include <cstdint>
#include <cstdlib>
#include <span>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace scantag::rfid;
    auto t = decodeTagPayload(std::span(data, size));
    if (!t) return 0;
    if (validateTag(*t)) std::abort();
    auto again = encodeTagPayload(*t);
    if (!again) std::abort();
    auto back = decodeTagPayload(*again);
    if (!back || !(*back == *t)) std::abort();
    return 0;
}
