#include "core/sim/SimulationOutputs.h"

#include "core/sim/TextFormat.h"

#include <nlohmann/json.hpp>

namespace scantag::sim {

namespace {

using nlohmann::json;

json vec(const Eigen::Vector3d& v) { return json::array({v.x(), v.y(), v.z()}); }
json vec(const Eigen::Vector2d& v) { return json::array({v.x(), v.y()}); }
json optionalTag(const std::string& epc) { return epc.empty() ? json(nullptr) : json(epc); }

} // namespace

std::string groundTruthJson(const SceneSpec& s, const ScanOptions& scanOptions) {
    json j;
    j["format"] = "scantag-sim-ground-truth";
    j["version"] = 1;
    j["seed"] = s.options.seed;
    j["layout"] = std::string(toString(s.options.layout));
    j["parameters"] = {
        {"scanner_count", s.options.scannerCount},
        {"furnished", s.options.furnished},
        {"target_count", s.options.targetCount},
        {"moldings", s.options.moldings},
        {"step_deg", scanOptions.stepDeg},
        {"range_noise_m", scanOptions.rangeNoiseM},
        {"max_range_m", scanOptions.maxRangeM},
        {"elevation_min_deg", scanOptions.elevationMinDeg},
        {"elevation_max_deg", scanOptions.elevationMaxDeg},
        {"noise_seed", scanOptions.noiseSeed ? scanOptions.noiseSeed : s.options.seed},
    };
    j["units"] = "m";
    j["frame"] = "world = room frame, z up, floor at z = 0";
    j["floor_z"] = s.floorZ;
    j["ceiling_z"] = s.ceilingZ;
    j["wall_thickness_m"] = s.wallThicknessM;
    j["outdoor_ground_z"] = s.outdoorGroundZ;
    j["corridor_wall"] = s.corridorWall.empty() ? json(nullptr) : json(s.corridorWall);
    json poly = json::array();
    for (const auto& v : s.roomPolygon) poly.push_back(vec(v));
    j["room_polygon"] = poly;
    j["floor"] = {{"z", s.floorZ}, {"area_m2", s.floorAreaM2}, {"tag", s.floorTag}};
    j["ceiling"] = {{"z", s.ceilingZ}, {"area_m2", s.floorAreaM2}, {"tag", s.ceilingTag}};

    json walls = json::array();
    for (const auto& w : s.walls)
        walls.push_back({{"id", w.id},
                         {"tag", w.tag},
                         {"start", vec(w.start)},
                         {"end", vec(w.end)},
                         {"length_m", (w.end - w.start).norm()},
                         {"height", w.heightM},
                         {"thickness", w.thicknessM},
                         {"plane", json::array({w.plane[0], w.plane[1], w.plane[2], w.plane[3]})},
                         {"colour", detail::hexColour(w.colour)},
                         {"openings", w.openings}});
    j["walls"] = walls;

    json openings = json::array();
    for (const auto& o : s.openings)
        openings.push_back({{"id", o.id},
                            {"tag", o.tag},
                            {"wall", o.wall},
                            {"type", std::string(toString(o.type))},
                            {"open", o.open},
                            {"centre", vec(o.centre)},
                            {"offset_m", o.offsetM},
                            {"width", o.widthM},
                            {"height", o.heightM},
                            {"sill_height", o.sillM},
                            {"colour", detail::hexColour(o.colour)}});
    j["openings"] = openings;

    json moldings = json::array();
    for (const auto& m : s.moldings)
        moldings.push_back({{"id", m.id},
                            {"tag", m.tag},
                            {"kind", m.kind},
                            {"wall", m.wall},
                            {"opening", m.opening.empty() ? json(nullptr) : json(m.opening)},
                            {"u_m", json::array({m.u0, m.u1})},
                            {"z_m", json::array({m.z0, m.z1})},
                            {"profile_m", m.profileM},
                            {"depth_m", m.depthM},
                            {"length_m", m.lengthM},
                            {"colour", detail::hexColour(m.colour)}});
    j["moldings"] = moldings;

    json furniture = json::array();
    for (const auto& f : s.furniture) {
        json e{{"id", f.id},
               {"tag", optionalTag(f.tag)},
               {"type", f.type},
               {"centre", vec(f.centre)},
               {"yaw_deg", f.yawDeg},
               {"dims", vec(f.dimsM)},
               {"colour", detail::hexColour(f.colour)}};
        if (!f.kind.empty()) e["kind"] = f.kind;
        if (f.topHeightM >= 0) e["top_height_m"] = f.topHeightM;
        if (f.topAreaM2 >= 0) e["top_area_m2"] = f.topAreaM2;
        if (f.legLengthM >= 0) e["leg_length_m"] = f.legLengthM;
        if (f.legSeparationM >= 0) e["leg_separation_m"] = f.legSeparationM;
        if (f.seatAreaM2 >= 0) e["seat_area_m2"] = f.seatAreaM2;
        if (f.volumeM3 >= 0) e["volume_m3"] = f.volumeM3;
        furniture.push_back(e);
    }
    j["furniture"] = furniture;

    json decor = json::array();
    for (const auto& d : s.decor)
        decor.push_back({{"id", d.id},
                         {"type", d.type},
                         {"wall", d.wall},
                         {"centre", vec(d.centre)},
                         {"width", d.widthM},
                         {"height", d.heightM},
                         {"standoff_m", d.standoffM},
                         {"colour", detail::hexColour(d.colour)}});
    j["decor"] = decor;

    json targets = json::array();
    for (const auto& t : s.targets)
        targets.push_back({{"id", t.id}, {"centre", vec(t.centre)}, {"radius", t.radiusM}, {"mount", t.mount}});
    j["targets"] = targets;

    json scans = json::array();
    for (const auto& sc : s.scanners) {
        const auto m = toRowMajor(sc.worldFromScan);
        scans.push_back({{"name", sc.name},
                         {"world_from_scan", json(std::vector<double>(m.begin(), m.end()))},
                         {"position", vec(Eigen::Vector3d(sc.worldFromScan.translation()))},
                         {"yaw_deg", sc.yawDeg}});
    }
    j["scans"] = scans;
    return j.dump(2) + "\n";
}

} // namespace scantag::sim
