// RFID refinement (Valero et al. §4, Table 1). A tag is matched to at most one element and an
// element takes at most one tag: the most pairs, then the least total cost. A pair qualifies only when every
// dimension the tag states is within tag_tolerance_m of what was measured; for an opening edge
// that is soft (bounded by occlusion) the measured size is only a lower bound. A tag's position,
// when the table has one, breaks ties between equally sized elements. Nothing is forced: a tag
// without a qualifying element is reported unmatched and changes nothing.
#include "core/structure/Stages.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>

namespace scantag::structure::detail {

namespace {

using rfid::Element;
using rfid::TagRecord;

std::string fmt(const char* what, double from, double to) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "%s %.3f -> %.3f m", what, from, to);
    return buf;
}

void append(std::string& s, const std::string& more) {
    if (more.empty()) return;
    if (!s.empty()) s += "; ";
    s += more;
}

// Size cost of a dimension known to lie in [lo, hi] (lo = hi when both edges are firm): 0 inside,
// the excess outside; < 0 means "does not qualify".
double sizeCost(double lo, double hi, double tagValue, double tol) {
    const double excess = tagValue < lo ? lo - tagValue : (tagValue > hi ? tagValue - hi : 0.0);
    if (excess > tol) return -1;
    // Inside a wide soft range any value fits; prefer pairs whose range is tight.
    return excess + 0.05 * (hi - lo);
}

std::optional<OpeningKind> kindOf(rfid::Kind k) {
    switch (k) {
    case rfid::Kind::Door: case rfid::Kind::Closet: return OpeningKind::Door;
    case rfid::Kind::Window: return OpeningKind::Window;
    case rfid::Kind::Hole: return OpeningKind::Hole;
    default: return std::nullopt;
    }
}

struct Pair { double cost; std::size_t tag, elem; };

// The assignment with the most qualifying pairs and, among those, the least total cost
// (Hungarian method on a square matrix where a non-qualifying pair costs more than any set of
// qualifying ones). Cheapest-pair-first is not enough: a soft-edged opening fits a neighbour's
// tag cheaply and leaves that neighbour, which fits only its own tag, with nothing.
template <typename CostFn>
std::vector<Pair> assign(std::size_t tags, std::size_t elems, CostFn cost) {
    const std::size_t n = std::max(tags, elems);
    if (tags == 0 || elems == 0) return {};
    std::vector<std::vector<double>> c(n, std::vector<double>(n, 0.0));
    double big = 1.0;
    for (std::size_t t = 0; t < tags; ++t)
        for (std::size_t e = 0; e < elems; ++e) {
            c[t][e] = cost(t, e);
            if (c[t][e] >= 0) big += c[t][e];
        }
    big *= 2 * double(n);
    for (std::size_t t = 0; t < n; ++t)
        for (std::size_t e = 0; e < n; ++e)
            if (t < tags && e < elems && c[t][e] < 0) c[t][e] = big;
            else if (t >= tags || e >= elems) c[t][e] = big; // padding: as bad as no pair
    // e-maxx formulation, 1-based potentials.
    const double inf = std::numeric_limits<double>::infinity();
    std::vector<double> u(n + 1, 0), v(n + 1, 0);
    std::vector<std::size_t> match(n + 1, 0), way(n + 1, 0);
    for (std::size_t i = 1; i <= n; ++i) {
        match[0] = i;
        std::size_t j0 = 0;
        std::vector<double> minv(n + 1, inf);
        std::vector<bool> used(n + 1, false);
        do {
            used[j0] = true;
            const std::size_t i0 = match[j0];
            double delta = inf;
            std::size_t j1 = 0;
            for (std::size_t j = 1; j <= n; ++j)
                if (!used[j]) {
                    const double cur = c[i0 - 1][j - 1] - u[i0] - v[j];
                    if (cur < minv[j]) { minv[j] = cur; way[j] = j0; }
                    if (minv[j] < delta) { delta = minv[j]; j1 = j; }
                }
            for (std::size_t j = 0; j <= n; ++j)
                if (used[j]) { u[match[j]] += delta; v[j] -= delta; }
                else minv[j] -= delta;
            j0 = j1;
        } while (match[j0] != 0);
        do { const std::size_t j1 = way[j0]; match[j0] = match[j1]; j0 = j1; } while (j0);
    }
    std::vector<Pair> chosen;
    for (std::size_t j = 1; j <= n; ++j) {
        const std::size_t t = match[j] - 1, e = j - 1;
        if (t < tags && e < elems && c[t][e] < big) chosen.push_back({c[t][e], t, e});
    }
    std::sort(chosen.begin(), chosen.end(), [](const Pair& a, const Pair& b) { return a.cost < b.cost; });
    return chosen;
}

