// The writers scantag_core already had, each behind an Exporter as one table row. The writers keep
// their own functions (and their tests); these rows only check that ExportData holds what the
// format needs, so an export names the file and what is missing instead of crashing.
#include "core/export/ExporterRegistry.h"

#include "core/io/ScanIO.h"
#include "core/model/Model.h"
#include "core/registration/RegistrationReport.h"
#include "core/rfid/TagTableCsv.h"

namespace scantag::exports {

namespace fs = std::filesystem;

namespace {

std::unique_ptr<Exporter> modelJson() {
    FormatInfo info{"model-json", "model.json", "1.0", {"json"}};
    return std::make_unique<FunctionExporter>(info, [info](const ExportData& d, const fs::path& path, const ParameterSet&,
                                                           const TaskContext&) -> Status {
        if (!d.model) return missingData(info, path, "a model");
        return model::writeModelFile(path, *d.model);
    });
}

std::unique_ptr<Exporter> ply() {
    FormatInfo info{"ply", "PLY", "1.0", {"ply"}};
    ParameterSet params("ply", {ParamSpec::boolean("binary", "Binary", true,
                                                   "binary little endian (smaller, faster); off writes ASCII")});
    return std::make_unique<FunctionExporter>(
        info,
        [info](const ExportData& d, const fs::path& path, const ParameterSet& p, const TaskContext& ctx) -> Status {
            if (!d.scans || d.scans->size() != 1) return missingData(info, path, "exactly one scan");
            return io::writePly(path, d.scans->front(), p.getBool("binary"), ctx);
        },
        params);
}

std::unique_ptr<Exporter> tagCsv() {
    FormatInfo info{"tag-csv", "Tag table (CSV)", "1.0", {"csv"}};
    return std::make_unique<FunctionExporter>(info, [info](const ExportData& d, const fs::path& path, const ParameterSet&,
                                                           const TaskContext&) -> Status {
        if (!d.tags) return missingData(info, path, "a tag table");
        return rfid::writeTagTable(path, *d.tags);
    });
}

std::unique_ptr<Exporter> registrationReport() {
    FormatInfo info{"registration-report", "Registration report", "1.0", {}};
    return std::make_unique<FunctionExporter>(info, [info](const ExportData& d, const fs::path& dir, const ParameterSet&,
                                                           const TaskContext& ctx) -> Status {
        if (!d.registration || !d.scans || d.scans->empty()) return missingData(info, dir, "a registration and its scans");
        return registration::writeRegistrationReport(dir, *d.scans, *d.registration, ctx);
    });
}

std::unique_ptr<Exporter> registrationPoses() {
    FormatInfo info{"registration-poses", "Registered poses (poses.json)", "1.0", {"json"}};
    return std::make_unique<FunctionExporter>(info, [info](const ExportData& d, const fs::path& path, const ParameterSet&,
                                                           const TaskContext&) -> Status {
        if (!d.registration) return missingData(info, path, "a registration");
        return registration::writeTextFile(path, registration::posesJson(*d.registration), "poses.json writer");
    });
}

} // namespace

std::vector<std::unique_ptr<Exporter>> builtinExporters() {
    std::vector<std::unique_ptr<Exporter>> out;
    out.push_back(modelJson());
    out.push_back(ply());
    out.push_back(tagCsv());
    out.push_back(registrationReport());
    out.push_back(registrationPoses());
    return out;
}

std::unique_ptr<Exporter> makeBuiltinExporter(const std::string& id) {
    return takeById(builtinExporters(), id);
}

} // namespace scantag::exports
