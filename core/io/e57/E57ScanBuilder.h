#pragma once
// Private to the E57 reader: turns one data3D entry into a Scan.
// - Coordinates: cartesianX/Y/Z, else sphericalRange/Azimuth/Elevation (radians) converted with
//   x = r cos(el) cos(az), y = r cos(el) sin(az), z = r sin(el).
// - cartesianInvalidState (or sphericalInvalidState for spherical scans) != 0 drops the point:
//   1 (direction only) and 2 (no return) both carry no usable position. Non-finite positions too.
// - intensity is mapped to 0..1 with intensityLimits, else the field's declared range, else the
//   range of the values read; a degenerate range leaves the values clamped to 0..1.
// - colorRed/Green/Blue map to 0..255 with colorLimits, else the field's declared range, else as is.
// - nor:normalX/Y/Z (the E57 normals extension) become normals.
// - rowIndex/columnIndex give the grid: rows = rowIndex span, cols = columnIndex span, taken from
//   indexBounds when it contains every index read, else from the indices read. A cell claimed
//   twice (multiple returns) keeps its first point. A grid with far more cells than points
//   (> 64 per point + 2^20) is not built (ctx.warn); the points are kept.
// - The cloud origin is chosen from the first point (IoSupport's chooseOrigin); the pose is the
//   scan's E57 pose. Other fields are decoded past and ignored.
#include "core/base/Result.h"
#include "core/geometry/Scan.h"
#include "core/io/e57/E57PagedFile.h"
#include "core/io/e57/E57Schema.h"
#include "core/tasks/TaskContext.h"

namespace scantag::io::e57 {

Result<Scan> buildScan(PagedFile& file, const ScanDesc& desc, std::string scanName, const TaskContext& ctx);

} // namespace scantag::io::e57
