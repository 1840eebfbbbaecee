#pragma once
// Registration report and exports (formats in docs/formats/registration-report.md):
//  - report.html: per-scan poses and sigmas, the residual table, rejected and flagged targets,
//    refused snaps, ICP statistics and warnings, and the top view;
//  - topview.png: the registered scans from above, one colour per scan, targets marked;
//  - picks.csv and residuals.csv: the picks (raw and snapped) and the per-observation residuals;
//  - poses.json (schema scantag.poses/1): what `scantag-cli register --out` writes.
// Files are written atomically (temporary name, then rename). OpenCV stays inside the .cpp.
#include "core/base/Result.h"
#include "core/geometry/Scan.h"
#include "core/model/Model.h"
#include "core/registration/Registration.h"
#include "core/tasks/TaskContext.h"

#include <filesystem>
#include <string>
#include <vector>

namespace scantag::registration {

std::string picksExportCsv(const std::vector<Scan>& scans, const RegistrationResult& result);
std::string residualsCsv(const std::vector<Scan>& scans, const RegistrationResult& result);
std::string posesJson(const RegistrationResult& result);

// Top view at `widthPx` (height follows the aspect), PNG bytes. Errors: Degenerate (nothing to draw).
Result<std::vector<unsigned char>> renderTopViewPng(const std::vector<Scan>& scans, const RegistrationResult& result,
                                                    int widthPx = 1200);

// Writes report.html, topview.png, picks.csv and residuals.csv into dir (created if missing).
// Errors: IoError naming the file; Cancelled.
Status writeRegistrationReport(const std::filesystem::path& dir, const std::vector<Scan>& scans,
                               const RegistrationResult& result, const TaskContext& ctx = {});
// The summary model.json keeps (docs/formats/model-json.md).
model::RegistrationSummary toModelSummary(const RegistrationResult& result);

// One file, atomically. Errors: IoError naming it.
Status writeTextFile(const std::filesystem::path& file, const std::string& text, const std::string& writer);

} // namespace scantag::registration