double positionCost(const TagRecord& t, const Eigen::Vector3d& at) {
    return t.position ? 0.05 * (*t.position - at).norm() : 0.0;
}

} // namespace

void refineWithTags(std::span<const TagRecord> allTags, const StructureParams& p, StructureResult& out) {
    const double tol = p.tagToleranceM;
    std::vector<const TagRecord*> wallTags, openingTags, columnTags, planeTags;
    for (const TagRecord& t : allTags) {
        switch (t.element) {
        case Element::Wall: wallTags.push_back(&t); break;
        case Element::Opening: openingTags.push_back(&t); break;
        case Element::Column: columnTags.push_back(&t); break;
        case Element::Floor: case Element::Ceiling: planeTags.push_back(&t); break;
        default: break; // moldings: refineMoldingsWithTags; furniture: a later stage
        }
    }
    // Walls: length and height.
    auto wallPairs = assign(wallTags.size(), out.walls.size(), [&](std::size_t ti, std::size_t wi) {
        const TagRecord& t = *wallTags[ti];
        const Wall& w = out.walls[wi];
        double c = 0;
        if (t.lengthM) { const double d = std::abs(*t.lengthM - (w.end - w.start).norm()); if (d > tol) return -1.0; c += d; }
        if (t.heightM) { const double d = std::abs(*t.heightM - w.heightM); if (d > tol) return -1.0; c += d; }
        // The opening count breaks the tie between walls of equal length (opposite sides of a
        // rectangle); a miscount costs but does not disqualify, as an opening may have been missed.
        if (t.openings)
            c += 0.5 * std::abs(*t.openings - int(std::count_if(out.openings.begin(), out.openings.end(),
                                                                 [&](const Opening& o) { return o.wall == w.id; })));
        const Eigen::Vector2d mid = 0.5 * (w.start + w.end);
        return c + positionCost(t, Eigen::Vector3d(mid.x(), mid.y(), t.position ? t.position->z() : 0));
    });
    std::vector<bool> wallTagDone(wallTags.size(), false);
    std::map<std::string, const TagRecord*> tagOfWall;
    for (const Pair& pr : wallPairs) {
        const TagRecord& t = *wallTags[pr.tag];
        Wall& w = out.walls[pr.elem];
        w.tag = t.epc;
        w.taggedLengthM = t.lengthM;
        TagOutcome o{t.epc, "wall", w.id, "matched", ""};
        if (t.lengthM) append(o.change, fmt("length", (w.end - w.start).norm(), *t.lengthM));
        if (t.heightM) append(o.change, fmt("height", w.heightM, *t.heightM));
        out.tags.push_back(o);
        wallTagDone[pr.tag] = true;
        tagOfWall[w.id] = &t;
    }
    // Openings: kind (a mismatch costs, but the tag wins), width and height.
    auto openingPairs = assign(openingTags.size(), out.openings.size(), [&](std::size_t ti, std::size_t oi) {
        const TagRecord& t = *openingTags[ti];
        const Opening& o = out.openings[oi];
        double c = 0;
        const bool firmU = o.firmLeft && o.firmRight, firmZ = o.firmBottom && o.firmTop;
        if (t.widthM) {
            const double s = sizeCost(firmU ? o.widthM() : o.seenU1 - o.seenU0, o.widthM(), *t.widthM, tol);
            if (s < 0) return -1.0;
            c += s;
        }
        if (t.heightM) {
            const double s = sizeCost(firmZ ? o.heightM() : o.seenZ1 - o.seenZ0, o.heightM(), *t.heightM, tol);
            if (s < 0) return -1.0;
            c += s;
        }
        if (auto k = kindOf(t.kind); k && *k != o.kind) c += 0.5;
        return c + positionCost(t, o.centre);
    });
    std::vector<bool> openingTagDone(openingTags.size(), false);
    for (const Pair& pr : openingPairs) {
        const TagRecord& t = *openingTags[pr.tag];
        Opening& o = out.openings[pr.elem];
        TagOutcome r{t.epc, "opening", o.id, "matched", ""};
        if (t.widthM) {
            const double w = *t.widthM;
            append(r.change, fmt("width", o.widthM(), w));
            // Keep the firm edge where only one is; the centre where both or neither are.
            if (o.firmLeft && !o.firmRight) o.u1 = o.u0 + w;
            else if (o.firmRight && !o.firmLeft) o.u0 = o.u1 - w;
            else { const double m = 0.5 * (o.u0 + o.u1); o.u0 = m - 0.5 * w; o.u1 = m + 0.5 * w; }
        }
        if (auto k = kindOf(t.kind); k && *k != o.kind) {
            append(r.change, std::string("kind ") + std::string(toString(o.kind)) + " -> " + std::string(toString(*k)));
            o.kind = *k;
            if (o.kind == OpeningKind::Door) o.z0 = 0;
        }
        if (t.heightM) {
            const double h = *t.heightM;
            append(r.change, fmt("height", o.heightM(), h));
            if (o.kind == OpeningKind::Door || (o.firmBottom && !o.firmTop)) o.z1 = o.z0 + h;
            else if (o.firmTop && !o.firmBottom) o.z0 = o.z1 - h;
            else { const double m = 0.5 * (o.z0 + o.z1); o.z0 = m - 0.5 * h; o.z1 = m + 0.5 * h; }
        }
        o.tag = t.epc;
        placeOpening(o, out);
        out.tags.push_back(r);
        openingTagDone[pr.tag] = true;
    }
    // Columns: kind and width.
    auto columnPairs = assign(columnTags.size(), out.columns.size(), [&](std::size_t ti, std::size_t ci) {
        const TagRecord& t = *columnTags[ti];
        const Column& c = out.columns[ci];
        double cost = 0;
        if (t.widthM) { const double d = std::abs(*t.widthM - c.sizeM); if (d > tol) return -1.0; cost += d; }
        const bool cyl = t.kind == rfid::Kind::Cylinder;
        if (cyl != (c.kind == ColumnKind::Cylinder)) cost += 0.5;
        return cost + positionCost(t, Eigen::Vector3d(c.centre.x(), c.centre.y(), t.position ? t.position->z() : 0));
    });
    std::vector<bool> columnTagDone(columnTags.size(), false);
    for (const Pair& pr : columnPairs) {
        const TagRecord& t = *columnTags[pr.tag];
        Column& c = out.columns[pr.elem];
        TagOutcome r{t.epc, "column", c.id, "matched", ""};
        if (t.widthM) { append(r.change, fmt("size", c.sizeM, *t.widthM)); c.sizeM = *t.widthM; }
        const ColumnKind k = t.kind == rfid::Kind::Cylinder ? ColumnKind::Cylinder : ColumnKind::Square;
        if (k != c.kind) { append(r.change, std::string("kind ") + std::string(toString(c.kind)) + " -> " + std::string(toString(k))); c.kind = k; }
        c.tag = t.epc;
        out.tags.push_back(r);
        columnTagDone[pr.tag] = true;
    }
    // Floor and ceiling: one tag each, by element; the area is compared with the polygon's.
    double area = 0;
    for (std::size_t i = 0; i < out.polygon.size(); ++i) {
        const auto& a = out.polygon[i];
        const auto& b = out.polygon[(i + 1) % out.polygon.size()];
        area += 0.5 * (a.x() * b.y() - b.x() * a.y());
    }
    for (const TagRecord* t : planeTags) {
        const bool floor = t->element == Element::Floor;
        HorizontalPlane& plane = floor ? out.floor : out.ceiling;
        TagOutcome r{t->epc, floor ? "floor" : "ceiling", floor ? "FLOOR" : "CEILING", "matched", ""};
        if (!plane.tag.empty()) { r.matched.clear(); r.status = "unmatched"; r.change = "a second tag for the same plane"; }
        else if (t->areaM2 && std::abs(*t->areaM2 - area) > 0.05 * *t->areaM2) {
            r.matched.clear(); r.status = "unmatched";
            char buf[96]; std::snprintf(buf, sizeof buf, "area %.2f m2 measured, tag says %.2f m2", area, *t->areaM2);
            r.change = buf;
        } else {
            plane.tag = t->epc;
            if (t->areaM2) { char buf[96]; std::snprintf(buf, sizeof buf, "area %.2f m2 measured, tag %.2f m2", area, *t->areaM2); r.change = buf; }
        }
        out.tags.push_back(r);
    }
    auto unmatched = [&](const std::vector<const TagRecord*>& tags, const std::vector<bool>& done, const char* element) {
        for (std::size_t i = 0; i < tags.size(); ++i)
            if (!done[i]) out.tags.push_back({tags[i]->epc, element, "", "unmatched", "no detected element within tolerance"});
    };
    unmatched(wallTags, wallTagDone, "wall");
    unmatched(openingTags, openingTagDone, "opening");
    unmatched(columnTags, columnTagDone, "column");
    // The opening count a wall tag states, against what was found on that wall.
    // Not a structured binding: clang 14 (the fuzz build) cannot capture one in the lambda.
    for (const auto& entry : tagOfWall) {
        const auto& wallId = entry.first;
        const auto* t = entry.second;
        if (!t->openings) continue;
        const int found = int(std::count_if(out.openings.begin(), out.openings.end(), [&](const Opening& o) { return o.wall == wallId; }));
        if (found != *t->openings)
            out.tags.push_back({t->epc, "wall", wallId, "count-mismatch",
                                "tag says " + std::to_string(*t->openings) + " openings, " + std::to_string(found) + " found"});
    }
}

