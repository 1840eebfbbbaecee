#pragma once
// A plan view of a structure result, for people checking a detection (the CLI writes it as
// structure/topview.png): the merged cloud between floor and ceiling coloured by what explained
// each point (wall blue, column magenta, free/furniture green, outside the room orange, floor
// grey), the room polygon in black with wall ids, openings as thick red (door), cyan (window) or
// yellow (hole) bars along their wall, columns outlined. North (+y) is up; a 1 m scale bar.
// Errors: InvalidArgument (no polygon), IoError naming the file.
#include "core/base/Result.h"
#include "core/structure/StructureTypes.h"

#include <filesystem>

namespace scantag::structure {

Status writeTopViewPng(const std::filesystem::path& file, const StructureResult& result, int widthPx = 1400);

} // namespace scantag::structure
