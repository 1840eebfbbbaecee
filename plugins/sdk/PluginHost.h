#pragma once
// PluginHost: finds plugins of the three kinds (scan importers, RFID tag-read importers,
// exporters; each kind with its own IID and registry, see PluginInterfaces.h): the static ones
// linked into the executable, then shared ones in the plugin folders. It checks each one's
// metadata before instantiating it and fills the kind's Registry. A refused plugin is reported
// with the reason and never loaded further. Call a load...() from one thread; the filled registry
// is then read-only and reentrant.
#include "core/export/ExporterRegistry.h"
#include "core/io/ImporterRegistry.h"
#include "core/rfid/TagReadImporter.h"

#include <filesystem>
#include <string>
#include <vector>

namespace scantag::plugins {

struct PluginRecord {
    std::string id, name, version;
    std::vector<std::string> extensions;
    std::string origin;   // "static" or the shared library's path
};

struct PluginScan {
    std::vector<PluginRecord> loaded;
    std::vector<std::string> refused; // "<origin>: <reason>"
};

// Folders searched for shared plugins: $SCANTAG_PLUGIN_PATH (':'-separated), then
// <executable>/../lib/scantag/plugins.
std::vector<std::filesystem::path> defaultPluginFolders();

// Loads static plugins, then shared plugins from `folders`, into `registry`.
PluginScan loadImporterPlugins(io::ImporterRegistry& registry, const std::vector<std::filesystem::path>& folders);

// The application's registry: every plugin from the default folders, loaded once (thread-safe
// first use). `scan` receives what loading found, for the log.
const io::ImporterRegistry& applicationImporters(PluginScan* scan = nullptr);

// The same for tag-read importer plugins (IID org.scantag.TagReadImporterPlugin/1): the readers of
// RFID reader exports that rfid::importReads takes.
PluginScan loadTagReadImporterPlugins(rfid::TagReadImporterRegistry& registry,
                                      const std::vector<std::filesystem::path>& folders);
const rfid::TagReadImporterRegistry& applicationTagReadImporters(PluginScan* scan = nullptr);

// The same for exporter plugins (IID org.scantag.ExporterPlugin/1): model.json, PLY, the tag
// table, the registration report and poses, and any exporter a plugin adds.
PluginScan loadExporterPlugins(exports::ExporterRegistry& registry, const std::vector<std::filesystem::path>& folders);
const exports::ExporterRegistry& applicationExporters(PluginScan* scan = nullptr);

} // namespace scantag::plugins
