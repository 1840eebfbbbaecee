// libFuzzer entry for corrections.json (docs/formats/corrections.md) and the project's correction
// records. A list that parses must write and parse back to the same list, and applying it to a real
// model (the sample room's model.json, data/sample_model.json) must succeed or leave the model
// exactly as it was: corrections are all or nothing. Any crash or hang is a finding.
#include "core/model/Corrections.h"
#include "core/model/Model.h"

#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <string_view>
#include <utility>
#include <variant>

namespace {

const scantag::model::Model& sampleModel() {
    static const scantag::model::Model m = [] {
        std::ifstream in(SCANTAG_FUZZ_SAMPLE_MODEL);
        std::stringstream text;
        text << in.rdbuf();
        auto r = scantag::model::fromJson(text.str(), "sample_model.json");
        if (!r || !r->structure) std::abort(); // the fixture itself is broken
        return *r;
    }();
    return m;
}

template <std::size_t... I>
void forEachTypeOf(std::index_sequence<I...>, const auto& f) {
    (f(std::variant_alternative_t<I, scantag::model::Correction>::kType), ...);
}

void forEachType(const auto& f) {
    forEachTypeOf(std::make_index_sequence<std::variant_size_v<scantag::model::Correction>>{}, f);
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace scantag::model;
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    auto list = parseCorrectionsJson(text, "fuzz.json");
    if (!list) {
        // The same bytes as one project record of each operation type: the types come from the
        // variant, so an operation added there is fuzzed here without a second list.
        forEachType([&](std::string_view type) { (void)fromRecord(type, text); });
        return 0;
    }
    const std::string written = toCorrectionsJson(*list);
    auto back = parseCorrectionsJson(written, "again.json");
    if (!back || back->size() != list->size() || toCorrectionsJson(*back) != written) std::abort();
    Model m = sampleModel();
    const std::string before = toJson(m);
    if (!applyCorrections(m, *list, "fuzz.json") && toJson(m) != before) std::abort();
    (void)toJson(m);
    return 0;
}
