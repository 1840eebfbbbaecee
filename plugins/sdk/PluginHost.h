#pragma once
// PluginHost: finds importer plugins (scan importers, and RFID tag-read importers, each kind with
// its own IID and registry) (the static ones linked into the executable, then shared ones
// in the plugin folders), checks each one's metadata before instantiating it, and fills an
// ImporterRegistry. A refused plugin is reported with the reason and never loaded further.
// Call from one thread; the filled registry is then read-only and reentrant.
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

} // namespace scantag::plugins
