// Scanner set-ups and fiducial spheres. Targets are placed after everything else so their line of
// sight can be checked against the finished room: the first four must be seen by every scanner.
#include "core/sim/RayCaster.h"
#include "core/sim/SceneDraft.h"

#include <cmath>
#include <numbers>
#include <string>

namespace scantag::sim::detail {

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kTargetRadiusM = kSphereTargetRadiusM; // the fit and proposals assume it

bool placeScannerSetups(SceneDraft& d) {
    Eigen::AlignedBox2d box;
    for (const auto& v : d.spec.roomPolygon) box.extend(v);
    const int count = d.spec.options.scannerCount;
    // Relax the spacing if a small, crowded room cannot take the preferred one.
    // Tripods stand in the open, clear of the wall strip where wardrobes and sofas go; relax the
    // spacing and then the clearance if a small room cannot take the preferred ones.
    const double tries[][2] = {{0.9, 2.0}, {0.9, 1.5}, {0.9, 1.0}, {0.5, 1.0}};
    for (const auto& [wallClearance, spacing] : tries) {
        std::vector<Eigen::Vector2d> chosen;
        for (int attempt = 0; attempt < 400 && int(chosen.size()) < count; ++attempt) {
            plan::Footprint f;
            f.centre = Eigen::Vector2d(d.rng.uniform(box.min().x(), box.max().x()), d.rng.uniform(box.min().y(), box.max().y()));
            f.width = f.depth = 0.5;
            if (!plan::fitsInside(d.spec.roomPolygon, f, wallClearance) || !d.floorFree(f, 0.3)) continue;
            bool spaced = true;
            for (const auto& c : chosen) spaced = spaced && (c - f.centre).norm() >= spacing;
            if (spaced) chosen.push_back(f.centre);
        }
        if (int(chosen.size()) < count) continue;
        for (int k = 0; k < count; ++k) {
            ScannerSpec s;
            s.name = "scan_" + std::string(k < 10 ? "0" : "") + std::to_string(k);
            s.yawDeg = std::round(d.rng.uniform(0, 360) * 1e6) / 1e6;
            const double heightM = d.rng.uniform(1.4, 1.7);
            s.worldFromScan = Eigen::Isometry3d::Identity();
            s.worldFromScan.translate(Eigen::Vector3d(chosen[k].x(), chosen[k].y(), heightM));
            s.worldFromScan.rotate(Eigen::AngleAxisd(s.yawDeg * kPi / 180.0, Eigen::Vector3d::UnitZ()));
            d.spec.scanners.push_back(s);
            plan::Footprint tripod;
            tripod.centre = chosen[k];
            tripod.width = tripod.depth = 0.4; // the tripod's legs; furniture adds its own clearance
            d.occupied.push_back(tripod);
        }
        return true;
    }
    return false;
}

double distanceToLine(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
    const Eigen::Vector3d u = (b - a).normalized();
    return ((p - a) - (p - a).dot(u) * u).norm();
}

// One candidate target with its mount; the caller accepts or rejects it.
std::vector<Primitive> candidate(SceneDraft& d, const std::string& id, double zLo, double zHi, TargetSpec& t) {
    const Material sphereM{0.9, {250, 250, 250}, false}, mountM{0.3, {60, 60, 60}, false};
    std::vector<Primitive> parts;
    t.id = id;
    t.radiusM = kTargetRadiusM;
    const double z = d.rng.uniform(zLo, zHi);
    // High targets go on walls; lower ones on walls or on stands in the room.
    if (z > 1.9 || d.rng.chance(0.55)) {
        const std::size_t wi = std::size_t(d.rng.integer(0, int(d.spec.walls.size()) - 1));
        const double len = d.wallLength(wi);
        const double u = d.rng.uniform(0.3, len - 0.3);
        if (!d.wallFree(wi, u - 0.12, u + 0.12, 0.05)) return {};
        t.mount = "wall";
        t.centre = d.onWall(wi, u, z, kTargetRadiusM + 0.01);
        const Eigen::Vector2d e = d.wallDir(wi);
        parts.push_back(makeBox(d.onWall(wi, u, z, 0.005), {0.04, 0.01, 0.04}, std::atan2(e.y(), e.x()), mountM,
                                SurfaceRole::TargetMount, id));
    } else {
        Eigen::AlignedBox2d box;
        for (const auto& v : d.spec.roomPolygon) box.extend(v);
        plan::Footprint f;
        f.centre = Eigen::Vector2d(d.rng.uniform(box.min().x(), box.max().x()), d.rng.uniform(box.min().y(), box.max().y()));
        f.width = f.depth = 0.2;
        if (!plan::fitsInside(d.spec.roomPolygon, f, 0.4) || !d.floorFree(f, 0.25)) return {};
        t.mount = "stand";
        t.centre = Eigen::Vector3d(f.centre.x(), f.centre.y(), z);
        parts.push_back(makeCylinder(f.centre, 0.0, z - kTargetRadiusM, 0.015, mountM, SurfaceRole::TargetMount, id));
    }
    parts.insert(parts.begin(), makeSphere(t.centre, kTargetRadiusM, sphereM, SurfaceRole::Target, id));
    return parts;
}

} // namespace

