#include "core/model/StructureJson.h"

#include <cmath>

namespace scantag::model {

using nlohmann::json;
using namespace scantag::structure;

StructureSection sectionOf(const StructureResult& r) {
    StructureSection s;
    s.floor = r.floor;
    s.ceiling = r.ceiling;
    s.polygon = r.polygon;
    s.walls = r.walls;
    for (auto& w : s.walls) w.labels = {};
    s.openings = r.openings;
    s.moldings = r.moldings;
    s.columns = r.columns;
    s.tags = r.tags;
    static const char* names[] = {"free", "floor", "ceiling", "wall", "column", "outside"};
    for (const char* n : names) s.pointUse[n] = 0;
    for (PointUse u : r.use) ++s.pointUse[names[int(u)]];
    return s;
}

namespace detail {

namespace {

json vec(const Eigen::Vector2d& v) { return json::array({v.x(), v.y()}); }
json vec(const Eigen::Vector3d& v) { return json::array({v.x(), v.y(), v.z()}); }
json tagOrNull(const std::string& t) { return t.empty() ? json(nullptr) : json(t); }

json plane(const HorizontalPlane& h) {
    return {{"z", h.z}, {"normal", vec(h.normal)}, {"rms_m", h.rmsM}, {"points", h.points}, {"tag", tagOrNull(h.tag)}};
}

// Reading helpers: each throws Bad with the key that is wrong, caught per element.
struct Bad { std::string what; };
double num(const json& j, const char* key) {
    const auto it = j.find(key);
    if (it == j.end() || !it->is_number() || !std::isfinite(it->get<double>())) throw Bad{std::string("\"") + key + "\" is not a number"};
    return it->get<double>();
}
template <int N>
Eigen::Matrix<double, N, 1> vecN(const json& j, const char* key) {
    const auto it = j.find(key);
    if (it == j.end() || !it->is_array() || it->size() != N) throw Bad{std::string("\"") + key + "\" needs " + std::to_string(N) + " numbers"};
    Eigen::Matrix<double, N, 1> v;
    for (int k = 0; k < N; ++k) {
        if (!(*it)[std::size_t(k)].is_number()) throw Bad{std::string("\"") + key + "\" holds a non-number"};
        v[k] = (*it)[std::size_t(k)].get<double>();
    }
    return v;
}
std::string str(const json& j, const char* key, bool required = true) {
    const auto it = j.find(key);
    if (it != j.end() && it->is_string()) return it->get<std::string>();
    if (it != j.end() && it->is_null() && !required) return {};
    if (it == j.end() && !required) return {};
    throw Bad{std::string("\"") + key + "\" is not a string"};
}

HorizontalPlane readPlane(const json& j) {
    HorizontalPlane h;
    h.z = num(j, "z");
    if (j.contains("normal")) h.normal = vecN<3>(j, "normal");
    if (j.contains("rms_m")) h.rmsM = num(j, "rms_m");
    if (j.contains("points") && j["points"].is_number_unsigned()) h.points = j["points"].get<std::size_t>();
    h.tag = str(j, "tag", false);
    return h;
}

} // namespace

json structureToJson(const StructureSection& s) {
    json polygon = json::array();
    for (const auto& v : s.polygon) polygon.push_back(vec(v));
    json walls = json::array();
    for (const Wall& w : s.walls) {
        json e = {{"id", w.id}, {"start", vec(w.start)}, {"end", vec(w.end)}, {"height_m", w.heightM},
                  {"plane", json::array({w.plane[0], w.plane[1], w.plane[2], w.plane[3]})}, {"rms_m", w.rmsM},
                  {"points", w.points}, {"tag", tagOrNull(w.tag)}};
        if (w.taggedLengthM) e["tagged_length_m"] = *w.taggedLengthM;
        if (auto it = s.labelImages.find(w.id); it != s.labelImages.end()) e["labels"] = it->second;
        walls.push_back(e);
    }
    json openings = json::array();
    for (const Opening& o : s.openings)
        openings.push_back({{"id", o.id}, {"wall", o.wall}, {"type", std::string(toString(o.kind))}, {"center", vec(o.centre)},
                            {"width_m", o.widthM()}, {"height_m", o.heightM()}, {"sill_m", o.z0}, {"u_m", json::array({o.u0, o.u1})},
                            {"seen_u_m", json::array({o.seenU0, o.seenU1})}, {"seen_z_m", json::array({o.seenZ0, o.seenZ1})},
                            {"firm", {{"left", o.firmLeft}, {"right", o.firmRight}, {"bottom", o.firmBottom}, {"top", o.firmTop}}},
                            {"depth_behind_m", o.depthBehindM}, {"tag", tagOrNull(o.tag)}});
    json moldings = json::array();
    for (const Molding& m : s.moldings)
        moldings.push_back({{"id", m.id}, {"kind", std::string(toString(m.kind))}, {"wall", m.wall},
                            {"opening", m.opening.empty() ? json(nullptr) : json(m.opening)}, {"u_m", json::array({m.u0, m.u1})},
                            {"z_m", json::array({m.z0, m.z1})}, {"profile_m", m.profileM}, {"depth_m", m.depthM},
                            {"length_m", m.lengthM}, {"hidden_m", m.hiddenM}, {"tag", tagOrNull(m.tag)}});
    json columns = json::array();
    for (const Column& c : s.columns)
        columns.push_back({{"id", c.id}, {"kind", std::string(toString(c.kind))}, {"center", vec(c.centre)}, {"size_m", c.sizeM},
                           {"yaw_deg", c.yawDeg}, {"rms_m", c.rmsM}, {"tag", tagOrNull(c.tag)}});
    json tags = json::array();
    for (const TagOutcome& t : s.tags)
        tags.push_back({{"epc", t.epc}, {"element", t.element}, {"matched", t.matched.empty() ? json(nullptr) : json(t.matched)},
                        {"status", t.status}, {"change", t.change}});
    json use = json::object();
    for (const auto& [k, v] : s.pointUse) use[k] = v;
    return {{"floor", plane(s.floor)}, {"ceiling", plane(s.ceiling)}, {"polygon", polygon}, {"walls", walls},
            {"openings", openings}, {"moldings", moldings}, {"columns", columns}, {"tags", tags}, {"point_use", use}};
}

StructureSection structureFromJson(const json& j, const std::string& who, std::vector<Error>& problems) {
    StructureSection s;
    auto each = [&](const char* key, auto&& read) {
        const auto it = j.find(key);
        if (it == j.end()) return;
        if (!it->is_array()) { problems.push_back(makeError(ErrorCode::MalformedFile, who + ": structure." + key + " is not an array")); return; }
        for (std::size_t i = 0; i < it->size(); ++i) {
            const json& e = (*it)[i];
            try {
                if (!e.is_object()) throw Bad{"not an object"};
                read(e);
            } catch (const Bad& b) {
                problems.push_back(makeError(ErrorCode::MalformedFile,
                                             who + ": structure." + key + "[" + std::to_string(i) + "]: " + b.what));
            }
        }
    };
    for (const char* key : {"floor", "ceiling"}) {
        const auto it = j.find(key);
        if (it == j.end()) continue;
        try {
            if (!it->is_object()) throw Bad{"not an object"};
            (std::string(key) == "floor" ? s.floor : s.ceiling) = readPlane(*it);
        } catch (const Bad& b) {
            problems.push_back(makeError(ErrorCode::MalformedFile, who + ": structure." + key + ": " + b.what));
        }
    }
    if (const auto it = j.find("polygon"); it != j.end() && it->is_array())
        for (const json& v : *it)
            if (v.is_array() && v.size() == 2 && v[0].is_number() && v[1].is_number())
                s.polygon.emplace_back(v[0].get<double>(), v[1].get<double>());
    each("walls", [&](const json& e) {
        Wall w;
        w.id = str(e, "id");
        w.start = vecN<2>(e, "start");
        w.end = vecN<2>(e, "end");
        w.heightM = num(e, "height_m");
        w.plane = vecN<4>(e, "plane");
        if (e.contains("rms_m")) w.rmsM = num(e, "rms_m");
        if (e.contains("points") && e["points"].is_number_unsigned()) w.points = e["points"].get<std::size_t>();
        w.tag = str(e, "tag", false);
        if (e.contains("tagged_length_m")) w.taggedLengthM = num(e, "tagged_length_m");
        if (const std::string l = str(e, "labels", false); !l.empty()) s.labelImages[w.id] = l;
        s.walls.push_back(w);
    });
    each("openings", [&](const json& e) {
        Opening o;
        o.id = str(e, "id");
        o.wall = str(e, "wall");
        const std::string type = str(e, "type");
        if (type == "door") o.kind = OpeningKind::Door;
        else if (type == "window") o.kind = OpeningKind::Window;
        else if (type == "hole") o.kind = OpeningKind::Hole;
        else throw Bad{"\"type\" is \"" + type + "\", expected door, window or hole"};
        o.centre = vecN<3>(e, "center");
        const Eigen::Vector2d u = e.contains("u_m") ? vecN<2>(e, "u_m") : Eigen::Vector2d(0, num(e, "width_m"));
        o.u0 = u[0];
        o.u1 = u[1];
        o.z0 = num(e, "sill_m");
        o.z1 = o.z0 + num(e, "height_m");
        if (const auto f = e.find("firm"); f != e.end() && f->is_object()) {
            auto flag = [&](const char* k) { return !f->contains(k) || !(*f)[k].is_boolean() || (*f)[k].get<bool>(); };
            o.firmLeft = flag("left"); o.firmRight = flag("right"); o.firmBottom = flag("bottom"); o.firmTop = flag("top");
        }
        if (e.contains("depth_behind_m")) o.depthBehindM = num(e, "depth_behind_m");
        const Eigen::Vector2d su = e.contains("seen_u_m") ? vecN<2>(e, "seen_u_m") : Eigen::Vector2d(o.u0, o.u1);
        const Eigen::Vector2d sz = e.contains("seen_z_m") ? vecN<2>(e, "seen_z_m") : Eigen::Vector2d(o.z0, o.z1);
        o.seenU0 = su[0]; o.seenU1 = su[1]; o.seenZ0 = sz[0]; o.seenZ1 = sz[1];
        o.tag = str(e, "tag", false);
        s.openings.push_back(o);
    });
    each("moldings", [&](const json& e) {
        Molding m;
        m.id = str(e, "id");
        const std::string kind = str(e, "kind");
        if (auto k = structure::parseMoldingKind(kind)) m.kind = *k;
        else throw Bad{"\"kind\" is \"" + kind + "\", expected skirting, crown or architrave"};
        m.wall = str(e, "wall");
        m.opening = str(e, "opening", false);
        const Eigen::Vector2d u = vecN<2>(e, "u_m"), z = vecN<2>(e, "z_m");
        if (!(u[1] > u[0]) || !(z[1] > z[0])) throw Bad{"\"u_m\" and \"z_m\" must each rise"};
        m.u0 = u[0]; m.u1 = u[1]; m.z0 = z[0]; m.z1 = z[1];
        m.profileM = num(e, "profile_m");
        m.depthM = num(e, "depth_m");
        m.lengthM = e.contains("length_m") ? num(e, "length_m") : m.u1 - m.u0;
        if (e.contains("hidden_m")) m.hiddenM = num(e, "hidden_m");
        m.tag = str(e, "tag", false);
        s.moldings.push_back(m);
    });
    each("columns", [&](const json& e) {
        Column c;
        c.id = str(e, "id");
        const std::string kind = str(e, "kind");
        if (kind == "cylinder") c.kind = ColumnKind::Cylinder;
        else if (kind == "square") c.kind = ColumnKind::Square;
        else throw Bad{"\"kind\" is \"" + kind + "\", expected cylinder or square"};
        c.centre = vecN<2>(e, "center");
        c.sizeM = num(e, "size_m");
        if (e.contains("yaw_deg")) c.yawDeg = num(e, "yaw_deg");
        if (e.contains("rms_m")) c.rmsM = num(e, "rms_m");
        c.tag = str(e, "tag", false);
        s.columns.push_back(c);
    });
    each("tags", [&](const json& e) {
        TagOutcome t;
        t.epc = str(e, "epc");
        t.element = str(e, "element");
        t.matched = str(e, "matched", false);
        t.status = str(e, "status");
        t.change = str(e, "change", false);
        s.tags.push_back(t);
    });
    if (const auto it = j.find("point_use"); it != j.end() && it->is_object())
        for (const auto& [k, v] : it->items())
            if (v.is_number_unsigned()) s.pointUse[k] = v.get<std::size_t>();
    return s;
}

} // namespace detail

} // namespace scantag::model
