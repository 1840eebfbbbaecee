// The structure operations of core/model/Corrections.h. Moldings follow their wall and opening:
// deleting either deletes them, a merge carries them over, a split cuts a run in two, an edited
// opening takes its architrave along at the same profile, and an edited door clears the skirting
// from its new frame. Each checks before it changes anything; the callers in Corrections.cpp apply
// to a copy anyway, so a list is all or nothing.
#include "core/model/StructureCorrections.h"

#include "core/model/Model.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace scantag::model {

using structure::CellLabel;
using structure::LabelImage;
using structure::Molding;
using structure::MoldingKind;
using structure::Opening;
using structure::Wall;

namespace {

Error bad(const std::string& what) { return makeError(ErrorCode::InvalidArgument, what); }

std::string fmt(double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%.2f", v);
    return b;
}

Wall* wallOf(StructureSection& s, const std::string& id) {
    for (auto& w : s.walls)
        if (w.id == id) return &w;
    return nullptr;
}

Eigen::Vector2d direction(const Wall& w) {
    const Eigen::Vector2d d = w.end - w.start;
    return d.norm() > 0 ? Eigen::Vector2d(d.normalized()) : Eigen::Vector2d::UnitX();
}

// The room is on the left of start -> end, and the plane's normal points into it.
void setLine(Wall& w, const Eigen::Vector2d& start, const Eigen::Vector2d& end) {
    w.start = start;
    w.end = end;
    const Eigen::Vector2d d = direction(w);
    const Eigen::Vector2d n(-d.y(), d.x());
    w.plane = Eigen::Vector4d(n.x(), n.y(), 0.0, -n.dot(start));
}

// Columns [c0, c1) of a label image.
LabelImage cropColumns(const LabelImage& img, int c0, int c1) {
    LabelImage out;
    out.cellM = img.cellM;
    if (img.cells.empty()) return out;
    c0 = std::clamp(c0, 0, img.cols);
    c1 = std::clamp(c1, c0, img.cols);
    out.cols = c1 - c0;
    out.rows = img.rows;
    out.cells.reserve(std::size_t(out.cols) * out.rows);
    for (int r = 0; r < img.rows; ++r)
        for (int c = c0; c < c1; ++c) out.cells.push_back(img.at(c, r));
    return out;
}

// The merged wall's image, resampled from whichever source wall each of its cells lies on.
LabelImage mergedLabels(const Wall& merged, const Wall& a, const Wall& b) {
    LabelImage out;
    const LabelImage* any = !a.labels.cells.empty() ? &a.labels : (!b.labels.cells.empty() ? &b.labels : nullptr);
    if (!any) return out;
    out.cellM = any->cellM;
    out.rows = std::max(a.labels.rows, b.labels.rows);
    out.cols = std::max(1, int(std::ceil(wallLengthM(merged) / out.cellM - 1e-6))); // as the labeller, minus rounding noise
    out.cells.assign(std::size_t(out.cols) * out.rows, CellLabel::Unseen);
    const Eigen::Vector2d d = direction(merged);
    for (int c = 0; c < out.cols; ++c) {
        const Eigen::Vector2d p = merged.start + d * ((c + 0.5) * out.cellM);
        for (const Wall* src : {&a, &b}) {
            const LabelImage& img = src->labels;
            if (img.cells.empty()) continue;
            const double u = (p - src->start).dot(direction(*src));
            const int sc = int(std::floor(u / img.cellM));
            if (sc < 0 || sc >= img.cols) continue;
            for (int r = 0; r < std::min(out.rows, img.rows); ++r) out.cells[std::size_t(r) * out.cols + c] = img.at(sc, r);
            break;
        }
    }
    return out;
}

Status deleteWall(StructureSection& s, const std::string& id) {
    if (!wallOf(s, id)) return bad("no wall " + id);
    std::erase_if(s.walls, [&](const Wall& w) { return w.id == id; });
    std::erase_if(s.openings, [&](const Opening& o) { return o.wall == id; });
    std::erase_if(s.moldings, [&](const Molding& m) { return m.wall == id; });
    s.labelImages.erase(id);
    return {};
}

Status deleteOpening(StructureSection& s, const std::string& id) {
    const auto before = s.openings.size();
    std::erase_if(s.openings, [&](const Opening& o) { return o.id == id; });
    if (s.openings.size() == before) return bad("no opening " + id);
    std::erase_if(s.moldings, [&](const Molding& m) { return m.opening == id; });
    return {};
}

Status deleteMolding(StructureSection& s, const std::string& id) {
    const auto before = s.moldings.size();
    std::erase_if(s.moldings, [&](const Molding& m) { return m.id == id; });
    if (s.moldings.size() == before) return bad("no molding " + id);
    return {};
}

Status mergeWalls(StructureSection& s, const std::string& ida, const std::string& idb) {
    if (ida == idb) return bad("cannot merge wall " + ida + " with itself");
    Wall* a = wallOf(s, ida);
    Wall* b = wallOf(s, idb);
    if (!a) return bad("no wall " + ida);
    if (!b) return bad("no wall " + idb);
    // One line through both, weighted by length, oriented as the first wall (room on its left).
    const double la = wallLengthM(*a), lb = wallLengthM(*b);
    Eigen::Vector2d d = direction(*a) * la + direction(*b) * (direction(*b).dot(direction(*a)) >= 0 ? lb : -lb);
    d = d.norm() > 0 ? Eigen::Vector2d(d.normalized()) : direction(*a);
    const Eigen::Vector2d mid = (la * 0.5 * (a->start + a->end) + lb * 0.5 * (b->start + b->end)) / std::max(1e-9, la + lb);
    double lo = 1e300, hi = -1e300;
    for (const Eigen::Vector2d& p : {a->start, a->end, b->start, b->end}) {
        lo = std::min(lo, (p - mid).dot(d));
        hi = std::max(hi, (p - mid).dot(d));
    }
    Wall m = *a;
    m.id = ida + "+" + idb;
    setLine(m, mid + d * lo, mid + d * hi);
    m.heightM = std::max(a->heightM, b->heightM);
    m.points = a->points + b->points;
    m.rmsM = std::max(a->rmsM, b->rmsM);
    m.tag = !a->tag.empty() ? a->tag : b->tag;
    m.taggedLengthM = a->taggedLengthM ? a->taggedLengthM : b->taggedLengthM;
    m.labels = mergedLabels(m, *a, *b);
    for (Opening& o : s.openings) {
        if (o.wall != ida && o.wall != idb) continue;
        const double uc = (o.centre.head<2>() - m.start).dot(d), half = 0.5 * o.widthM();
        const double shift = uc - 0.5 * (o.u0 + o.u1); // the seen extent moves with the rectangle
        o.u0 = uc - half;
        o.u1 = uc + half;
        o.seenU0 += shift;
        o.seenU1 += shift;
        o.wall = m.id;
    }
    for (Molding& g : s.moldings) {
        const Wall* src = g.wall == ida ? a : (g.wall == idb ? b : nullptr);
        if (!src) continue;
        const Eigen::Vector2d c = src->start + direction(*src) * (0.5 * (g.u0 + g.u1));
        const double uc = (c - m.start).dot(d), half = 0.5 * (g.u1 - g.u0);
        g.u0 = uc - half;
        g.u1 = uc + half;
        g.wall = m.id;
    }
    const auto pos = std::size_t(a - s.walls.data());
    s.walls[pos] = std::move(m);
    s.labelImages.erase(ida);
    s.labelImages.erase(idb);
    std::erase_if(s.walls, [&](const Wall& w) { return w.id == idb; });
    return {};
}

// Cuts skirting or crown run g around [lo, hi], which lies inside it: g keeps the part before lo
// as M.1 and the part after hi comes back as M.2, both untagged (the tag described the whole run).
Molding cutRun(Molding& g, double lo, double hi) {
    Molding rest = g;
    rest.id = g.id + ".2";
    rest.u0 = hi;
    rest.tag.clear();
    rest.lengthM = rest.u1 - rest.u0;
    rest.hiddenM = std::min(g.hiddenM, rest.lengthM);
    g.id += ".1";
    g.tag.clear();
    g.u1 = lo;
    g.lengthM = g.u1 - g.u0;
    g.hiddenM = std::min(g.hiddenM, g.lengthM);
    return rest;
}

Status splitWall(StructureSection& s, const std::string& id, double atM) {
    Wall* w = wallOf(s, id);
    if (!w) return bad("no wall " + id);
    const double len = wallLengthM(*w);
    if (!(atM > 0.05 && atM < len - 0.05))
        return bad("split point " + fmt(atM) + " m lies outside wall " + id + " (0.05.." + fmt(len - 0.05) + " m)");
    for (const Opening& o : s.openings)
        if (o.wall == id && atM > o.u0 && atM < o.u1) return bad("split point " + fmt(atM) + " m of wall " + id + " lies inside opening " + o.id);
    for (const Molding& g : s.moldings)
        if (g.wall == id && g.kind == MoldingKind::Architrave && atM > g.u0 && atM < g.u1)
            return bad("split point " + fmt(atM) + " m of wall " + id + " lies inside architrave " + g.id);
    const Eigen::Vector2d d = direction(*w), cut = w->start + d * atM;
    Wall first = *w, second = *w;
    first.id = id + ".1";
    second.id = id + ".2";
    setLine(first, w->start, cut);
    setLine(second, cut, w->end);
    first.tag = second.tag = {}; // the wall's tag described the whole wall, not either piece
    first.taggedLengthM = second.taggedLengthM = std::nullopt;
    const double frac = atM / len;
    first.points = std::size_t(double(w->points) * frac);
    second.points = w->points - first.points;
    const int col = w->labels.cellM > 0 ? int(std::lround(atM / w->labels.cellM)) : 0;
    first.labels = cropColumns(w->labels, 0, col);
    second.labels = cropColumns(w->labels, col, w->labels.cols);
    for (Opening& o : s.openings) {
        if (o.wall != id) continue;
        if (o.u1 <= atM) {
            o.wall = first.id;
        } else {
            o.wall = second.id;
            o.u0 -= atM;
            o.u1 -= atM;
            o.seenU0 -= atM;
            o.seenU1 -= atM;
        }
    }
    // An architrave goes with its opening; a run across the cut becomes two runs, untagged (the
    // tag described the whole run).
    std::vector<Molding> pieces;
    for (Molding& g : s.moldings) {
        if (g.wall != id) continue;
        bool toSecond = g.u0 >= atM;
        if (g.kind == MoldingKind::Architrave) {
            if (const Opening* o = findOpening(s, g.opening)) toSecond = o->wall == second.id;
        } else if (g.u0 < atM && g.u1 > atM) {
            Molding rest = cutRun(g, atM, atM);
            rest.wall = second.id;
            rest.u0 -= atM;
            rest.u1 -= atM;
            pieces.push_back(rest);
            toSecond = false;
        }
        g.wall = toSecond ? second.id : first.id;
        if (toSecond) { g.u0 -= atM; g.u1 -= atM; }
    }
    s.moldings.insert(s.moldings.end(), pieces.begin(), pieces.end());
    const auto pos = std::size_t(w - s.walls.data());
    s.labelImages.erase(id);
    s.walls[pos] = std::move(first);
    s.walls.insert(s.walls.begin() + std::ptrdiff_t(pos) + 1, std::move(second));
    return {};
}

// A skirting cannot run through a door or its frame: the parts of the wall's skirting runs inside
// [lo, hi] go. A run across the whole span is cut in two, as a split does; a trimmed run keeps
// its tag, being the same run, only shorter.
void clearSkirtingFrom(StructureSection& s, const std::string& wall, double lo, double hi) {
    std::vector<Molding> pieces;
    std::erase_if(s.moldings, [&](Molding& g) {
        if (g.wall != wall || g.kind != MoldingKind::Skirting || g.u1 <= lo || g.u0 >= hi) return false;
        if (g.u0 >= lo && g.u1 <= hi) return true;
        if (g.u0 < lo && g.u1 > hi) {
            pieces.push_back(cutRun(g, lo, hi));
            return false;
        }
        if (g.u0 < lo) {
            g.u1 = lo;
        } else {
            g.u0 = hi;
        }
        g.lengthM = g.u1 - g.u0;
        g.hiddenM = std::min(g.hiddenM, g.lengthM);
        return false;
    });
    s.moldings.insert(s.moldings.end(), pieces.begin(), pieces.end());
}

Status editOpening(StructureSection& s, const EditOpening& e) {
    struct { double u0, u1, z0, z1; } c{e.u0M, e.u1M, e.z0M, e.z1M};
    Opening* o = nullptr;
    for (auto& x : s.openings)
        if (x.id == e.opening) o = &x;
    if (!o) return bad("no opening " + e.opening);
    const Wall* w = findWall(s, o->wall);
    if (!w) return bad("opening " + e.opening + " lies on wall " + o->wall + ", which no longer exists");
    const double len = wallLengthM(*w), tol = 1e-6;
    if (!(c.u0 >= -tol && c.u1 <= len + tol && c.u1 - c.u0 >= 0.01))
        return bad("opening " + e.opening + ": " + fmt(c.u0) + ".." + fmt(c.u1) + " m does not fit along wall " + w->id + " (0.." +
                   fmt(len) + " m)");
    if (!(c.z0 >= -tol && c.z1 <= w->heightM + tol && c.z1 - c.z0 >= 0.01))
        return bad("opening " + e.opening + ": " + fmt(c.z0) + ".." + fmt(c.z1) + " m does not fit the wall's height (0.." +
                   fmt(w->heightM) + " m)");
    for (Molding& g : s.moldings) {
        if (g.opening != o->id) continue;
        // The frame keeps the width of each side as it was.
        g.u0 = c.u0 - (o->u0 - g.u0);
        g.u1 = c.u1 + (g.u1 - o->u1);
        g.z1 = c.z1 + (g.z1 - o->z1);
        const bool underSill = g.z0 < o->z0; // a window's frame has four sides, a door's three
        g.z0 = underSill ? c.z0 - (o->z0 - g.z0) : c.z0;
        g.lengthM += 2 * ((c.z1 - c.z0) - (o->z1 - o->z0)) + (underSill ? 2.0 : 1.0) * ((c.u1 - c.u0) - (o->u1 - o->u0));
    }
    if (o->kind == structure::OpeningKind::Door) {
        double lo = c.u0, hi = c.u1;
        for (const Molding& g : s.moldings)
            if (g.opening == o->id) lo = std::min(lo, g.u0), hi = std::max(hi, g.u1);
        clearSkirtingFrom(s, w->id, lo, hi);
    }
    o->u0 = o->seenU0 = c.u0;
    o->u1 = o->seenU1 = c.u1;
    o->z0 = o->seenZ0 = c.z0;
    o->z1 = o->seenZ1 = c.z1;
    // The operator's rectangle is a measurement: none of its edges is a bound any more.
    o->firmLeft = o->firmRight = o->firmBottom = o->firmTop = true;
    placeOpening(*o, *w, s.floor.z);
    return {};
}

// A correction of the structure needs one: detection (or a loaded model.json) made it.
Result<StructureSection*> structureOf(Model& m) {
    if (!m.structure) return bad("the model has no structure section (run detection first)");
    return &*m.structure;
}

// The JSON fields of the operations; errors name the field (Corrections.cpp adds the entry).
Error badField(const char* key, const char* expected) {
    return makeError(ErrorCode::MalformedFile, std::string(key) + ": expected " + expected);
}

Result<std::string> idField(const nlohmann::json& j, const char* key) {
    const auto it = j.find(key);
    if (it == j.end() || !it->is_string() || it->get<std::string>().empty()) return badField(key, "an element id (a non-empty string)");
    return it->get<std::string>();
}

Result<double> numberField(const nlohmann::json& j, const char* key) {
    const auto it = j.find(key);
    if (it == j.end() || !it->is_number() || !std::isfinite(it->get<double>())) return badField(key, "a finite number");
    return it->get<double>();
}

Result<std::pair<double, double>> rangeField(const nlohmann::json& j, const char* key) {
    const auto it = j.find(key);
    if (it == j.end() || !it->is_array() || it->size() != 2 || !(*it)[0].is_number() || !(*it)[1].is_number() ||
        !std::isfinite((*it)[0].get<double>()) || !std::isfinite((*it)[1].get<double>()))
        return badField(key, "[low, high] in metres");
    return std::pair((*it)[0].get<double>(), (*it)[1].get<double>());
}

} // namespace