Status placeScanners(SceneDraft& d) {
    if (placeScannerSetups(d)) return {};
    return makeError(ErrorCode::Degenerate, "scene generator: seed " + std::to_string(d.spec.options.seed) +
                                                ": no room for " + std::to_string(d.spec.options.scannerCount) +
                                                " scanner set-ups");
}

Status placeTargets(SceneDraft& d) {
    const std::string subject = "scene generator: seed " + std::to_string(d.spec.options.seed);
    const double zTop = std::min(2.6, d.spec.ceilingZ - 0.3);
    // Height bands so the set spans low, middle and high: non-coplanar targets make registration
    // from picks well conditioned.
    const double bands[3][2] = {{0.6, 1.1}, {1.1, 1.7}, {1.9, zTop}};
    for (int i = 0; i < d.spec.options.targetCount; ++i) {
        const bool mustBeSeen = i < 4;
        const std::string id = "T" + std::to_string(i + 1);
        bool placed = false;
        for (int attempt = 0; attempt < 600 && !placed; ++attempt) {
            TargetSpec t;
            const double* band = mustBeSeen ? bands[i % 3] : bands[0];
            std::vector<Primitive> parts = candidate(d, id, band[0], band[1], t);
            if (parts.empty()) continue;
            const auto& ts = d.spec.targets;
            if (ts.size() >= 2 && distanceToLine(t.centre, ts[0].centre, ts[1].centre) < 1.0) continue;
            bool ok = true;
            for (const auto& other : ts) ok = ok && (other.centre - t.centre).norm() > 0.6;
            const RayCaster caster(d.spec.primitives);
            for (const auto& s : d.spec.scanners) {
                const Eigen::Vector3d origin = s.worldFromScan.translation();
                const double dist = (t.centre - origin).norm();
                ok = ok && dist > 1.0;
                if (mustBeSeen) ok = ok && dist < 12.0 && caster.segmentClear(origin, t.centre, id);
                if (!ok) break;
            }
            // A new target must not hide an earlier one from any scanner.
            if (ok && mustBeSeen) {
                std::vector<Primitive> withNew = d.spec.primitives;
                withNew.insert(withNew.end(), parts.begin(), parts.end());
                const RayCaster after(withNew);
                for (const auto& s : d.spec.scanners)
                    for (std::size_t k = 0; k < std::min<std::size_t>(4, ts.size()); ++k)
                        ok = ok && after.segmentClear(s.worldFromScan.translation(), ts[k].centre, ts[k].id);
            }
            if (!ok) continue;
            for (auto& p : parts) d.spec.primitives.push_back(std::move(p));
            d.spec.targets.push_back(t);
            if (t.mount == "stand") {
                plan::Footprint f;
                f.centre = t.centre.head<2>();
                f.width = f.depth = 0.2;
                d.occupied.push_back(f);
            }
            placed = true;
        }
        if (!placed && mustBeSeen)
            return makeError(ErrorCode::Degenerate, subject + ": no place for target " + id + " visible from every scanner");
    }
    return {};
}

} // namespace scantag::sim::detail
