// `run --project` (saving a pipeline run into a project) and `project info`.
#include "Commands.h"

#include "core/project/ProjectStore.h"
#include "core/project/SourceChecksum.h"

#include <nlohmann/json.hpp>

#include <iostream>

namespace scantag::cli {

int saveRunToProject(const std::string& file, const std::vector<Scan>& scans,
                     const std::vector<registration::Pick>* picks, const registration::RegistrationResult* reg,
                     const std::vector<rfid::TagRecord>* tags, const TaskContext& ctx,
                     const std::vector<ParameterSet>& registrationSets) {
    using namespace scantag::project;
    auto store = ProjectStore::openOrCreate(file);
    if (!store) { printError(store.error().describe()); return 1; }
    auto& s = **store;
    // One transaction: a failed or interrupted run leaves the project as it was.
    auto tx = s.begin();
    if (!tx) { printError(tx.error().describe()); return 1; }
    auto check = [](const Status& st) {
        if (!st) printError(st.error().describe());
        return bool(st);
    };
    std::map<std::string, std::string> checksums; // one read per source file, even with many scans in it
    for (std::size_t i = 0; i < scans.size(); ++i) {
        const auto& scan = scans[i];
        const std::string source = scan.sourceFile.string();
        if (!checksums.count(source)) {
            auto sum = checksumFile(scan.sourceFile, ctx);
            if (!sum) { printError(sum.error().describe()); return 1; }
            checksums[source] = *sum;
        }
        if (!check(s.saveScan(scan, checksums[source], ctx))) return 1;
    }
    if (picks && !check(s.replacePicks(*picks))) return 1;
    if (reg) {
        RegistrationRecord r;
        r.label = "scantag-cli run, " + std::to_string(scans.size()) + " scans";
        r.method = reg->adjusted ? "network" : "greedy";
        r.rmsM = reg->rmsM;
        for (const auto& t : reg->targets) r.targets.push_back({t.id, t.observations, t.rmsM});
        for (const auto& sc : reg->scans)
            r.poses.push_back({sc.name, sc.registered ? std::optional(sc.worldFromScan) : std::nullopt, sc.reason});
        if (auto id = s.addRegistration(r); !id) { printError(id.error().describe()); return 1; }
        for (const auto& set : registrationSets)
            if (!check(s.saveParameterSet(set))) return 1;
    }
    if (tags && !check(s.replaceTags(*tags))) return 1;
    if (!check(s.setMetadata("written_by", std::string("scantag-cli ") + SCANTAG_VERSION))) return 1;
    if (!check(tx->commit())) return 1;
    auto summary = s.summary();
    if (!summary) { printError(summary.error().describe()); return 1; }
    std::cout << "saved " << file << ": " << summary->scans << " scans, " << summary->points << " points\n";
    return 0;
}

int runProjectInfo(const std::string& file) {
    using namespace scantag::project;
    auto store = ProjectStore::open(file, Access::ReadOnly);
    if (!store) { printError(store.error().describe()); return 1; }
    auto s = (*store)->summary();
    if (!s) { printError(s.error().describe()); return 1; }
    auto scans = (*store)->scans();
    if (!scans) { printError(scans.error().describe()); return 1; }
    nlohmann::json j;
    j["file"] = file;
    j["schema_version"] = s->schemaVersion;
    j["scans"] = s->scans;
    j["points"] = s->points;
    j["point_bytes"] = s->pointBytes;
    j["picks"] = s->picks;
    j["targets"] = s->targets;
    j["registrations"] = s->registrations;
    j["tags"] = s->tags;
    j["elements"] = s->elementsByType;
    j["corrections"] = s->corrections;
    j["fitted_objects"] = s->objectsByType;
    j["review_decisions"] = s->reviewDecisions;
    j["parameter_sets"] = s->parameterSets;
    j["undo_checkpoints"] = s->undoCheckpoints;
    auto& list = j["scan_list"] = nlohmann::json::array();
    for (const auto& info : *scans)
        list.push_back({{"name", info.name},
                        {"points", info.pointCount},
                        {"fields", info.fields},
                        {"source", info.sourcePath},
                        {"source_checksum", info.sourceChecksum},
                        {"stored_bytes", info.storedBytes}});
    std::cout << j.dump() << '\n';
    return 0;
}

} // namespace scantag::cli
