#include "Commands.h"
#include "ProjectCommand.h"

#include "plugins/sdk/PluginHost.h"
#include "core/io/IoSupport.h"
#include "core/model/Model.h"
#include "core/registration/Registration.h"
#include "core/registration/RegistrationReport.h"
#include "core/rfid/TagTableCsv.h"

#include <fstream>
#include <iostream>
#include <set>
#include <sstream>

namespace scantag::cli {

std::string relativeTo(const std::filesystem::path& file, const std::filesystem::path& dir) {
    std::error_code ec;
    const auto absFile = std::filesystem::absolute(file, ec);
    const auto absDir = std::filesystem::absolute(dir, ec);
    auto rel = std::filesystem::relative(absFile, absDir, ec);
    if (ec || rel.empty()) return absFile.string();
    return rel.generic_string();
}

int runPipeline(const RunOptions& opt, const StageParams& params) {
    TaskContext ctx;
    ctx.log = [](LogLevel level, std::string_view msg) {
        if (level >= LogLevel::Warning) std::cerr << msg << '\n';
    };

    auto imported = importScans(opt.scans, "run", ctx);
    if (!imported) { printError(imported.error().describe()); return 1; }
    std::vector<Scan> scans = std::move(*imported);

    model::Model model;
    for (const auto& s : scans)
        model.scans.push_back({s.name, relativeTo(s.sourceFile, opt.outDir), s.cloud.size(), s.worldFromScan});

    // Register (from picks, when given).
    std::optional<std::vector<registration::Pick>> picksRead;
    std::optional<registration::RegistrationResult> solved;
    if (opt.picks) {
        auto picks = registration::readPicksCsv(*opt.picks);
        if (!picks) { printError(picks.error().describe()); return 1; }
        picksRead = std::move(*picks);
        auto reg = runRegistration(scans, *picksRead, opt.registration, params.without("structure"), ctx);
        if (!reg) { printError(reg.error().describe()); return 1; }
        for (std::size_t i = 0; i < scans.size(); ++i)
            if (reg->scans[i].registered) model.scans[i].worldFromScan = reg->scans[i].worldFromScan;
        model.registration = registration::toModelSummary(*reg);
        solved = std::move(*reg);
    }

    std::optional<std::vector<rfid::TagRecord>> tags;
    if (opt.tags) {
        auto read = rfid::readTagTable(*opt.tags);
        if (!read) { printError(read.error().describe()); return 1; }
        tags = std::move(*read);
        if (!opt.detect) std::cerr << "tags: " << tags->size() << " read from " << *opt.tags << "; none matched (no --detect)\n";
    }
    // One --param option for every stage: SET.NAME=VALUE; the "structure" set belongs to --detect.
    const std::vector<std::string> structureParams = params.of("structure");
    if (!structureParams.empty() && !opt.detect) { printError("scantag-cli run: --param structure.*: needs --detect"); return 1; }
    if (opt.detect)
        if (int rc = runDetectStage(scans, tags ? *tags : std::vector<rfid::TagRecord>{}, structureParams, opt.outDir, model, ctx); rc != 0) return rc;

    std::error_code ec;
    std::filesystem::create_directories(opt.outDir, ec);
    if (ec) { printError("scantag-cli run: " + opt.outDir + ": cannot create folder: " + ec.message()); return 1; }
    if (tags) {
        // The canonical text, written atomically: the input may be this very file (the sample does that).
        const auto tagFile = std::filesystem::path(opt.outDir) / "tags.csv";
        auto text = rfid::formatTagTable(*tags);
        if (!text) { printError(text.error().describe()); return 1; }
        auto file = io::detail::OutputFile::open(tagFile, "scantag-cli run");
        if (!file) { printError(file.error().describe()); return 1; }
        (*file)->buffer = std::move(*text);
        if (auto st = (*file)->commit(); !st) { printError(st.error().describe()); return 1; }
        model.tags = model::TagTableRef{"tags.csv", tags->size()};
    }
    const auto out = std::filesystem::path(opt.outDir) / "model.json";
    if (auto st = model::writeModelFile(out, model); !st) { printError(st.error().describe()); return 1; }
    std::size_t points = 0;
    for (const auto& s : scans) points += s.cloud.size();
    std::cout << "wrote " << out.string() << ": " << scans.size() << " scans, " << points << " points";
    if (model.registration) std::cout << ", registration rms " << model.registration->rmsM * 1000 << " mm";
    std::cout << '\n';
    if (opt.project)
        return saveRunToProject(*opt.project, scans, picksRead ? &*picksRead : nullptr, solved ? &*solved : nullptr,
                                tags ? &*tags : nullptr, ctx);
    return 0;
}

} // namespace scantag::cli
