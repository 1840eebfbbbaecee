#include "core/registration/PosesFile.h"

#include "core/base/FileIO.h"
#include "core/geometry/Scan.h"

#include <nlohmann/json.hpp>

#include <set>

namespace scantag::registration {

namespace {

Error bad(const std::string& file, const std::string& what) { return makeError(ErrorCode::MalformedFile, "poses: " + file + ": " + what); }

} // namespace

Result<std::vector<PoseEntry>> parsePosesJson(const std::string& text, const std::string& file) {
    using nlohmann::json;
    json doc = json::parse(text, nullptr, false);
    if (doc.is_discarded()) return bad(file, "not valid JSON");
    if (!doc.is_object()) return bad(file, "the document is not an object");
    if (!doc.contains("schema") || !doc["schema"].is_string() || doc["schema"].get<std::string>() != "scantag.poses/1")
        return bad(file, "schema is not scantag.poses/1");
    if (!doc.contains("scans") || !doc["scans"].is_array()) return bad(file, "'scans' is missing or not an array");
    std::vector<PoseEntry> out;
    std::set<std::string> names;
    const auto& scans = doc["scans"];
    for (std::size_t i = 0; i < scans.size(); ++i) {
        const auto& s = scans[i];
        const std::string where = "scans[" + std::to_string(i) + "]";
        if (!s.is_object() || !s.contains("name") || !s["name"].is_string()) return bad(file, where + ": no 'name' string");
        PoseEntry e;
        e.name = s["name"].get<std::string>();
        if (!names.insert(e.name).second) return bad(file, where + ": scan name '" + e.name + "' appears twice");
        const bool registered = s.contains("registered") && s["registered"].is_boolean() ? s["registered"].get<bool>() : s.contains("world_from_scan");
        if (registered) {
            if (!s.contains("world_from_scan") || !s["world_from_scan"].is_array() || s["world_from_scan"].size() != 16)
                return bad(file, where + " (" + e.name + "): world_from_scan is not an array of 16 numbers");
            std::array<double, 16> m{};
            for (std::size_t k = 0; k < 16; ++k) {
                if (!s["world_from_scan"][k].is_number()) return bad(file, where + " (" + e.name + "): world_from_scan[" + std::to_string(k) + "] is not a number");
                m[k] = s["world_from_scan"][k].get<double>();
            }
            auto pose = fromRowMajor(m, "poses: " + file + ": " + where + " (" + e.name + ") world_from_scan");
            if (!pose) return makeError(ErrorCode::MalformedFile, pose.error().message);
            e.worldFromScan = *pose;
        } else if (s.contains("reason") && s["reason"].is_string()) {
            e.reason = s["reason"].get<std::string>();
        }
        out.push_back(std::move(e));
    }
    return out;
}

Result<std::vector<PoseEntry>> readPosesJson(const std::filesystem::path& file) {
    auto bytes = readWholeFile(file, "poses");
    if (!bytes) return bytes.error();
    return parsePosesJson(std::string(bytes->view()), file.string());
}

} // namespace scantag::registration
