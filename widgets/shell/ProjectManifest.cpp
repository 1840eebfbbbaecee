#include "widgets/shell/ProjectManifest.h"

#include "core/geometry/Scan.h"

#include <nlohmann/json.hpp>

#include <fstream>
#include <sstream>

namespace scantag::widgets {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

std::string subjectOf(const fs::path& modelFile) { return "model.json reader: " + modelFile.string(); }

std::optional<Error> readEntry(const json& j, std::size_t index, const fs::path& modelFile, ProjectScanEntry& out) {
    const std::string where = subjectOf(modelFile) + ": scans[" + std::to_string(index) + "]";
    if (!j.is_object()) return makeError(ErrorCode::MalformedFile, where + ": not an object");
    const auto file = j.find("file");
    if (file == j.end() || !file->is_string() || file->get<std::string>().empty())
        return makeError(ErrorCode::MalformedFile, where + ": missing \"file\"");
    fs::path p = fs::path(file->get<std::string>());
    out.file = p.is_absolute() ? p : (modelFile.parent_path() / p).lexically_normal();

    const auto name = j.find("name");
    if (name != j.end() && !name->is_string()) return makeError(ErrorCode::MalformedFile, where + ": \"name\" is not a string");
    out.name = (name != j.end() && !name->get<std::string>().empty()) ? name->get<std::string>() : out.file.stem().string();

    const auto points = j.find("points");
    if (points != j.end()) {
        if (!points->is_number_unsigned()) return makeError(ErrorCode::MalformedFile, where + ": \"points\" is not a count");
        out.points = points->get<std::size_t>();
    }

    const auto pose = j.find("world_from_scan");
    if (pose != j.end()) {
        if (!pose->is_array() || pose->size() != 16)
            return makeError(ErrorCode::MalformedFile, where + ": \"world_from_scan\" needs 16 numbers");
        std::array<double, 16> m{};
        for (std::size_t i = 0; i < 16; ++i) {
            if (!(*pose)[i].is_number())
                return makeError(ErrorCode::MalformedFile, where + ": \"world_from_scan\"[" + std::to_string(i) + "] is not a number");
            m[i] = (*pose)[i].get<double>();
        }
        auto iso = fromRowMajor(m, where + " (" + out.name + ")");
        if (!iso) return makeError(ErrorCode::MalformedFile, iso.error().message);
        out.worldFromScan = *iso;
    }
    return std::nullopt;
}

} // namespace

Result<ProjectManifest> readProjectManifest(const fs::path& path) {
    std::error_code ec;
    fs::path modelFile = fs::is_directory(path, ec) ? path / "model.json" : path;
    const std::string subject = subjectOf(modelFile);
    if (!fs::exists(modelFile, ec)) return makeError(ErrorCode::NotFound, subject + ": no such file");
    std::ifstream in(modelFile, std::ios::binary);
    if (!in) return makeError(ErrorCode::IoError, subject + ": cannot open for reading");
    std::stringstream text;
    text << in.rdbuf();

    // Parsed with exceptions because only the exception carries the byte position of the fault.
    json doc;
    try {
        doc = json::parse(text.str());
    } catch (const json::parse_error& e) {
        return makeError(ErrorCode::MalformedFile, subject + ": not valid JSON: " + e.what());
    }
    if (!doc.is_object()) return makeError(ErrorCode::MalformedFile, subject + ": top level is not an object");
    const auto schema = doc.find("schema");
    if (schema == doc.end() || !schema->is_string())
        return makeError(ErrorCode::MalformedFile, subject + ": missing \"schema\" (expected \"" + kModelSchema + "\")");
    if (schema->get<std::string>() != kModelSchema)
        return makeError(ErrorCode::UnsupportedFormat,
                         subject + ": schema \"" + schema->get<std::string>() + "\", expected \"" + kModelSchema + "\"");
    const auto scans = doc.find("scans");
    if (scans == doc.end() || !scans->is_array()) return makeError(ErrorCode::MalformedFile, subject + ": missing \"scans\" array");

    ProjectManifest manifest;
    manifest.modelFile = modelFile;
    for (std::size_t i = 0; i < scans->size(); ++i) {
        ProjectScanEntry entry;
        if (auto err = readEntry((*scans)[i], i, modelFile, entry))
            manifest.problems.push_back(std::move(*err));
        else
            manifest.scans.push_back(std::move(entry));
    }
    return manifest;
}

} // namespace scantag::widgets
