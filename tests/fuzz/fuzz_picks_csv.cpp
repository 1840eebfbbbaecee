// libFuzzer entry for the picks CSV (docs/formats/picks-csv.md), all three row forms. A pick the
// reader returns names a target and a scan and holds finite coordinates or a grid cell.
#include "core/registration/Picks.h"

#include <cstdint>
#include <cstdlib>
#include <set>
#include <string>
#include <utility>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace scantag::registration;
    const std::string text(reinterpret_cast<const char*>(data), size);
    auto picks = parsePicksCsv(text, "fuzz.csv");
    if (!picks) return 0;
    std::set<std::pair<std::string, std::string>> seen;
    for (const Pick& p : *picks) {
        if (p.target.empty() || p.scan.empty()) std::abort();
        if (p.isCell() ? p.col < 0 : !p.local.allFinite()) std::abort();
        if (!seen.emplace(p.scan, p.target).second) std::abort(); // documented: a duplicate is an error
    }
    return 0;
}
