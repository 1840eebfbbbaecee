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

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace scantag::model;
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    auto list = parseCorrectionsJson(text, "fuzz.json");
    if (!list) {
        // The same bytes as one project record of each operation type.
        for (const char* type : {"edit-opening", "split-wall", "merge-walls", "delete-wall", "delete-opening", "delete-molding"})
            (void)fromRecord(type, text);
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
