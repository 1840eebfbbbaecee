#pragma once
// The manual corrections an operator makes to a detected structure, as plain values, and how each
// one changes the structure. A correction names elements by their ids (W1, O2, ...), so a list of
// them replays onto the detected structure it was made on (StructureCollection keeps the detected
// structure and the list; the current structure is always their result). Qt-free, reentrant.
#include "core/base/Result.h"
#include "core/model/StructureSection.h"

#include <span>
#include <string>

namespace scantag::widgets {

struct StructureCorrection {
    enum class Kind { DeleteWall, DeleteOpening, MergeWalls, SplitWall, EditOpening, DeleteMolding };
    Kind kind = Kind::DeleteOpening;
    std::string element;             // the wall, opening or molding corrected (MergeWalls: the first wall)
    std::string other;               // MergeWalls: the second wall
    double splitAtM = 0;             // SplitWall: along the wall from its start
    double u0 = 0, u1 = 0, z0 = 0, z1 = 0; // EditOpening: the new rectangle (along the wall; above the floor)

    bool operator==(const StructureCorrection&) const = default;
};

// Every kind, for readers that look a kind up by its name.
inline constexpr StructureCorrection::Kind kCorrectionKinds[] = {
    StructureCorrection::Kind::DeleteWall, StructureCorrection::Kind::DeleteOpening, StructureCorrection::Kind::MergeWalls,
    StructureCorrection::Kind::SplitWall,  StructureCorrection::Kind::EditOpening,   StructureCorrection::Kind::DeleteMolding};

// "delete-wall", "delete-opening", "merge-walls", "split-wall", "edit-opening", "delete-molding".
std::string_view toString(StructureCorrection::Kind k);
// A readable name for undo history and logs, e.g. "Split wall W3 at 1.20 m".
std::string describe(const StructureCorrection& c);

// Applies one correction. Moldings follow their wall and opening: deleting either deletes them,
// a merge carries them over, a split cuts a run in two, an edited opening takes its architrave
// along at the same profile, and an edited door clears the skirting from its new frame. Errors
// (InvalidArgument, naming the element): an unknown id, a split point outside the wall or inside
// one of its openings, a rectangle outside its wall, merging a wall with itself. On error `s` is
// unchanged.
Status applyCorrection(model::StructureSection& s, const StructureCorrection& c);
// `detected` with every correction applied in order; stops at the first that fails.
Result<model::StructureSection> applyCorrections(model::StructureSection detected, std::span<const StructureCorrection> list);

// Lookups by id; null when absent.
const structure::Wall* findWall(const model::StructureSection& s, const std::string& id);
const structure::Opening* findOpening(const model::StructureSection& s, const std::string& id);
const structure::Molding* findMolding(const model::StructureSection& s, const std::string& id);

// Length of a wall's surface line.
double wallLengthM(const structure::Wall& w);

} // namespace scantag::widgets
