#pragma once
// ExporterRegistry: the exporters the application knows (a Registry<Exporter>, core/base/Registry.h)
// and writing through one of them. Filled by the plugin host (plugins::applicationExporters()) or
// by builtinExporters() for headless tools and tests. Not thread-safe to modify; reading is reentrant.
#include "core/base/Registry.h"
#include "core/export/Exporter.h"

#include <memory>
#include <string>
#include <vector>

namespace scantag::exports {

class ExporterRegistry : public Registry<Exporter> {
public:
    ExporterRegistry() : Registry("exporters", "exporter") {}

    // The first exporter whose extensions hold the file's, or nullptr.
    const Exporter* forFile(const std::filesystem::path& file) const;

    // Writes `data` to `path` with exporter `id` and its default parameters, or `params` when given.
    // NotFound (naming the id and the exporters loaded) for an unknown id; otherwise the exporter's
    // errors. An exception from a plugin's code becomes Internal naming the exporter and the file.
    Status write(const std::string& id, const ExportData& data, const std::filesystem::path& path,
                 const TaskContext& ctx = {}, const ParameterSet* params = nullptr) const;

    // "Exports (*.json *.ply ...);;..." for save dialogs.
    std::string fileDialogFilter() const { return Registry::fileDialogFilter("Exports"); }
};

// The formats scantag_core writes: "model-json", "ply", "tag-csv", "registration-report",
// "registration-poses". Plugins wrap these one by one.
std::vector<std::unique_ptr<Exporter>> builtinExporters();
std::unique_ptr<Exporter> makeBuiltinExporter(const std::string& id); // nullptr for an unknown id

} // namespace scantag::exports
