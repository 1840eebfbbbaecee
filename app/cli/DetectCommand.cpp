// `scantag-cli detect`: structure detection alone, on scans that are already registered. The
// work is runDetectStage, the same code `run` uses.
#include "Commands.h"

#include "core/model/Model.h"
#include "core/registration/PosesFile.h"
#include "core/rfid/TagTableCsv.h"
#include "plugins/sdk/PluginHost.h"

#include <iostream>
#include <map>

namespace scantag::cli {

int runDetect(const DetectOptions& opt, const StageParams& params) {
    TaskContext ctx;
    // Detection notes (which top-view attempt closed the room, sides kept without points) are
    // what an operator checks on a real room: stdout, beside the summary line.
    ctx.log = [](LogLevel level, std::string_view msg) {
        if (level >= LogLevel::Warning) std::cerr << msg << '\n';
        else if (level == LogLevel::Info && msg.rfind("structure:", 0) == 0) std::cout << msg << '\n';
    };
    if (const auto other = params.without("structure"); !other.empty()) {
        printError("scantag-cli detect: --param " + other.front() + ": expected structure.NAME=VALUE");
        return 1;
    }
    // Parameters and corrections first: a typo in either must not cost an import and a detection.
    auto set = structureParameterSet(params.of("structure"), "detect");
    if (!set) { printError(set.error().message); return 1; }
    auto corrections = readCorrectionsInput(opt.corrections);
    if (!corrections) { printError(corrections.error().describe()); return 1; }
    auto scans = importScans(opt.scans, "detect", ctx);
    if (!scans) { printError(scans.error().describe()); return 1; }
    if (opt.poses) {
        auto poses = registration::readPosesJson(*opt.poses);
        if (!poses) { printError(poses.error().describe()); return 1; }
        std::map<std::string, const registration::PoseEntry*> byName;
        for (const auto& p : *poses) byName[p.name] = &p;
        for (auto& s : *scans) {
            auto it = byName.find(s.name);
            if (it == byName.end()) {
                printError("scantag-cli detect: " + *opt.poses + ": no pose for scan '" + s.name + "'");
                return 1;
            }
            if (!it->second->worldFromScan) {
                printError("scantag-cli detect: " + *opt.poses + ": scan '" + s.name + "' is not registered" +
                           (it->second->reason.empty() ? std::string() : ": " + it->second->reason));
                return 1;
            }
            s.worldFromScan = *it->second->worldFromScan;
        }
    }
    std::vector<rfid::TagRecord> tags;
    if (opt.tags) {
        auto read = rfid::readTagTable(*opt.tags);
        if (!read) { printError(read.error().describe()); return 1; }
        tags = std::move(*read);
    }
    const std::filesystem::path out(opt.out);
    const std::filesystem::path dir = out.has_parent_path() ? out.parent_path() : std::filesystem::path(".");
    model::Model model;
    for (const auto& s : *scans) model.scans.push_back({s.name, relativeTo(s.sourceFile, dir), s.cloud.size(), s.worldFromScan});
    if (auto st = runDetectStage(*scans, tags, *set, *corrections, dir.string(), model, ctx, "detect"); !st) {
        printError(st.error().message);
        return 1;
    }
    if (opt.tags) model.tags = model::TagTableRef{relativeTo(*opt.tags, dir), tags.size()};
    if (auto st = plugins::applicationExporters().write("model-json", {.model = &model}, out, ctx); !st) {
        printError(st.error().describe());
        return 1;
    }
    std::cout << "wrote " << out.string() << '\n';
    return 0;
}

} // namespace scantag::cli
