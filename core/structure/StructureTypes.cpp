#include "core/structure/StructureTypes.h"

namespace scantag::structure {

std::size_t LabelImage::count(CellLabel l) const {
    std::size_t n = 0;
    for (CellLabel c : cells) n += c == l;
    return n;
}

std::string_view toString(OpeningKind k) {
    switch (k) {
    case OpeningKind::Door: return "door";
    case OpeningKind::Window: return "window";
    case OpeningKind::Hole: return "hole";
    }
    return "?";
}

void placeOpening(Opening& o, const Wall& w, double floorZ) {
    const Eigen::Vector2d p = w.start + (w.end - w.start).normalized() * (0.5 * (o.u0 + o.u1));
    o.centre = Eigen::Vector3d(p.x(), p.y(), floorZ + 0.5 * (o.z0 + o.z1));
}

void placeOpening(Opening& o, const StructureResult& r) {
    for (const Wall& w : r.walls)
        if (w.id == o.wall) placeOpening(o, w, r.floor.z);
}

std::string_view toString(MoldingKind k) {
    switch (k) {
    case MoldingKind::Skirting: return "skirting";
    case MoldingKind::Crown: return "crown";
    case MoldingKind::Architrave: return "architrave";
    }
    return "?";
}

std::optional<MoldingKind> parseMoldingKind(std::string_view name) {
    for (MoldingKind k : {MoldingKind::Skirting, MoldingKind::Crown, MoldingKind::Architrave})
        if (toString(k) == name) return k;
    return std::nullopt;
}

std::string_view toString(ColumnKind k) { return k == ColumnKind::Cylinder ? "cylinder" : "square"; }

} // namespace scantag::structure
