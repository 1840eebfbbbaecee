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
    // The reader rides on the scanner tripod and a project's world frame is scan 0's (the UCS), so
    // positions are written in that frame, as a real run would have them; the room frame stays in
    // ground_truth.json.
    const Eigen::Isometry3d ucsFromRoom =
        s.scanners.empty() ? Eigen::Isometry3d::Identity() : s.scanners.front().worldFromScan.inverse();
    for (const TagRecord& t : s.tags) {
        const Eigen::Vector3d p = ucsFromRoom * t.position;
        out << t.epc << ',' << t.element << ',' << t.kind << ',' << cell(t.lengthM, 3) << ',' << cell(t.widthM, 3)
            << ',' << cell(t.heightM, 3) << ',' << cell(t.depthM, 3) << ',' << cell(t.areaM2, 3) << ','
            << cell(t.volumeM3, 4) << ',' << cell(t.legLengthM, 3) << ',' << cell(t.legSeparationM, 3) << ','
            << (t.openings >= 0 ? std::to_string(t.openings) : std::string()) << ',' << detail::hexColour(t.colour)
            << ',' << detail::fixed(p.x(), 3) << ',' << detail::fixed(p.y(), 3) << ','
            << detail::fixed(p.z(), 3) << ',' << t.label << ',' << detail::fixed(t.rssiDbm, 1) << ','
            << t.antenna << ',' << t.readCount << '\n';
    }
    return out.str();
}

} // namespace scantag::sim
