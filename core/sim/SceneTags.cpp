// RFID tags for the scene. Reads are simulated as if the reader rode on the nearest scanner
// set-up: a log-distance path loss gives RSSI, the bearing picks one of four antennas, and closer
// tags are read more often during the scan.
#include "core/sim/Epc.h"
#include "core/sim/SceneDraft.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace scantag::sim::detail {

namespace {

void simulateRead(const SceneSpec& s, TagRecord& tag, std::uint64_t serial) {
    double best = 1e300;
    const ScannerSpec* nearest = nullptr;
    for (const auto& sc : s.scanners) {
        const double dist = (sc.worldFromScan.translation() - tag.position).norm();
        if (dist < best) { best = dist; nearest = &sc; }
    }
    const std::uint64_t key = hashKey(s.options.seed, 0x7a9, serial);
    const double rssi = -38.0 - 22.0 * std::log10(std::max(best, 0.25)) + 1.5 * gaussianFromKey(key);
    tag.rssiDbm = std::round(std::clamp(rssi, -90.0, -30.0) * 10.0) / 10.0;
    if (nearest) {
        const Eigen::Vector3d rel = tag.position - nearest->worldFromScan.translation();
        double bearing = std::atan2(rel.y(), rel.x()) * 180.0 / std::numbers::pi - nearest->yawDeg;
        bearing = std::fmod(std::fmod(bearing + 45.0, 360.0) + 360.0, 360.0);
        tag.antenna = 1 + int(bearing / 90.0) % 4;
    }
    tag.readCount = std::max(1, int(std::lround(2.0 * (tag.rssiDbm + 90.0) + 3.0 * gaussianFromKey(key + 1))));
}

} // namespace

void assignTags(SceneDraft& d) {
    SceneSpec& s = d.spec;
    std::uint64_t serial = 0;
    auto add = [&](TagRecord tag) -> std::string {
        tag.epc = sgtin96(elementClassCode(tag.element), ++serial);
        simulateRead(s, tag, serial);
        s.tags.push_back(tag);
        return tag.epc;
    };
    for (std::size_t i = 0; i < s.walls.size(); ++i) {
        WallSpec& w = s.walls[i];
        TagRecord t;
        t.element = "wall";
        t.lengthM = d.wallLength(i);
        t.heightM = w.heightM;
        t.openings = int(w.openings.size());
        t.colour = w.colour;
        t.position = d.onWall(i, 0.5 * t.lengthM, 1.2);
        t.label = w.id;
        w.tag = add(t);
    }
    const Eigen::Vector2d c = [&] {
        Eigen::Vector2d sum = Eigen::Vector2d::Zero();
        for (const auto& v : s.roomPolygon) sum += v;
        return Eigen::Vector2d(sum / double(s.roomPolygon.size()));
    }();
    for (const char* element : {"floor", "ceiling"}) {
        TagRecord t;
        t.element = element;
        t.areaM2 = s.floorAreaM2;
        const bool floor = t.element == "floor";
        t.colour = floor ? Rgb8{168, 140, 110} : Rgb8{246, 246, 246};
        t.position = Eigen::Vector3d(c.x(), c.y(), floor ? s.floorZ : s.ceilingZ);
        t.label = floor ? "FLOOR" : "CEILING";
        (floor ? s.floorTag : s.ceilingTag) = add(t);
    }
    for (OpeningSpec& o : s.openings) {
        TagRecord t;
        t.element = "opening";
        t.kind = std::string(toString(o.type));
        t.widthM = o.widthM;
        t.heightM = o.heightM;
        t.colour = o.colour;
        t.position = o.centre + Eigen::Vector3d(0, 0, 0.5 * o.heightM);
        t.label = o.id;
        o.tag = add(t);
    }
    for (FurnitureSpec& f : s.furniture) {
        if (f.type == "box") continue; // clutter carries no tag, as in real surveys
        TagRecord t;
        t.element = f.type;
        t.colour = f.colour;
        t.position = f.centre;
        t.label = f.id;
        if (f.type == "table") {
            t.heightM = f.topHeightM;
            t.areaM2 = f.topAreaM2;
            t.position.z() = f.topHeightM - 0.04; // under the top
        } else if (f.type == "wardrobe") {
            t.widthM = f.dimsM.x();
            t.depthM = f.dimsM.y();
            t.heightM = f.dimsM.z();
        } else if (f.type == "chair") {
            t.kind = "chair";
            t.legLengthM = f.legLengthM;
            t.legSeparationM = f.legSeparationM;
        } else if (f.type == "sofa") {
            t.kind = "sofa";
            t.areaM2 = f.seatAreaM2;
            t.volumeM3 = f.volumeM3;
        } else if (f.type == "column") {
            t.kind = f.kind;
            t.widthM = f.dimsM.x();
            t.heightM = f.dimsM.z();
        }
        f.tag = add(t);
    }
    // Moldings last, so a scene's other tags keep their serials with moldings on or off.
    for (MoldingSpec& m : s.moldings) {
        std::size_t wi = 0;
        while (wi + 1 < s.walls.size() && s.walls[wi].id != m.wall) ++wi;
        TagRecord t;
        t.element = "molding";
        t.kind = "wall";
        for (const OpeningSpec& o : s.openings)
            if (o.id == m.opening) t.kind = std::string(toString(o.type));
        t.lengthM = m.lengthM;
        t.widthM = m.profileM;
        t.depthM = m.depthM;
        t.colour = m.colour;
        t.position = d.onWall(wi, 0.5 * (m.u0 + m.u1), m.kind == "architrave" ? m.z1 - 0.5 * m.profileM : 0.5 * (m.z0 + m.z1),
                              m.depthM);
        t.label = m.id;
        m.tag = add(t);
    }
}

} // namespace scantag::sim::detail
