#include "core/model/Model.h"

#include "core/base/FileIO.h"
#include "core/geometry/Scan.h"
#include "core/model/StructureJson.h"

#include <nlohmann/json.hpp>

#include <fstream>
#include <sstream>
#include <system_error>

namespace scantag::model {

namespace fs = std::filesystem;
using nlohmann::json;

std::string toJson(const Model& model) {
    json scans = json::array();
    for (const auto& s : model.scans) {
        json entry = {{"name", s.name}, {"file", s.file}};
        if (s.points) entry["points"] = *s.points;
        const auto m = toRowMajor(s.worldFromScan.value_or(Eigen::Isometry3d::Identity()));
        entry["world_from_scan"] = std::vector<double>(m.begin(), m.end());
        scans.push_back(std::move(entry));
    }
    json j = {{"schema", kModelSchema}, {"units", "m"}, {"scans", scans}};
    if (model.registration) {
        json targets = json::array();
        for (const auto& t : model.registration->targets)
            targets.push_back({{"id", t.id}, {"residual_m", t.residualM}, {"rejected", t.rejected}});
        j["registration"] = {{"rms_m", model.registration->rmsM}, {"targets", targets}};
        if (!model.registration->method.empty()) j["registration"]["method"] = model.registration->method;
        if (!model.registration->scans.empty()) {
            json per = json::array();
            for (const auto& s : model.registration->scans) {
                json e = {{"name", s.name}, {"registered", s.registered}};
                if (s.sigmaTranslationM) e["sigma_translation_m"] = *s.sigmaTranslationM;
                if (s.sigmaRotationDeg) e["sigma_rotation_deg"] = *s.sigmaRotationDeg;
                if (s.icp)
                    e["icp"] = {{"fitness", s.icp->fitness}, {"inlier_rmse_m", s.icp->inlierRmseM}, {"shift_m", s.icp->shiftM},
                                {"rotation_deg", s.icp->rotationDeg}, {"iterations", s.icp->iterations}};
                if (!s.note.empty()) e["note"] = s.note;
                per.push_back(std::move(e));
            }
            j["registration"]["scans"] = per;
        }
    }
    if (model.tags) {
        json tags = {{"file", model.tags->file}};
        if (model.tags->count) tags["count"] = *model.tags->count;
        j["tags"] = tags;
    }
    if (model.structure) j["structure"] = detail::structureToJson(*model.structure);
    return j.dump(1) + "\n";
}

namespace {

Result<ScanEntry> readScanEntry(const json& j, const std::string& where) {
    auto bad = [&](const std::string& what) { return makeError(ErrorCode::MalformedFile, where + ": " + what); };
    if (!j.is_object()) return bad("not an object");
    const auto file = j.find("file");
    if (file == j.end() || !file->is_string() || file->get<std::string>().empty()) return bad("missing \"file\"");
    ScanEntry e;
    e.file = file->get<std::string>();
    const auto name = j.find("name");
    if (name != j.end() && !name->is_string()) return bad("\"name\" is not a string");
    e.name = (name != j.end() && !name->get<std::string>().empty()) ? name->get<std::string>()
                                                                    : fs::path(e.file).stem().string();
    const auto points = j.find("points");
    if (points != j.end()) {
        if (!points->is_number_unsigned()) return bad("\"points\" is not a count");
        e.points = points->get<std::size_t>();
    }
    const auto pose = j.find("world_from_scan");
    if (pose != j.end()) {
        if (!pose->is_array() || pose->size() != 16) return bad("\"world_from_scan\" needs 16 numbers");
        std::array<double, 16> m{};
        for (std::size_t k = 0; k < 16; ++k) {
            if (!(*pose)[k].is_number()) return bad("\"world_from_scan\"[" + std::to_string(k) + "] is not a number");
            m[k] = (*pose)[k].get<double>();
        }
        auto iso = fromRowMajor(m, where + " (" + e.name + ")");
        if (!iso) return makeError(ErrorCode::MalformedFile, iso.error().message);
        e.worldFromScan = *iso;
    }
    return e;
}

// Tolerant: a bad entry is a problem of the model, not a reason to refuse the scans.
std::optional<TagTableRef> readTagsEntry(const json& j, const std::string& who, std::vector<Error>& problems) {
    auto bad = [&](const std::string& what) {
        problems.push_back(makeError(ErrorCode::MalformedFile, who + ": \"tags\": " + what + "; tags not loaded"));
        return std::nullopt;
    };
    if (!j.is_object()) return bad("not an object (expected {\"file\": ..., \"count\": N})");
    const auto file = j.find("file");
    if (file == j.end() || !file->is_string() || file->get<std::string>().empty()) return bad("missing \"file\"");
    TagTableRef ref{file->get<std::string>(), std::nullopt};
    if (const auto count = j.find("count"); count != j.end()) {
        if (!count->is_number_unsigned()) return bad("\"count\" is not a count");
        ref.count = count->get<std::size_t>();
    }
    return ref;
}

} // namespace

Result<Model> fromJson(const std::string& text, const std::string& subject) {
    const std::string who = "model.json reader: " + subject;
    auto bad = [&](const std::string& what) { return makeError(ErrorCode::MalformedFile, who + ": " + what); };
    json j;
    try { // parsed with exceptions because only the exception carries the byte position of the fault
        j = json::parse(text);
    } catch (const json::exception& e) { // parse_error, and out_of_range for a number such as 1e400
        return bad(std::string("not valid JSON: ") + e.what());
    }
    if (!j.is_object()) return bad("top level is not an object");
    const auto schema = j.find("schema");
    if (schema == j.end() || !schema->is_string()) return bad(std::string("missing \"schema\" (expected \"") + kModelSchema + "\")");
    if (*schema != kModelSchema)
        return makeError(ErrorCode::UnsupportedFormat,
                         who + ": schema \"" + schema->get<std::string>() + "\", expected \"" + kModelSchema + "\"");
    const auto scans = j.find("scans");
    if (scans == j.end() || !scans->is_array()) return bad("missing \"scans\" array");
    Model model;
    for (std::size_t i = 0; i < scans->size(); ++i) {
        auto e = readScanEntry((*scans)[i], who + ": scans[" + std::to_string(i) + "]");
        if (e) model.scans.push_back(std::move(*e));
        else model.problems.push_back(e.error());
    }
    if (j.contains("registration") && j["registration"].is_object()) {
        const json& r = j["registration"];
        RegistrationSummary reg;
        if (r.contains("rms_m") && r["rms_m"].is_number()) reg.rmsM = r["rms_m"].get<double>();
        if (r.contains("targets") && r["targets"].is_array())
            for (const json& t : r["targets"]) {
                if (!t.is_object() || !t.contains("id") || !t["id"].is_string()) return bad("registration target without id");
                TargetResidual tr;
                tr.id = t["id"].get<std::string>();
                if (t.contains("residual_m") && t["residual_m"].is_number()) tr.residualM = t["residual_m"].get<double>();
                if (t.contains("rejected") && t["rejected"].is_boolean()) tr.rejected = t["rejected"].get<bool>();
                reg.targets.push_back(tr);
            }
        if (r.contains("method") && r["method"].is_string()) reg.method = r["method"].get<std::string>();
        if (r.contains("scans") && r["scans"].is_array())
            for (const json& e : r["scans"]) {
                if (!e.is_object() || !e.contains("name") || !e["name"].is_string()) return bad("registration scan without name");
                ScanRegistration sr;
                sr.name = e["name"].get<std::string>();
                auto number = [&](const json& o, const char* k) -> std::optional<double> {
                    if (o.contains(k) && o[k].is_number()) return o[k].get<double>();
                    return std::nullopt;
                };
                if (e.contains("registered") && e["registered"].is_boolean()) sr.registered = e["registered"].get<bool>();
                sr.sigmaTranslationM = number(e, "sigma_translation_m");
                sr.sigmaRotationDeg = number(e, "sigma_rotation_deg");
                if (e.contains("icp") && e["icp"].is_object()) {
                    const json& i = e["icp"];
                    ScanRegistration::Icp icp;
                    icp.fitness = number(i, "fitness").value_or(0);
                    icp.inlierRmseM = number(i, "inlier_rmse_m").value_or(0);
                    icp.shiftM = number(i, "shift_m").value_or(0);
                    icp.rotationDeg = number(i, "rotation_deg").value_or(0);
                    icp.iterations = int(number(i, "iterations").value_or(0));
                    sr.icp = icp;
                }
                if (e.contains("note") && e["note"].is_string()) sr.note = e["note"].get<std::string>();
                reg.scans.push_back(std::move(sr));
            }
        model.registration = reg;
    }
    if (const auto tags = j.find("tags"); tags != j.end()) model.tags = readTagsEntry(*tags, who, model.problems);
    if (const auto st = j.find("structure"); st != j.end()) {
        if (st->is_object()) model.structure = detail::structureFromJson(*st, who, model.problems);
        else model.problems.push_back(makeError(ErrorCode::MalformedFile, who + ": \"structure\" is not an object"));
    }
    return model;
}

fs::path modelFileFor(const fs::path& path) {
    std::error_code ec;
    return fs::is_directory(path, ec) ? path / "model.json" : path;
}

fs::path resolveModelPath(const fs::path& modelFile, const std::string& file) {
    const fs::path p(file);
    return p.is_absolute() ? p : (modelFile.parent_path() / p).lexically_normal();
}

fs::path resolveScanFile(const fs::path& modelFile, const ScanEntry& entry) { return resolveModelPath(modelFile, entry.file); }

Result<Model> readModelFile(const fs::path& path) {
    const fs::path file = modelFileFor(path);
    std::error_code ec;
    if (!fs::is_regular_file(file, ec))
        return makeError(ErrorCode::NotFound, "model.json reader: " + file.string() + ": no such file");
    std::ifstream in(file, std::ios::binary);
    if (!in) return makeError(ErrorCode::IoError, "model.json reader: " + file.string() + ": cannot open for reading");
    std::ostringstream ss;
    ss << in.rdbuf();
    return fromJson(ss.str(), file.string());
}

Status writeModelFile(const fs::path& file, const Model& model) {
    return writeWholeFile(file, toJson(model), "model.json writer");
}

} // namespace scantag::model
