#include "Commands.h"

#include "plugins/sdk/PluginHost.h"
#include "core/model/Model.h"
#include "core/registration/PickRegistration.h"
#include "core/rfid/TagTableCsv.h"

#include <fstream>
#include <iostream>
#include <set>
#include <sstream>

namespace scantag::cli {

namespace {

std::string relativeTo(const std::filesystem::path& file, const std::filesystem::path& dir) {
    std::error_code ec;
    const auto absFile = std::filesystem::absolute(file, ec);
    const auto absDir = std::filesystem::absolute(dir, ec);
    auto rel = std::filesystem::relative(absFile, absDir, ec);
    if (ec || rel.empty()) return absFile.string();
    return rel.generic_string();
}

} // namespace

int runPipeline(const RunOptions& opt) {
    if (opt.project) {
        printError("scantag-cli run: " + *opt.project + ": project files (.stproj) are not supported by this version");
        return 1;
    }
    TaskContext ctx;
    ctx.log = [](LogLevel level, std::string_view msg) {
        if (level >= LogLevel::Warning) std::cerr << msg << '\n';
    };

    // Import.
    std::vector<Scan> scans;
    std::set<std::string> names;
    for (const auto& f : opt.scans) {
        auto read = plugins::applicationImporters().readFile(f, ctx);
        if (!read) { printError(read.error().describe()); return 1; }
        for (auto& s : read->scans) {
            if (!names.insert(s.name).second) {
                printError("scantag-cli run: " + f + ": scan name '" + s.name + "' is already used by another input");
                return 1;
            }
            scans.push_back(std::move(s));
        }
    }
    if (scans.empty()) { printError("scantag-cli run: the inputs hold no scans"); return 1; }

    model::Model model;
    for (const auto& s : scans)
        model.scans.push_back({s.name, relativeTo(s.sourceFile, opt.outDir), s.cloud.size(), s.worldFromScan});

    // Register (from picks, when given).
    if (opt.picks) {
        auto picks = registration::readPicksCsv(*opt.picks);
        if (!picks) { printError(picks.error().describe()); return 1; }
        std::vector<std::string> scanNames;
        for (const auto& s : scans) scanNames.push_back(s.name);
        auto reg = registration::registerFromPicks(scanNames, *picks, ctx);
        if (!reg) { printError(reg.error().describe()); return 1; }
        for (const auto& why : reg->unregisteredReasons) std::cerr << why << '\n';
        for (std::size_t i = 0; i < scans.size(); ++i)
            if (reg->worldFromScan[i]) model.scans[i].worldFromScan = *reg->worldFromScan[i];
        model::RegistrationSummary summary{reg->rmsM, {}};
        for (const auto& t : reg->targets) summary.targets.push_back({t.id, t.residualM, false});
        model.registration = summary;
    }

    std::vector<rfid::TagRecord> tags;
    if (opt.tags) {
        auto read = rfid::readTagTable(*opt.tags);
        if (!read) { printError(read.error().describe()); return 1; }
        tags = std::move(read).value();
        if (!opt.detect) std::cerr << "tags: " << tags.size() << " read from " << *opt.tags << "; none matched (no --detect)\n";
    }
    if (!opt.params.empty() && !opt.detect) { printError("scantag-cli run: --param needs --detect"); return 1; }
    if (opt.detect)
        if (int rc = runDetectStage(scans, tags, opt.params, opt.outDir, model, ctx); rc != 0) return rc;

    std::error_code ec;
    std::filesystem::create_directories(opt.outDir, ec);
    if (ec) { printError("scantag-cli run: " + opt.outDir + ": cannot create folder: " + ec.message()); return 1; }
    const auto out = std::filesystem::path(opt.outDir) / "model.json";
    if (auto st = model::writeModelFile(out, model); !st) { printError(st.error().describe()); return 1; }
    std::size_t points = 0;
    for (const auto& s : scans) points += s.cloud.size();
    std::cout << "wrote " << out.string() << ": " << scans.size() << " scans, " << points << " points";
    if (model.registration) std::cout << ", registration rms " << model.registration->rmsM * 1000 << " mm";
    std::cout << '\n';
    return 0;
}

} // namespace scantag::cli
