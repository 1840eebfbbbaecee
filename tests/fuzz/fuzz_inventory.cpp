// libFuzzer entry for the robot inventory inputs (docs/formats/robot-poses.md): the pose log and
// the antenna mounts, and the position estimate they feed. The first byte says where the antenna
// file starts; the rest before it is the pose log. Whatever parses must give estimates that are
// finite, or an error.
#include "core/rfid/InventoryPositions.h"

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace scantag::rfid;
    if (size < 2) return 0;
    const std::string_view all(reinterpret_cast<const char*>(data) + 1, size - 1);
    const std::size_t cut = std::size_t(data[0]) * all.size() / 256;
    auto poses = parsePoseLog(all.substr(0, cut), "poses.csv");
    auto antennas = parseAntennaConfig(all.substr(cut), "antennas.csv");
    if (poses) {
        for (const auto& p : *poses)
            if (!std::isfinite(p.tS) || !std::isfinite(p.xM) || !std::isfinite(p.yM) || !std::isfinite(p.thetaRad))
                std::abort();
    }
    if (!poses || !antennas) return 0;
    RobotTrack track{*poses, *antennas, 0.0};
    std::vector<TagRead> reads;
    for (int i = 0; i < 4; ++i) {
        TagRead r;
        r.epc = "3034257bf400b780000" + std::to_string(4000 + i);
        r.epc.resize(24, '0');
        r.antenna = 1 + i % 2;
        if (i != 3) r.rssiDbm = -40.0 - i;
        if (!poses->empty()) r.firstUs = std::int64_t(((*poses)[0].tS + 0.5 * i) * 1e6);
        reads.push_back(r);
    }
    auto est = estimatePositions(reads, track);
    if (!est) return 0;
    for (const auto& [epc, e] : est->byEpc)
        if (!e.position.allFinite() || e.readsUsed < 1) std::abort();
    return 0;
}
