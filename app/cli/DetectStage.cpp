// `run --detect`: the structure stage of the pipeline, between registration and model.json.
#include "Commands.h"

#include "core/model/Model.h"
#include "core/structure/StructureDetector.h"
#include "core/structure/TopView.h"

#include <cstdio>
#include <iostream>

namespace scantag::cli {

int runDetectStage(std::vector<Scan>& scans, const std::vector<rfid::TagRecord>& tags,
                   const std::vector<std::string>& params, const std::string& outDir, model::Model& model,
                   const TaskContext& ctx, const std::string& command) {
    ParameterSet set = structure::structureParameters();
    for (const auto& a : params)
        if (auto st = set.assign(a); !st) { printError("scantag-cli " + command + ": --param structure." + a + ": " + st.error().message); return 1; }
    for (std::size_t i = 0; i < scans.size(); ++i)
        if (model.scans[i].worldFromScan) scans[i].worldFromScan = *model.scans[i].worldFromScan;
    auto res = structure::detectStructure(scans, set, tags, ctx);
    if (!res) { printError(res.error().describe()); return 1; }
    model::StructureSection section = model::sectionOf(*res);
    const auto dir = std::filesystem::path(outDir) / "structure";
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec) { printError("scantag-cli " + command + ": " + dir.string() + ": cannot create folder: " + ec.message()); return 1; }
    for (const auto& w : res->walls) {
        const auto png = dir / (w.id + "_labels.png");
        if (auto st = structure::writeLabelImagePng(png, w, res->openings); !st) { printError(st.error().describe()); return 1; }
        section.labelImages[w.id] = "structure/" + png.filename().string();
    }
    if (auto st = structure::writeTopViewPng(dir / "topview.png", *res); !st) { printError(st.error().describe()); return 1; }
    model.structure = std::move(section);
    std::size_t matched = 0, unmatched = 0;
    for (const auto& t : res->tags) {
        matched += t.status == "matched";
        unmatched += t.status == "unmatched";
        if (t.status != "matched") std::cerr << "tag " << t.epc << " (" << t.element << "): " << t.status << ": " << t.change << '\n';
    }
    char line[256];
    std::snprintf(line, sizeof line,
                  "structure: floor %.3f m, ceiling %.3f m, %zu walls, %zu openings, %zu moldings, %zu columns; tags %zu matched, "
                  "%zu unmatched; %.2f s\n",
                  res->floor.z, res->ceiling.z, res->walls.size(), res->openings.size(), res->moldings.size(), res->columns.size(),
                  matched, unmatched, res->times.totalS());
    std::cout << line;
    return 0;
}

} // namespace scantag::cli
