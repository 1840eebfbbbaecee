#include "plugins/sdk/PluginHost.h"

#include "plugins/sdk/PluginInterfaces.h"

#include <QDir>
#include <QJsonArray>
#include <QJsonObject>
#include <QLibrary>
#include <QPluginLoader>

#include <cstdlib>
#include <mutex>

namespace scantag::plugins {

namespace fs = std::filesystem;

namespace {

// What differs between the plugin kinds: the IID, the noun in messages, and whether the metadata
// must list extensions (an exporter may write a folder).
struct Kind {
    const char* iid;
    const char* item;
    bool needsExtensions;
};
constexpr Kind kImporter{ScanTagImporterPlugin_iid, "importer", true};
constexpr Kind kTagReadImporter{ScanTagTagReadImporterPlugin_iid, "tag-read importer", true};
constexpr Kind kExporter{ScanTagExporterPlugin_iid, "exporter", false};

// The metadata contract, checked on the JSON alone so a bad plugin's code never runs.
// All plugin kinds share the folders; each loader leaves the others' plugins alone.
bool isScanTagIid(const QString& iid) {
    for (const Kind& k : {kImporter, kTagReadImporter, kExporter})
        if (iid == QLatin1String(k.iid)) return true;
    return false;
}

bool readMetadata(const QJsonObject& full, const Kind& kind, PluginRecord& out, std::string& why) {
    if (full.value("IID").toString() != QLatin1String(kind.iid)) {
        why = std::string("not a ScanTag ") + kind.item + " plugin (IID '" + full.value("IID").toString().toStdString() + "')";
        return false;
    }
    const QJsonObject md = full.value("MetaData").toObject();
    for (const char* key : {"id", "name", "version"}) {
        if (!md.value(key).isString() || md.value(key).toString().isEmpty()) {
            why = std::string("metadata lacks a \"") + key + "\" string";
            return false;
        }
    }
    const QJsonArray exts = md.value("extensions").toArray();
    if (kind.needsExtensions ? exts.isEmpty() : !md.value("extensions").isArray()) {
        why = "metadata lists no \"extensions\"";
        return false;
    }
    out.id = md.value("id").toString().toStdString();
    out.name = md.value("name").toString().toStdString();
    out.version = md.value("version").toString().toStdString();
    out.extensions.clear();
    for (const auto& e : exts) {
        if (!e.isString() || e.toString().isEmpty()) {
            why = "metadata \"extensions\" holds a non-string";
            return false;
        }
        out.extensions.push_back(e.toString().toStdString());
    }
    return true;
}

template <class Plugin, class Registry>
void adopt(QObject* instance, const Kind& kind, const PluginRecord& rec, Registry& registry, PluginScan& scan) {
    auto* plugin = qobject_cast<Plugin*>(instance);
    if (!plugin) {
        scan.refused.push_back(rec.origin + ": does not implement the " + kind.item + " interface");
        return;
    }
    auto entries = plugin->create();
    if (entries.empty()) {
        scan.refused.push_back(rec.origin + ": created no " + kind.item);
        return;
    }
    for (auto& e : entries) {
        if (!e || e->info().id != rec.id) {
            scan.refused.push_back(rec.origin + ": " + kind.item + " id '" + (e ? e->info().id : std::string("null")) +
                                   "' differs from the metadata id '" + rec.id + "'");
            return;
        }
    }
    for (auto& e : entries) {
        if (auto st = registry.add(std::move(e)); !st) {
            scan.refused.push_back(rec.origin + ": " + st.error().message);
            return;
        }
    }
    scan.loaded.push_back(rec);
}

} // namespace

std::vector<fs::path> defaultPluginFolders() {
    std::vector<fs::path> out;
    if (const char* env = std::getenv("SCANTAG_PLUGIN_PATH")) {
        std::string s(env);
        std::size_t start = 0;
        while (start <= s.size()) {
            const std::size_t end = s.find(':', start);
            const std::string part = s.substr(start, end == std::string::npos ? std::string::npos : end - start);
            if (!part.empty()) out.emplace_back(part);
            if (end == std::string::npos) break;
            start = end + 1;
        }
    }
    std::error_code ec;
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    if (!ec) out.push_back(exe.parent_path().parent_path() / "lib" / "scantag" / "plugins");
    return out;
}

namespace {

template <class Plugin, class Registry>
PluginScan loadPlugins(const Kind& kind, Registry& registry, const std::vector<fs::path>& folders) {
    const char* iid = kind.iid;
    PluginScan scan;
    for (const QStaticPlugin& sp : QPluginLoader::staticPlugins()) {
        PluginRecord rec;
        rec.origin = "static plugin " + sp.metaData().value("className").toString().toStdString();
        std::string why;
        if (sp.metaData().value("IID").toString() != QLatin1String(iid)) continue; // someone else's
        if (!readMetadata(sp.metaData(), kind, rec, why)) {
            scan.refused.push_back(rec.origin + ": " + why);
            continue;
        }
        adopt<Plugin>(sp.instance(), kind, rec, registry, scan);
    }
    for (const fs::path& folder : folders) {
        QDir dir(QString::fromStdString(folder.string()));
        if (!dir.exists()) continue;
        for (const QString& name : dir.entryList(QDir::Files, QDir::Name)) {
            const QString path = dir.absoluteFilePath(name);
            if (!QLibrary::isLibrary(path)) continue;
            QPluginLoader loader(path);
            PluginRecord rec;
            rec.origin = path.toStdString();
            std::string why;
            // metaData() reads the JSON embedded in the library without running any of its code.
            const QJsonObject md = loader.metaData();
            if (md.isEmpty()) {
                scan.refused.push_back(rec.origin + ": no plugin metadata (" + loader.errorString().toStdString() + ")");
                continue;
            }
            const QString mdIid = md.value("IID").toString();
            if (mdIid != QLatin1String(iid) && isScanTagIid(mdIid)) continue; // another kind's loader takes it
            if (!readMetadata(md, kind, rec, why)) {
                scan.refused.push_back(rec.origin + ": " + why);
                continue;
            }
            QObject* instance = loader.instance();
            if (!instance) {
                scan.refused.push_back(rec.origin + ": cannot load: " + loader.errorString().toStdString());
                continue;
            }
            adopt<Plugin>(instance, kind, rec, registry, scan);
        }
    }
    return scan;
}

// One registry per kind for the whole application, filled on first use (thread-safe).
template <class Plugin, class Registry>
const Registry& applicationRegistry(const Kind& kind, PluginScan* scanOut) {
    static Registry registry;
    static PluginScan scan;
    static std::once_flag once;
    std::call_once(once, [&kind] { scan = loadPlugins<Plugin>(kind, registry, defaultPluginFolders()); });
    if (scanOut) *scanOut = scan;
    return registry;
}

} // namespace

PluginScan loadImporterPlugins(io::ImporterRegistry& registry, const std::vector<fs::path>& folders) {
    return loadPlugins<ImporterPlugin>(kImporter, registry, folders);
}

PluginScan loadTagReadImporterPlugins(rfid::TagReadImporterRegistry& registry, const std::vector<fs::path>& folders) {
    return loadPlugins<TagReadImporterPlugin>(kTagReadImporter, registry, folders);
}

PluginScan loadExporterPlugins(exports::ExporterRegistry& registry, const std::vector<fs::path>& folders) {
    return loadPlugins<ExporterPlugin>(kExporter, registry, folders);
}

const io::ImporterRegistry& applicationImporters(PluginScan* scan) {
    return applicationRegistry<ImporterPlugin, io::ImporterRegistry>(kImporter, scan);
}

const rfid::TagReadImporterRegistry& applicationTagReadImporters(PluginScan* scan) {
    return applicationRegistry<TagReadImporterPlugin, rfid::TagReadImporterRegistry>(kTagReadImporter, scan);
}

const exports::ExporterRegistry& applicationExporters(PluginScan* scan) {
    return applicationRegistry<ExporterPlugin, exports::ExporterRegistry>(kExporter, scan);
}

} // namespace scantag::plugins