// Moldings: the kind must agree (a door or window tag names an architrave around that kind of
// opening, a wall tag a skirting or crown); the length is the run, and a skirting's run may go on
// unseen behind furniture at its ends, so the measured length is only known to lie in
// [lengthM - hiddenM, lengthM]. A matched tag sets the profile and depth it states.
void refineMoldingsWithTags(std::span<const TagRecord> allTags, const StructureParams& p, StructureResult& out) {
    const double tol = p.tagToleranceM;
    std::vector<const TagRecord*> tags;
    for (const TagRecord& t : allTags)
        if (t.element == Element::Molding) tags.push_back(&t);
    if (tags.empty()) return;
    auto openingKind = [&](const Molding& m) -> std::optional<OpeningKind> {
        for (const Opening& o : out.openings)
            if (o.id == m.opening) return o.kind;
        return std::nullopt;
    };
    // Where a molding's tag is stuck: mid-run, or on an architrave's head (docs/formats/tags-csv.md).
    auto tagSpotOf = [&](const Molding& m) {
        for (const Wall& w : out.walls)
            if (w.id == m.wall) {
                const Eigen::Vector2d xy = w.start + 0.5 * (m.u0 + m.u1) * (w.end - w.start).normalized();
                const double z = m.kind == MoldingKind::Architrave ? m.z1 - 0.5 * m.profileM : 0.5 * (m.z0 + m.z1);
                return Eigen::Vector3d(xy.x(), xy.y(), out.floor.z + z);
            }
        return Eigen::Vector3d::Zero().eval();
    };
    auto pairs = assign(tags.size(), out.moldings.size(), [&](std::size_t ti, std::size_t mi) {
        const TagRecord& t = *tags[ti];
        const Molding& m = out.moldings[mi];
        if (t.kind == rfid::Kind::WallMolding) {
            if (m.kind == MoldingKind::Architrave) return -1.0;
        } else {
            const auto k = openingKind(m);
            if (m.kind != MoldingKind::Architrave || !k || kindOf(t.kind) != *k) return -1.0;
        }
        double c = 0;
        if (t.lengthM) {
            const double s = sizeCost(m.lengthM - m.hiddenM, m.lengthM, *t.lengthM, tol);
            if (s < 0) return -1.0;
            c += s;
        }
        if (t.widthM) { const double d = std::abs(*t.widthM - m.profileM); if (d > tol) return -1.0; c += d; }
        if (t.depthM) { const double d = std::abs(*t.depthM - m.depthM); if (d > tol) return -1.0; c += d; }
        return c + positionCost(t, tagSpotOf(m));
    });
    std::vector<bool> done(tags.size(), false);
    for (const Pair& pr : pairs) {
        const TagRecord& t = *tags[pr.tag];
        Molding& m = out.moldings[pr.elem];
        TagOutcome r{t.epc, "molding", m.id, "matched", ""};
        if (t.lengthM) append(r.change, fmt("length", m.lengthM, *t.lengthM));
        if (t.widthM) {
            const double d = *t.widthM - m.profileM;
            append(r.change, fmt("profile", m.profileM, *t.widthM));
            switch (m.kind) {
            case MoldingKind::Skirting: m.z1 += d; break;
            case MoldingKind::Crown: m.z0 -= d; break;
            case MoldingKind::Architrave: {
                // The inner edge is the opening's; the outer edges move out by the difference.
                const bool door = openingKind(m) == OpeningKind::Door;
                m.u0 -= d; m.u1 += d; m.z1 += d;
                if (!door) m.z0 -= d;
                m.lengthM += door ? 2.0 * d : 4.0 * d; // the run on the centre line moves out by d / 2 a side
                break;
            }
            }
            m.profileM = *t.widthM;
        }
        if (t.depthM) { append(r.change, fmt("depth", m.depthM, *t.depthM)); m.depthM = *t.depthM; }
        m.tag = t.epc;
        out.tags.push_back(r);
        done[pr.tag] = true;
    }
    for (std::size_t i = 0; i < tags.size(); ++i)
        if (!done[i]) out.tags.push_back({tags[i]->epc, "molding", "", "unmatched", "no detected molding within tolerance"});
}

} // namespace scantag::structure::detail
