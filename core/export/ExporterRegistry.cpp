#include "core/export/ExporterRegistry.h"

#include <algorithm>
#include <exception>

namespace scantag::exports {

namespace fs = std::filesystem;

FunctionExporter::FunctionExporter(FormatInfo info, WriteFn write, ParameterSet params)
    : info_(std::move(info)), write_(std::move(write)),
      params_(params.specs().empty() && params.name().empty() ? ParameterSet(info_.id, {}) : std::move(params)) {}

Error missingData(const FormatInfo& info, const fs::path& path, std::string_view what) {
    return makeError(ErrorCode::InvalidArgument,
                     info.name + " exporter: " + path.filename().string() + ": nothing to export: needs " + std::string(what));
}

const Exporter* ExporterRegistry::forFile(const fs::path& file) const {
    const std::string ext = lowerExtension(file);
    if (ext.empty()) return nullptr;
    for (const auto& e : entries()) {
        const auto& exts = e->info().extensions;
        if (std::find(exts.begin(), exts.end(), ext) != exts.end()) return e.get();
    }
    return nullptr;
}

Status ExporterRegistry::write(const std::string& id, const ExportData& data, const fs::path& path, const TaskContext& ctx,
                               const ParameterSet* params) const {
    const Exporter* e = find(id);
    if (!e) return makeError(ErrorCode::NotFound, "exporters: no exporter '" + id + "' (loaded: " + knownNames() + ")");
    const ParameterSet defaults = e->parameters();
    // The plugin boundary: an exporter's bug must not take the application down with it.
    try {
        return e->write(data, path, params ? *params : defaults, ctx);
    } catch (const std::exception& ex) {
        return makeError(ErrorCode::Internal, e->info().name + " exporter: " + path.filename().string() + ": " + ex.what());
    }
}

} // namespace scantag::exports
