// `scantag-cli edit MODEL --apply corrections.json [--out MODEL2]`: an operator's corrections
// replayed onto a model.json, by the same core code the GUI's undo steps call.
#include "Commands.h"

#include "core/base/FileIO.h"
#include "core/model/Corrections.h"
#include "core/model/Model.h"

#include <nlohmann/json.hpp>

#include <fstream>
#include <iostream>

namespace scantag::cli {

namespace fs = std::filesystem;

namespace {

// A path model.json holds, relative to `from`'s folder, as it must read beside `to`.
std::string rebased(const fs::path& from, const fs::path& to, const std::string& file) {
    if (file.empty() || fs::path(file).is_absolute()) return file;
    const fs::path dir = to.has_parent_path() ? to.parent_path() : fs::path(".");
    return relativeTo(model::resolveModelPath(from, file), dir);
}

Status writeText(const fs::path& file, const std::string& text) {
    std::error_code ec;
    if (file.has_parent_path()) fs::create_directories(file.parent_path(), ec);
    if (ec) return makeError(ErrorCode::IoError, "scantag-cli edit: " + file.parent_path().string() + ": cannot create folder: " + ec.message());
    return writeWholeFile(file, text, "scantag-cli edit"); // atomic: FILE.partial, then a rename
}

} // namespace

int runEdit(const EditOptions& opt) {
    const fs::path in = model::modelFileFor(opt.model);
    auto read = model::readModelFile(opt.model);
    if (!read) { printError(read.error().describe()); return 1; }
    model::Model m = std::move(*read);
    // Writing back a model whose entries were skipped on reading would drop them for good.
    if (!m.problems.empty()) {
        printError("scantag-cli edit: " + in.string() + ": " + std::to_string(m.problems.size()) +
                   " entries could not be read, and rewriting the file would lose them (first: " + m.problems.front().message + ")");
        return 1;
    }
    auto input = readCorrectionsInput(opt.apply);
    if (!input) { printError(input.error().describe()); return 1; }
    const std::vector<model::Correction>* list = &input->list;
    if (!list->empty() && !m.structure) {
        printError("scantag-cli edit: " + in.string() + ": no structure section to correct (run `scantag-cli detect` first)");
        return 1;
    }
    const std::size_t walls0 = m.structure ? m.structure->walls.size() : 0, openings0 = m.structure ? m.structure->openings.size() : 0,
                      moldings0 = m.structure ? m.structure->moldings.size() : 0;
    const bool hadImages = m.structure && !m.structure->labelImages.empty();
    if (auto st = model::applyCorrections(m, *list, opt.apply); !st) { printError(st.error().describe()); return 1; }

    const fs::path out = opt.out ? fs::path(*opt.out) : in;
    for (auto& s : m.scans) s.file = rebased(in, out, s.file);
    if (m.tags) m.tags->file = rebased(in, out, m.tags->file);
    std::vector<std::string> noImage;
    if (m.structure) {
        for (auto& [wall, png] : m.structure->labelImages) png = rebased(in, out, png);
        if (hadImages)
            for (const auto& w : m.structure->walls)
                if (!m.structure->labelImages.count(w.id)) noImage.push_back(w.id);
    }
    // Keys this reader does not know (a newer stage's) are kept as they were.
    std::ifstream original(in, std::ios::binary);
    nlohmann::json doc = nlohmann::json::parse(original, nullptr, false);
    if (!doc.is_object()) doc = nlohmann::json::object();
    const nlohmann::json edited = nlohmann::json::parse(model::toJson(m));
    for (const auto& [key, value] : edited.items()) doc[key] = value;
    if (auto st = writeText(out, doc.dump(2) + "\n"); !st) { printError(st.error().describe()); return 1; }

    if (!noImage.empty()) {
        std::string ids;
        for (const auto& id : noImage) ids += (ids.empty() ? "" : ", ") + id;
        std::cerr << "edit: no label image for " << ids << " (edit does not redraw images; `detect --corrections` does)\n";
    }
    std::cout << "wrote " << out.string() << ": " << list->size() << " corrections from " << opt.apply;
    if (m.structure)
        std::cout << "; walls " << walls0 << " -> " << m.structure->walls.size() << ", openings " << openings0 << " -> "
                  << m.structure->openings.size() << ", moldings " << moldings0 << " -> " << m.structure->moldings.size();
    std::cout << '\n';
    return 0;
}

} // namespace scantag::cli