// --- describe: the undo step's name ---
std::string DeleteWall::describe() const { return "Delete wall " + wall; }
std::string DeleteOpening::describe() const { return "Delete opening " + opening; }
std::string DeleteMolding::describe() const { return "Delete molding " + molding; }
std::string MergeWalls::describe() const { return "Merge walls " + first + " and " + second; }
std::string SplitWall::describe() const { return "Split wall " + wall + " at " + fmt(atM) + " m"; }
std::string EditOpening::describe() const {
    return "Edit opening " + opening + " (" + fmt(u1M - u0M) + " x " + fmt(z1M - z0M) + " m)";
}

// --- apply ---
Status DeleteWall::apply(Model& m) const {
    auto s = structureOf(m);
    return s ? deleteWall(**s, wall) : Status(s.error());
}
Status DeleteOpening::apply(Model& m) const {
    auto s = structureOf(m);
    return s ? deleteOpening(**s, opening) : Status(s.error());
}
Status DeleteMolding::apply(Model& m) const {
    auto s = structureOf(m);
    return s ? deleteMolding(**s, molding) : Status(s.error());
}
Status MergeWalls::apply(Model& m) const {
    auto s = structureOf(m);
    return s ? mergeWalls(**s, first, second) : Status(s.error());
}
Status SplitWall::apply(Model& m) const {
    auto s = structureOf(m);
    return s ? splitWall(**s, wall, atM) : Status(s.error());
}
Status EditOpening::apply(Model& m) const {
    auto s = structureOf(m);
    return s ? editOpening(**s, *this) : Status(s.error());
}

