// `scantag-cli register` and the registration stage of `run`: the flags both share, turned into
// RegistrationOptions through the parameter sets, and the run itself (core/registration).
#include "Commands.h"

#include "core/registration/RegistrationReport.h"
#include "core/registration/SphereProposals.h"
#include "plugins/sdk/PluginHost.h"

#include <CLI/CLI.hpp>

#include <iostream>
#include <locale>
#include <set>
#include <sstream>

namespace scantag::cli {

namespace {
std::string metres(double v) {
    std::ostringstream os;
    os.imbue(std::locale::classic());
    os << v;
    return os.str();
}

ParameterSet* findSet(std::vector<ParameterSet>& sets, const std::string& name) {
    for (auto& s : sets)
        if (s.name() == name) return &s;
    return nullptr;
}

// The registration sets with the command line's values: --target-radius, then every --param.
// With `proposals`, also sphere_proposals (register --propose).
Result<std::vector<ParameterSet>> registrationParameterSets(const RegistrationFlags& f, const std::vector<std::string>& params,
                                                            bool proposals) {
    std::vector<ParameterSet> sets{registration::targetFitParameters(), registration::adjustParameters(),
                                   registration::qaParameters(), registration::icpParameters()};
    if (proposals) sets.push_back(registration::proposalParameters());
    if (f.targetRadiusM)
        if (auto st = findSet(sets, "target_fit")->set("target_radius_m", *f.targetRadiusM); !st) return st.error();
    for (const auto& a : params) {
        const auto dot = a.find('.');
        ParameterSet* set = dot == std::string::npos ? nullptr : findSet(sets, a.substr(0, dot));
        if (!set) {
            std::string names;
            for (const auto& s : sets) names += (names.empty() ? "" : ", ") + s.name();
            return makeError(ErrorCode::InvalidArgument,
                             "scantag-cli: --param " + a + ": expected SET.NAME=VALUE with SET one of " + names);
        }
        if (auto st = set->assign(a.substr(dot + 1)); !st) return st.error();
    }
    return sets;
}

Result<registration::RegistrationOptions> registrationOptions(const RegistrationFlags& f, std::vector<ParameterSet>& sets) {
    registration::RegistrationOptions o;
    o.snap = !f.noSnap;
    const ParameterSet& fit = *findSet(sets, "target_fit");
    o.sphere = registration::sphereFitOptionsFrom(fit);
    o.disc = registration::discFitOptionsFrom(fit);
    o.checker = registration::checkerFitOptionsFrom(fit);
    const auto kind = registration::targetKindFromName(f.targetKind);
    if (!kind) return makeError(ErrorCode::InvalidArgument, "scantag-cli: --target " + f.targetKind + ": expected sphere, disc or checkerboard");
    o.targetKind = *kind;
    o.adjust = !f.noAdjust;
    o.adjustment = registration::adjustOptionsFrom(*findSet(sets, "network_adjustment"));
    o.qa = registration::qaOptionsFrom(*findSet(sets, "target_qa"));
    o.excludeFlagged = f.excludeFlagged;
    o.exclude = std::set<std::string>(f.exclude.begin(), f.exclude.end());
    o.icp = f.icp;
    o.icpOptions = registration::icpOptionsFrom(*findSet(sets, "icp"));
    return o;
}
} // namespace

void addRegistrationFlags(CLI::App& cmd, RegistrationFlags& f) {
    cmd.add_flag("--icp", f.icp, "Refine every scan by point-to-plane ICP after the target solution");
    cmd.add_option("--target-radius", f.targetRadiusM,
                   "Sphere target radius in metres (default " + metres(kSphereTargetRadiusM) + "); proposals use it too")
        ->check(CLI::Range(0.005, 1.0));
    cmd.add_option("--target", f.targetKind, "Target kind the picks snap to: sphere (default), disc or checkerboard")
        ->check(CLI::IsMember({"sphere", "disc", "checkerboard"}));
    cmd.add_flag("--no-snap", f.noSnap, "Use the picked points as centres (no target fit)");
    cmd.add_flag("--no-adjust", f.noAdjust, "Greedy pairwise chaining only (no network adjustment)");
    cmd.add_option("--exclude", f.exclude, "Leave a target out: T3 (every scan) or T3@scan_01 (one observation)");
    cmd.add_flag("--exclude-flagged", f.excludeFlagged, "Leave out the observations flagged by leave-one-out and solve again");
    cmd.add_option("--report", f.reportDir, "Write report.html, topview.png, picks.csv, residuals.csv here");
}

Result<registration::RegistrationResult> runRegistration(const std::vector<Scan>& scans,
                                                         const std::vector<registration::Pick>& picks,
                                                         const RegistrationFlags& f, const std::vector<std::string>& params,
                                                         const TaskContext& ctx, std::vector<ParameterSet>* used) {
    auto sets = registrationParameterSets(f, params, false);
    if (!sets) return sets.error();
    auto opt = registrationOptions(f, *sets);
    if (!opt) return opt.error();
    auto res = registration::registerScans(scans, picks, *opt, ctx);
    if (!res) return res.error();
    for (const auto& w : res->warnings) std::cerr << w << '\n';
    for (const auto& s : res->scans)
        if (!s.registered && !s.reason.empty()) std::cerr << s.reason << '\n';
    if (f.reportDir)
        if (auto st = plugins::applicationExporters().write("registration-report", {.scans = &scans, .registration = &*res},
                                                            *f.reportDir, ctx);
            !st)
            return st.error();
    if (used) *used = std::move(*sets);
    return res;
}

Result<std::vector<Scan>> importScans(const std::vector<std::string>& files, const std::string& command, const TaskContext& ctx) {
    std::vector<Scan> scans;
    std::set<std::string> names;
    for (const auto& f : files) {
        auto read = plugins::applicationImporters().readFile(f, ctx);
        if (!read) return read.error();
        for (auto& s : read->scans) {
            if (!names.insert(s.name).second)
                return makeError(ErrorCode::InvalidArgument,
                                 "scantag-cli " + command + ": " + f + ": scan name '" + s.name + "' is already used by another input");
            scans.push_back(std::move(s));
        }
    }
    if (scans.empty()) return makeError(ErrorCode::InvalidArgument, "scantag-cli " + command + ": the inputs hold no scans");
    return scans;
}

int runRegister(const RegisterOptions& opt, const StageParams& params) {
    TaskContext ctx;
    ctx.log = [](LogLevel level, std::string_view msg) {
        if (level >= LogLevel::Warning) std::cerr << msg << '\n';
    };
    auto scans = importScans(opt.scans, "register", ctx);
    if (!scans) { printError(scans.error().describe()); return 1; }
    if (opt.propose) {
        // Candidates only: printed for the operator, never used as picks. The sphere radius is the
        // fits' (target_fit.target_radius_m, --target-radius): a candidate is confirmed by that fit.
        auto sets = registrationParameterSets(opt.flags, params.assignments, true);
        if (!sets) { printError(sets.error().describe()); return 1; }
        const auto options = registration::proposalOptionsFrom(*findSet(*sets, "sphere_proposals"), *findSet(*sets, "target_fit"));
        for (const auto& s : *scans) {
            auto props = registration::proposeSphereTargets(s, options, ctx);
            if (!props) { printError(props.error().describe()); return 1; }
            for (const auto& p : *props)
                std::cout << "proposal," << s.name << ',' << p.centre.x() << ',' << p.centre.y() << ',' << p.centre.z() << ','
                          << p.score << ',' << p.support << '\n';
        }
        if (!opt.picks) return 0;
    }
    if (!opt.picks) { printError("scantag-cli register: --picks is required unless --propose is given"); return 1; }
    auto picks = registration::readPicksCsv(*opt.picks);
    if (!picks) { printError(picks.error().describe()); return 1; }
    auto res = runRegistration(*scans, *picks, opt.flags, params.assignments, ctx);
    if (!res) { printError(res.error().describe()); return 1; }
    if (opt.out)
        if (auto st = plugins::applicationExporters().write("registration-poses", {.registration = &*res}, *opt.out, ctx); !st) {
            printError(st.error().describe());
            return 1;
        }
    std::size_t registered = 0;
    for (const auto& s : res->scans) registered += s.registered;
    std::cout << "registered " << registered << " of " << res->scans.size() << " scans, target rms " << res->rmsM * 1000
              << " mm" << (res->adjusted ? " (network adjustment)" : " (greedy)") << '\n';
    if (registered < res->scans.size()) {
        for (const auto& s : res->scans)
            if (!s.registered) {
                printError("scantag-cli register: " + s.name + " not registered: " + s.reason);
                break;
            }
        return 1;
    }
    return 0;
}

} // namespace scantag::cli
