#pragma once
// Level of detail for interactive drawing: which points to draw while the camera moves, so a frame
// stays cheap however large the scene. Pure functions; deterministic for a given seed, so two runs
// (and a test) draw the same subset.
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace scantag::view {

// A stratified subset of [0, pointCount) with min(budget, pointCount) indices, sorted ascending:
// the range is cut into `budget` equal strata and one index is drawn at random from each. Scanners
// store points in sweep order, so strata are spatially compact and the subset covers the whole
// scan evenly, without the moiré a fixed stride gives on a regular scan grid.
// budget >= pointCount returns every index. Indices are 32-bit: one cloud holds < 2^32 points.
std::vector<std::uint32_t> stratifiedSubset(std::size_t pointCount, std::size_t budget, std::uint64_t seed);

// Splits a total budget over clouds in proportion to their sizes (largest remainder, so the shares
// add up exactly to min(budget, sum of sizes)); no share exceeds its cloud's size.
std::vector<std::size_t> splitBudget(std::span<const std::size_t> cloudSizes, std::size_t budget);

} // namespace scantag::view
