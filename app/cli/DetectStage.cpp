// The structure stage of `run` and `detect`, between registration and model.json.
#include "Commands.h"

#include "core/model/Corrections.h"
#include "core/model/Model.h"
#include "core/project/ProjectStore.h"
#include "core/structure/StructureDetector.h"
#include "core/structure/TopView.h"

#include <algorithm>
#include <cstdio>
#include <iostream>

namespace scantag::cli {

Result<ParameterSet> structureParameterSet(const std::vector<std::string>& params, const std::string& command) {
    ParameterSet set = structure::structureParameters();
    for (const auto& a : params)
        if (auto st = set.assign(a); !st)
            return makeError(ErrorCode::InvalidArgument, "scantag-cli " + command + ": --param structure." + a + ": " + st.error().message);
    return set;
}

Status runDetectStage(std::span<const Scan> scans, const std::vector<rfid::TagRecord>& tags, const ParameterSet& params,
                      const CorrectionsInput& corrections, const std::string& outDir, model::Model& model, const TaskContext& ctx,
                      const std::string& command) {
    auto res = structure::detectStructure(scans, params, tags, ctx);
    if (!res) return makeError(res.error().code, res.error().describe());
    model::StructureSection section = model::sectionOf(*res);
    // The corrections split and merge label images, so the walls carry them until the PNGs are written.
    for (std::size_t i = 0; i < section.walls.size(); ++i) section.walls[i].labels = res->walls[i].labels;
    model::Model corrected = model;
    corrected.structure = std::move(section);
    if (!corrections.list.empty())
        if (auto st = model::applyCorrections(corrected, corrections.list, corrections.file); !st) return st.error();
    model::StructureSection& s = *corrected.structure;
    const auto dir = std::filesystem::path(outDir) / "structure";
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec) return makeError(ErrorCode::IoError, "scantag-cli " + command + ": " + dir.string() + ": cannot create folder: " + ec.message());
    s.labelImages.clear();
    for (auto& w : s.walls) {
        if (w.labels.cells.empty()) continue;
        const auto png = dir / (w.id + "_labels.png");
        if (auto st = structure::writeLabelImagePng(png, w, s.openings); !st) return makeError(st.error().code, st.error().describe());
        s.labelImages[w.id] = "structure/" + png.filename().string();
        w.labels = {};
    }
    // The top view is of what detection saw; the corrections are in model.json.
    if (auto st = structure::writeTopViewPng(dir / "topview.png", *res); !st) return makeError(st.error().code, st.error().describe());
    model = std::move(corrected);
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
    if (!corrections.list.empty())
        std::cout << "corrections: " << corrections.list.size() << " applied from " << corrections.file << ": "
                  << model.structure->walls.size() << " walls, " << model.structure->openings.size() << " openings, "
                  << model.structure->moldings.size() << " moldings\n";
    return {};
}

namespace {

// The corrections a project stores (the GUI's undo steps, in id order). Records of types no
// operation has belong to parts this build does not know and are left out; a record of a known
// type that does not parse refuses the file, as a bad corrections.json entry does.
Result<std::vector<model::Correction>> readProjectCorrections(const std::string& file) {
    auto store = project::ProjectStore::open(file, project::Access::ReadOnly);
    if (!store) return store.error();
    auto records = (*store)->corrections();
    if (!records) return records.error();
    std::sort(records->begin(), records->end(), [](const auto& a, const auto& b) { return a.id < b.id; });
    std::vector<model::Correction> list;
    for (const auto& r : *records) {
        if (model::partOfType(r.type).empty()) continue;
        auto c = model::fromRecord(r.type, r.json);
        if (!c) return makeError(ErrorCode::MalformedFile, file + ": correction record " + std::to_string(r.id) + ": " + c.error().message);
        list.push_back(std::move(*c));
    }
    return list;
}

} // namespace

Result<CorrectionsInput> readCorrectionsInput(const std::optional<std::string>& file) {
    CorrectionsInput in;
    if (!file) return in;
    auto list = std::filesystem::path(*file).extension() == ".stproj" ? readProjectCorrections(*file) : model::readCorrectionsFile(*file);
    if (!list) return list.error();
    in.file = *file;
    in.list = std::move(*list);
    return in;
}

} // namespace scantag::cli
