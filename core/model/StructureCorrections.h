#pragma once
// The operator's corrections of a detected structure, one struct per operation. Each names the
// elements it corrects by id (W1, O2, M3, ...), so a list of them replays onto the structure it was
// made on. They are alternatives of model::Correction (core/model/Corrections.h), which says what
// every operation provides; their JSON form is in docs/formats/corrections.md. Reentrant.
#include "core/base/Result.h"
#include "core/model/StructureSection.h"

#include <nlohmann/json_fwd.hpp>

#include <string>
#include <string_view>

namespace scantag::model {

struct Model;

// Removes the wall, its openings and its moldings.
struct DeleteWall {
    static constexpr std::string_view kType = "delete-wall", kPart = "structure";
    std::string wall;
    std::string subject() const { return wall; }
    std::string describe() const;
    Status apply(Model& m) const;
    nlohmann::json toJson() const;
    static Result<DeleteWall> fromJson(const nlohmann::json& j);
    bool operator==(const DeleteWall&) const = default;
};

// Removes the opening and the architrave framing it.
struct DeleteOpening {
    static constexpr std::string_view kType = "delete-opening", kPart = "structure";
    std::string opening;
    std::string subject() const { return opening; }
    std::string describe() const;
    Status apply(Model& m) const;
    nlohmann::json toJson() const;
    static Result<DeleteOpening> fromJson(const nlohmann::json& j);
    bool operator==(const DeleteOpening&) const = default;
};

struct DeleteMolding {
    static constexpr std::string_view kType = "delete-molding", kPart = "structure";
    std::string molding;
    std::string subject() const { return molding; }
    std::string describe() const;
    Status apply(Model& m) const;
    nlohmann::json toJson() const;
    static Result<DeleteMolding> fromJson(const nlohmann::json& j);
    bool operator==(const DeleteMolding&) const = default;
};

// One wall "FIRST+SECOND" along the length-weighted line through both, oriented as the first;
// openings and moldings move onto it, label images are resampled onto it.
struct MergeWalls {
    static constexpr std::string_view kType = "merge-walls", kPart = "structure";
    std::string first, second;
    std::string subject() const { return first; }
    std::string describe() const;
    Status apply(Model& m) const;
    nlohmann::json toJson() const;
    static Result<MergeWalls> fromJson(const nlohmann::json& j);
    bool operator==(const MergeWalls&) const = default;
};

// Walls "W.1" (start to the point) and "W.2"; the point lies 5 cm inside the wall and outside its
// openings and architraves. The tag is dropped from both; a skirting or crown across the point is
// cut in two (cutRun), an architrave stays with its opening.
struct SplitWall {
    static constexpr std::string_view kType = "split-wall", kPart = "structure";
    std::string wall;
    double atM = 0; // along the wall from its start
    std::string subject() const { return wall; }
    std::string describe() const;
    Status apply(Model& m) const;
    nlohmann::json toJson() const;
    static Result<SplitWall> fromJson(const nlohmann::json& j);
    bool operator==(const SplitWall&) const = default;
};

// Sets an opening's rectangle (along the wall from its start; above the floor), which must fit
// its wall. The architrave follows at the same side widths, and a door's new frame clears the
// wall's skirting from it; every edge becomes firm (the operator measured it).
struct EditOpening {
    static constexpr std::string_view kType = "edit-opening", kPart = "structure";
    std::string opening;
    double u0M = 0, u1M = 0, z0M = 0, z1M = 0;
    std::string subject() const { return opening; }
    std::string describe() const;
    Status apply(Model& m) const;
    nlohmann::json toJson() const;
    static Result<EditOpening> fromJson(const nlohmann::json& j);
    bool operator==(const EditOpening&) const = default;
};

// Lookups by id; null when absent.
const structure::Wall* findWall(const StructureSection& s, const std::string& id);
const structure::Opening* findOpening(const StructureSection& s, const std::string& id);
const structure::Molding* findMolding(const StructureSection& s, const std::string& id);

// Length of a wall's surface line.
double wallLengthM(const structure::Wall& w);

} // namespace scantag::model
