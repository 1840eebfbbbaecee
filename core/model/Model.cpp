#include "core/model/Model.h"

#include "core/geometry/Scan.h"

#include <nlohmann/json.hpp>

#include <fstream>
#include <sstream>
#include <system_error>

namespace scantag::model {

using nlohmann::json;

std::string toJson(const Model& model) {
    json scans = json::array();
    for (const auto& s : model.scans) {
        const auto m = toRowMajor(s.worldFromScan);
        scans.push_back({{"name", s.name}, {"file", s.file}, {"points", s.points},
                         {"world_from_scan", std::vector<double>(m.begin(), m.end())}});
    }
    json j = {{"schema", kModelSchema}, {"units", "m"}, {"scans", scans}};
    if (model.registration) {
        json targets = json::array();
        for (const auto& t : model.registration->targets)
            targets.push_back({{"id", t.id}, {"residual_m", t.residualM}, {"rejected", t.rejected}});
        j["registration"] = {{"rms_m", model.registration->rmsM}, {"targets", targets}};
    }
    return j.dump(1) + "\n";
}

Result<Model> fromJson(const std::string& text, const std::string& subject) {
    auto bad = [&](const std::string& what) { return makeError(ErrorCode::MalformedFile, "model.json reader: " + subject + ": " + what); };
    json j = json::parse(text, nullptr, false);
    if (j.is_discarded()) return bad("not valid JSON");
    if (!j.is_object()) return bad("top level is not an object");
    if (!j.contains("schema") || !j["schema"].is_string()) return bad("missing \"schema\"");
    if (j["schema"] != kModelSchema)
        return makeError(ErrorCode::UnsupportedFormat, "model.json reader: " + subject + ": schema '" +
                                                           j["schema"].get<std::string>() + "' is not " + kModelSchema);
    Model model;
    if (!j.contains("scans") || !j["scans"].is_array()) return bad("missing \"scans\" array");
    for (std::size_t i = 0; i < j["scans"].size(); ++i) {
        const json& s = j["scans"][i];
        const std::string where = "scans[" + std::to_string(i) + "]";
        if (!s.is_object() || !s.contains("file") || !s["file"].is_string()) return bad(where + ": missing \"file\"");
        ScanEntry e;
        e.file = s["file"].get<std::string>();
        if (s.contains("name") && s["name"].is_string()) e.name = s["name"].get<std::string>();
        if (s.contains("points") && s["points"].is_number_unsigned()) e.points = s["points"].get<std::size_t>();
        if (s.contains("world_from_scan")) {
            const json& m = s["world_from_scan"];
            if (!m.is_array() || m.size() != 16) return bad(where + ": world_from_scan must have 16 numbers");
            std::array<double, 16> v{};
            for (std::size_t k = 0; k < 16; ++k) {
                if (!m[k].is_number()) return bad(where + ": world_from_scan has a non-number");
                v[k] = m[k].get<double>();
            }
            auto pose = fromRowMajor(v, "model.json reader: " + subject + ": " + where);
            if (!pose) return pose.error();
            e.worldFromScan = *pose;
        }
        model.scans.push_back(std::move(e));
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
        model.registration = reg;
    }
    return model;
}

Result<Model> readModelFile(const std::filesystem::path& file) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(file, ec))
        return makeError(ErrorCode::NotFound, "model.json reader: " + file.string() + ": no such file");
    std::ifstream in(file, std::ios::binary);
    if (!in) return makeError(ErrorCode::IoError, "model.json reader: " + file.string() + ": cannot open");
    std::ostringstream ss;
    ss << in.rdbuf();
    return fromJson(ss.str(), file.string());
}

Status writeModelFile(const std::filesystem::path& file, const Model& model) {
    const std::filesystem::path tmp = file.string() + ".tmp";
    {
        std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
        if (!out) return makeError(ErrorCode::IoError, "model.json writer: " + tmp.string() + ": cannot create");
        out << toJson(model);
        out.flush();
        if (!out) return makeError(ErrorCode::IoError, "model.json writer: " + tmp.string() + ": write failed");
    }
    std::error_code ec;
    std::filesystem::rename(tmp, file, ec);
    if (ec) return makeError(ErrorCode::IoError, "model.json writer: " + file.string() + ": " + ec.message());
    return {};
}

} // namespace scantag::model
