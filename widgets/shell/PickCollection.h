#pragma once
// PickCollection: the session's registration state. Target picks (the snapped centre, the click it
// came from and the fit's figures, in the scan's local frame), the targets as the operator sees them
// (display names, exclusion), observations excluded one by one ("T3@scan_01", the form
// RegistrationOptions::exclude takes), the last solve and the history of solves.
//
// Edits are whole-state snapshots (State) set by the undo commands in
// widgets/panels/RegistrationCommands.h, so undo and redo are exact. Saved into the project's picks,
// targets and registrations tables (SessionPart); per-observation exclusions go into the metadata
// key kExcludedObservationsKey, the target kind of disc picks into kDiscPicksKey
// (docs/formats/project.md). The fit figures and the per-observation
// residuals of the last solve are not in the project file: after loading they show as unknown until
// the next solve. GUI thread only.
#include "core/registration/Registration.h"
#include "core/registration/TargetFit.h"
#include "widgets/shell/SessionPart.h"

#include <QObject>

#include <optional>
#include <set>
#include <string>
#include <vector>

namespace scantag::widgets {

enum class TargetKind { Sphere, Disc };

struct TargetPick {
    std::string target;                                 // target id, e.g. "T3"
    std::string scan;                                   // scan name
    TargetKind kind = TargetKind::Sphere;
    Eigen::Vector3d raw = Eigen::Vector3d::Zero();      // the clicked point, scan-local metres
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();   // the fitted centre, scan-local metres
    std::optional<registration::TargetFit> fit;         // absent when loaded from a project
};

// A solve as the panel keeps it: result indices refer to scanOrder (the reference first).
struct SolveRecord {
    registration::RegistrationResult result;
    std::vector<std::string> scanOrder;
};

class PickCollection : public QObject, public SessionPart {
    Q_OBJECT
public:
    static constexpr const char* kExcludedObservationsKey = "registration.excluded_observations";
    static constexpr const char* kDiscPicksKey = "registration.disc_picks"; // picks snapped as discs; others are spheres

    struct State {
        std::vector<TargetPick> picks;
        std::vector<project::Target> targets;    // one per target id that has picks, sorted by id
        std::set<std::string> excludedObservations; // "T3@scan_01"
        std::optional<SolveRecord> solve;
        std::vector<project::RegistrationRecord> records;
    };

    explicit PickCollection(QObject* parent = nullptr) : QObject(parent) {}

    const State& state() const { return state_; }
    const std::vector<TargetPick>& picks() const { return state_.picks; }
    const std::vector<project::Target>& targets() const { return state_.targets; }
    const std::optional<SolveRecord>& lastSolve() const { return state_.solve; }

    // Replaces the whole state (targets are completed and pruned to match the picks). Emits changed().
    void setState(State state);

    // Index of the pick of target in scan, or -1.
    int pickIndex(const std::string& target, const std::string& scan) const;
    const project::Target* target(const std::string& id) const;
    // The display name, or the id when it has none.
    std::string displayName(const std::string& id) const;
    // Target ids in name order: T1, T2, ..., T10 (numeric suffixes compare as numbers).
    std::vector<std::string> targetIds() const;
    // The next free automatic id: T<1 + the largest number used>.
    std::string nextTargetId() const;
    bool isExcluded(const std::string& target, const std::string& scan) const;

    // The picks as the core takes them (snapped centres as `local`).
    std::vector<registration::Pick> corePicks() const;
    // RegistrationOptions::exclude: excluded targets and excluded observations.
    std::set<std::string> exclusions() const;

    void saveTo(project::ProjectContent& content) const override;
    void loadFrom(const project::ProjectContent& content) override;

signals:
    void changed();

private:
    State state_;
};

// "T3@scan_01", the observation key of RegistrationOptions::exclude.
std::string observationKey(const std::string& target, const std::string& scan);
// Orders ids like T2 before T10.
bool targetIdLess(const std::string& a, const std::string& b);

} // namespace scantag::widgets
