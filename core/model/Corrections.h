#pragma once
// Corrections: what an operator changed on the model, as a list of operations that core applies in
// order. The GUI pushes each as one undo step, the project stores them (its `corrections` table,
// docs/formats/project-structure.md), and `scantag-cli edit --apply` / `detect|run --corrections`
// replay a corrections.json (schema "scantag.corrections/1", docs/formats/corrections.md).
//
// Every operation is a struct that provides
//   static constexpr std::string_view kType;  // its name in JSON and in the project, e.g. "split-wall"
//   static constexpr std::string_view kPart;  // the model part it corrects: "structure", ...
//   std::string subject() const;              // the element it corrects, by id
//   std::string describe() const;             // for undo history and errors: "Split wall W3 at 1.20 m"
//   Status apply(Model&) const;               // checks, then applies; errors name the element and the problem
//   nlohmann::json toJson() const;            // its fields, without "op"
//   static Result<Op> fromJson(const nlohmann::json&); // the inverse; errors name the field
// (checked by the CorrectionOp concept in Corrections.cpp).
//
// Adding one (furniture review decisions "accept-object", "reject-object", "move-object",
// "refit-object"; per-point "label-points"): declare its struct beside its part
// (e.g. core/model/ObjectCorrections.h) with the members above, add it to the variant below,
// document it in docs/formats/corrections.md, and test apply, a refusal and the JSON round trip in
// tests/core/test_model_corrections.cpp. Parsing, dispatch, all-or-nothing and the project records
// follow from the variant. A part's GUI collection owns the project records of its kPart.
//
// All functions are reentrant; none keeps state.
#include "core/model/StructureCorrections.h"

#include <filesystem>
#include <span>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace scantag::model {

using Correction = std::variant<DeleteWall, DeleteOpening, DeleteMolding, MergeWalls, SplitWall, EditOpening>;

inline constexpr const char* kCorrectionsSchema = "scantag.corrections/1";

std::string_view typeOf(const Correction& c);      // kType
std::string_view partOf(const Correction& c);      // kPart
// kPart of the operation named `type`; empty for a name no operation has.
std::string_view partOfType(std::string_view type);
std::string subjectOf(const Correction& c);
std::string describe(const Correction& c);

// Applies one correction: all or nothing. On error (InvalidArgument: an unknown id, a split
// point outside its wall, a rectangle outside its wall, ...; the message names the element) `m`
// is unchanged.
Status applyCorrection(Model& m, const Correction& c);
// Applies the list in order: all or nothing. On error `m` is unchanged and the message names
// `source`, the operation's index in the list and the problem:
// "fix.json: corrections[2] (Split wall W3 at 9.00 m): split point 9.00 m lies outside wall W3 (0.05..4.95 m)".
Status applyCorrections(Model& m, std::span<const Correction> list, std::string_view source);
// Checks without changing `m` (what applyCorrection would say).
Status checkCorrection(const Model& m, const Correction& c);

// The project record form: the operation's fields as JSON text, without "op", and back.
// fromRecord errors (MalformedFile) name the type and the field.
std::string recordJson(const Correction& c);
Result<Correction> fromRecord(std::string_view type, std::string_view json);

// corrections.json text: {"schema": "scantag.corrections/1", "corrections": [{"op": ..., ...}]}.
std::string toCorrectionsJson(std::span<const Correction> list);
// Parses it whole: any bad entry refuses the file (MalformedFile, or UnsupportedFormat for another
// schema), naming `subject`, the entry's index and the problem.
Result<std::vector<Correction>> parseCorrectionsJson(std::string_view text, std::string_view subject);
// Reads and parses a corrections.json (NotFound, IoError, and parseCorrectionsJson's errors).
Result<std::vector<Correction>> readCorrectionsFile(const std::filesystem::path& file);

} // namespace scantag::model
