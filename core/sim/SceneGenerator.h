#pragma once
// makeScene: a furnished room generated deterministically from SceneOptions::seed. The same options
// give a bit-identical SceneSpec on every run and thread count. Reentrant.
// Errors: InvalidArgument for options out of range, Degenerate when the random layout cannot be
// furnished or no target placement is visible from every scanner (try another seed).
#include "core/base/Result.h"
#include "core/sim/SceneSpec.h"

namespace scantag::sim {

Result<SceneSpec> makeScene(const SceneOptions& options);

// Parses "rect", "L" or "skew" (case-sensitive, as in the CLI).
Result<RoomLayout> parseLayout(const std::string& text);

} // namespace scantag::sim
