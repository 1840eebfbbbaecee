#include "Commands.h"
#include "ProjectCommand.h"

#include "plugins/sdk/PluginHost.h"
#include "core/model/Model.h"
#include "core/registration/Registration.h"
#include "core/registration/RegistrationReport.h"
#include "core/rfid/TagTableCsv.h"

#include <algorithm>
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

namespace {

// Which stages a run does, and which of them it must do (exit 1 when one of those does not run).
struct StagePlan {
    std::set<std::string> chosen, required;
    bool wants(const std::string& s) const { return chosen.count(s) > 0; }
};

Result<StagePlan> planStages(const RunOptions& opt) {
    StagePlan plan;
    for (const auto& s : opt.stages) {
        if (std::find(std::begin(kRunStages), std::end(kRunStages), s) == std::end(kRunStages)) {
            std::string all;
            for (const char* k : kRunStages) all += (all.empty() ? "" : ", ") + std::string(k);
            return makeError(ErrorCode::InvalidArgument, "scantag-cli run: --stages: unknown stage '" + s + "' (" + all + ")");
        }
        plan.chosen.insert(s);
        plan.required.insert(s);
    }
    if (opt.stages.empty())
        for (const char* k : kRunStages) plan.chosen.insert(k);
    // Every other stage reads the imported scans.
    plan.chosen.insert("import");
    if (opt.detect) {
        plan.chosen.insert("detect");
        plan.required.insert("detect");
    }
    return plan;
}

} // namespace

int runPipeline(const RunOptions& opt, const StageParams& params) {
    TaskContext ctx;
    ctx.log = [](LogLevel level, std::string_view msg) {
        if (level >= LogLevel::Warning) std::cerr << msg << '\n';
    };
    auto planned = planStages(opt);
    if (!planned) { printError(planned.error().message); return 1; }
    const StagePlan& plan = *planned;

    // Usage first, before any stage spends time: the structure set and the corrections belong to detect.
    const std::vector<std::string> structureParams = params.of("structure");
    if (!plan.wants("detect") && (!structureParams.empty() || opt.corrections)) {
        printError(std::string("scantag-cli run: ") + (opt.corrections ? "--corrections" : "--param structure.*") +
                   ": needs the detect stage (--stages has no detect)");
        return 1;
    }
    auto structureSet = structureParameterSet(structureParams, "run");
    if (!structureSet) { printError(structureSet.error().message); return 1; }
    auto corrections = readCorrectionsInput(opt.corrections);
    if (!corrections) { printError(corrections.error().describe()); return 1; }

    int rc = 0;
    // One line naming the stage and why it did not run; exit 1 when the run was asked for it.
    auto notRun = [&](const std::string& stage, const std::string& why, bool failed) {
        std::cerr << "run: " << stage << ": not run: " << why << '\n';
        if (failed || plan.required.count(stage)) rc = 1;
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
    std::vector<std::string> unregistered(scans.size()); // why scan i has no pose; empty: placed
    std::vector<ParameterSet> registrationSets; // what the registration was made with, for the project
    if (!plan.wants("register") && opt.picks) {
        std::cerr << "run: register: not run: not in --stages; " << *opt.picks << " is not used\n";
    } else if (plan.wants("register") && !opt.picks) {
        notRun("register", "no --picks given; each scan keeps its file's own pose", false);
    } else if (plan.wants("register")) {
        auto picks = registration::readPicksCsv(*opt.picks);
        auto reg = picks ? runRegistration(scans, *picks, opt.registration, params.without("structure"), ctx,
                                           &registrationSets)
                         : Result<registration::RegistrationResult>(picks.error());
        if (!reg) {
            notRun("register", reg.error().describe(), true);
            // The reference scan defines the world; the others have no pose.
            for (std::size_t i = 1; i < scans.size(); ++i) unregistered[i] = "registration did not run";
        } else {
            picksRead = std::move(*picks);
            for (std::size_t i = 0; i < scans.size(); ++i) {
                if (reg->scans[i].registered) model.scans[i].worldFromScan = reg->scans[i].worldFromScan;
                else unregistered[i] = reg->scans[i].reason.empty() ? "not registered" : reg->scans[i].reason;
            }
            model.registration = registration::toModelSummary(*reg);
            solved = std::move(*reg);
        }
    }

    std::optional<std::vector<rfid::TagRecord>> tags;
    if (opt.tags) {
        auto read = rfid::readTagTable(*opt.tags);
        if (!read) { printError(read.error().describe()); return 1; }
        tags = std::move(*read);
        if (!plan.wants("detect")) std::cerr << "tags: " << tags->size() << " read from " << *opt.tags << "; none matched (no detect stage)\n";
    }
    if (plan.wants("detect")) {
        // An unregistered scan would be merged at the identity pose, on top of the reference: left out.
        // Only then are the others copied into a vector of their own (each may hold millions of points).
        std::vector<Scan> placed;
        const bool leftOut = std::any_of(unregistered.begin(), unregistered.end(), [](const auto& why) { return !why.empty(); });
        for (std::size_t i = 0; i < scans.size(); ++i) {
            if (model.scans[i].worldFromScan) scans[i].worldFromScan = *model.scans[i].worldFromScan;
            if (!unregistered[i].empty()) std::cerr << "run: detect: scan '" << scans[i].name << "' left out: " << unregistered[i] << '\n';
            else if (leftOut) placed.push_back(scans[i]);
        }
        const std::span<const Scan> input = leftOut ? std::span<const Scan>(placed) : std::span<const Scan>(scans);
        const Status st = input.empty() ? Status(makeError(ErrorCode::InvalidArgument, "no registered scan"))
                                        : runDetectStage(input, tags ? *tags : std::vector<rfid::TagRecord>{}, *structureSet,
                                                         *corrections, opt.outDir, model, ctx, "run");
        if (!st) notRun("detect", st.error().message, true);
    }

    std::error_code ec;
    std::filesystem::create_directories(opt.outDir, ec);
    if (ec) { printError("scantag-cli run: " + opt.outDir + ": cannot create folder: " + ec.message()); return 1; }
    if (tags) {
        // The canonical text, written atomically: the input may be this very file (the sample does that).
        const auto tagFile = std::filesystem::path(opt.outDir) / "tags.csv";
        if (auto st = plugins::applicationExporters().write("tag-csv", {.tags = &*tags}, tagFile, ctx); !st) {
            printError(st.error().describe());
            return 1;
        }
        model.tags = model::TagTableRef{"tags.csv", tags->size()};
    }
    const auto out = std::filesystem::path(opt.outDir) / "model.json";
    if (auto st = plugins::applicationExporters().write("model-json", {.model = &model}, out, ctx); !st) {
        printError(st.error().describe());
        return 1;
    }
    std::size_t points = 0;
    for (const auto& s : scans) points += s.cloud.size();
    std::cout << "wrote " << out.string() << ": " << scans.size() << " scans, " << points << " points";
    if (model.registration) std::cout << ", registration rms " << model.registration->rmsM * 1000 << " mm";
    std::cout << '\n';
    if (opt.project)
        if (int saved = saveRunToProject(*opt.project, scans, picksRead ? &*picksRead : nullptr, solved ? &*solved : nullptr,
                                         tags ? &*tags : nullptr, ctx, registrationSets);
            saved != 0)
            return saved;
    return rc;
}

} // namespace scantag::cli
