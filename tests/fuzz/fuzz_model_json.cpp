// libFuzzer entry for model.json (docs/formats/model-json.md), structure section included. A
// document that parses must write and read back with the same scans and sections: a model the
// reader accepts but the writer cannot reproduce would lose an operator's work on the next save.
#include "core/model/Model.h"

#include <cstdint>
#include <cstdlib>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace scantag::model;
    const std::string text(reinterpret_cast<const char*>(data), size);
    auto m = fromJson(text, "fuzz.json");
    if (!m) return 0;
    auto back = fromJson(toJson(*m), "again.json");
    if (!back) std::abort();
    if (back->scans.size() != m->scans.size() || back->structure.has_value() != m->structure.has_value() ||
        back->registration.has_value() != m->registration.has_value() || back->tags.has_value() != m->tags.has_value())
        std::abort();
    return 0;
}
