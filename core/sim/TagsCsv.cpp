#include "core/sim/SimulationOutputs.h"

#include "core/sim/TextFormat.h"

#include <sstream>

namespace scantag::sim {

namespace {
// Negative means "does not apply": an empty cell.
std::string cell(double v, int decimals) { return v < 0 ? std::string() : detail::fixed(v, decimals); }
} // namespace

std::string tagsCsv(const SceneSpec& s) {
    std::ostringstream out;
    out << kTagsCsvHeader << '\n';
    for (const TagRecord& t : s.tags) {
        out << t.epc << ',' << t.element << ',' << t.kind << ',' << cell(t.lengthM, 3) << ',' << cell(t.widthM, 3)
            << ',' << cell(t.heightM, 3) << ',' << cell(t.depthM, 3) << ',' << cell(t.areaM2, 3) << ','
            << cell(t.volumeM3, 4) << ',' << cell(t.legLengthM, 3) << ',' << cell(t.legSeparationM, 3) << ','
            << (t.openings >= 0 ? std::to_string(t.openings) : std::string()) << ',' << detail::hexColour(t.colour)
            << ',' << detail::fixed(t.position.x(), 3) << ',' << detail::fixed(t.position.y(), 3) << ','
            << detail::fixed(t.position.z(), 3) << ',' << t.label << ',' << detail::fixed(t.rssiDbm, 1) << ','
            << t.antenna << ',' << t.readCount << '\n';
    }
    return out.str();
}

} // namespace scantag::sim