// --- JSON: the field names of the project records the GUI has always written ---
nlohmann::json DeleteWall::toJson() const { return {{"element", wall}}; }
nlohmann::json DeleteOpening::toJson() const { return {{"element", opening}}; }
nlohmann::json DeleteMolding::toJson() const { return {{"element", molding}}; }
nlohmann::json MergeWalls::toJson() const { return {{"element", first}, {"other", second}}; }
nlohmann::json SplitWall::toJson() const { return {{"element", wall}, {"split_at_m", atM}}; }
nlohmann::json EditOpening::toJson() const { return {{"element", opening}, {"u_m", {u0M, u1M}}, {"z_m", {z0M, z1M}}}; }

Result<DeleteWall> DeleteWall::fromJson(const nlohmann::json& j) {
    auto id = idField(j, "element");
    if (!id) return id.error();
    return DeleteWall{*id};
}
Result<DeleteOpening> DeleteOpening::fromJson(const nlohmann::json& j) {
    auto id = idField(j, "element");
    if (!id) return id.error();
    return DeleteOpening{*id};
}
Result<DeleteMolding> DeleteMolding::fromJson(const nlohmann::json& j) {
    auto id = idField(j, "element");
    if (!id) return id.error();
    return DeleteMolding{*id};
}
Result<MergeWalls> MergeWalls::fromJson(const nlohmann::json& j) {
    auto a = idField(j, "element");
    if (!a) return a.error();
    auto b = idField(j, "other");
    if (!b) return b.error();
    return MergeWalls{*a, *b};
}
Result<SplitWall> SplitWall::fromJson(const nlohmann::json& j) {
    auto id = idField(j, "element");
    if (!id) return id.error();
    auto at = numberField(j, "split_at_m");
    if (!at) return at.error();
    return SplitWall{*id, *at};
}
Result<EditOpening> EditOpening::fromJson(const nlohmann::json& j) {
    auto id = idField(j, "element");
    if (!id) return id.error();
    auto u = rangeField(j, "u_m");
    if (!u) return u.error();
    auto z = rangeField(j, "z_m");
    if (!z) return z.error();
    return EditOpening{*id, u->first, u->second, z->first, z->second};
}

const structure::Wall* findWall(const StructureSection& s, const std::string& id) {
    for (const auto& w : s.walls)
        if (w.id == id) return &w;
    return nullptr;
}

const structure::Opening* findOpening(const StructureSection& s, const std::string& id) {
    for (const auto& o : s.openings)
        if (o.id == id) return &o;
    return nullptr;
}

const structure::Molding* findMolding(const StructureSection& s, const std::string& id) {
    for (const auto& m : s.moldings)
        if (m.id == id) return &m;
    return nullptr;
}

double wallLengthM(const structure::Wall& w) { return (w.end - w.start).norm(); }

} // namespace scantag::model
