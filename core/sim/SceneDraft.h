#pragma once
// Internal to the generator: the scene under construction plus the bookkeeping the placement
// steps share (random source, occupied floor and wall space).
#include "core/sim/PlanGeometry.h"
#include "core/sim/SceneSpec.h"
#include "core/sim/SimRandom.h"

#include <utility>
#include <vector>

namespace scantag::sim::detail {

struct SceneDraft {
    explicit SceneDraft(const SceneOptions& o) : rng(o.seed) { spec.options = o; }

    SceneSpec spec;
    SceneRandom rng;
    std::vector<plan::Footprint> occupied;                          // floor space taken
    std::vector<std::vector<std::pair<double, double>>> wallBusy;   // per wall: taken [u0, u1]

    Eigen::Vector2d wallDir(std::size_t w) const { return (spec.walls[w].end - spec.walls[w].start).normalized(); }
    Eigen::Vector2d wallInward(std::size_t w) const {
        const Eigen::Vector2d e = wallDir(w);
        return {-e.y(), e.x()};
    }
    double wallLength(std::size_t w) const { return (spec.walls[w].end - spec.walls[w].start).norm(); }
    // A point on wall w's room-facing plane: u along the wall from its start, standoff into the room.
    Eigen::Vector3d onWall(std::size_t w, double u, double z, double standoffM = 0) const {
        const Eigen::Vector2d p = spec.walls[w].start + u * wallDir(w) + standoffM * wallInward(w);
        return {p.x(), p.y(), z};
    }
    bool wallFree(std::size_t w, double u0, double u1, double marginM) const {
        for (const auto& [a, b] : wallBusy[w])
            if (u0 < b + marginM && u1 > a - marginM) return false;
        return true;
    }
    bool floorFree(const plan::Footprint& f, double clearanceM) const {
        for (const auto& o : occupied)
            if (plan::overlaps(f, o, clearanceM)) return false;
        return true;
    }
};

// Walls, openings, floor, ceiling, corridor and outdoor scene.
void buildShell(SceneDraft& draft);
// Skirting, crown and architraves (options.moldings), after the shell so they can frame openings.
void addMoldings(SceneDraft& draft);
// Scanner set-ups, before the furniture so a crowded room still leaves them floor space.
Status placeScanners(SceneDraft& draft);
// Posters, curtain, furniture and clutter (skipped pieces when options.furnished is false).
Status furnish(SceneDraft& draft);
// Target spheres; the first four visible from every scanner.
Status placeTargets(SceneDraft& draft);
// One RFID tag per wall, floor, ceiling, opening and tagged furniture piece; fills the "tag" ids.
void assignTags(SceneDraft& draft);

} // namespace scantag::sim::detail
