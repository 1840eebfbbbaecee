// Shared plugins for the plugin-host tests, built three times with different metadata:
//  - TOY_GOOD: a working "toy" importer (lines "x y z" after a "TOY" line);
//  - TOY_BAD_METADATA: metadata without extensions; it must be refused before instantiation;
//  - TOY_WRONG_ID: its importer's id differs from its metadata's id.
// The refused kinds abort() in their constructor, so the test dies if the host ever builds them.
#include "plugins/sdk/PluginInterfaces.h"

#include <QObject>

#include <charconv>
#include <cstdlib>

namespace {

scantag::Result<scantag::io::ReadOutcome> parseToy(std::string_view b, const std::filesystem::path& file) {
    if (b.substr(0, 4) != "TOY\n")
        return scantag::makeError(scantag::ErrorCode::MalformedFile, "toy reader: " + file.filename().string() + ": no TOY line");
    scantag::Scan scan;
    scan.name = file.stem().string();
    std::size_t pos = 4;
    while (pos < b.size()) {
        const std::size_t end = std::min(b.find('\n', pos), b.size());
        float v[3];
        const char* p = b.data() + pos;
        for (float& x : v) {
            while (p < b.data() + end && *p == ' ') ++p;
            auto r = std::from_chars(p, b.data() + end, x);
            if (r.ec != std::errc())
                return scantag::makeError(scantag::ErrorCode::MalformedFile, "toy reader: " + file.filename().string() + ": bad number");
            p = r.ptr;
        }
        scan.cloud.positions.emplace_back(v[0], v[1], v[2]);
        pos = end + 1;
    }
    scantag::io::ReadOutcome out{"toy", {}};
    out.scans.push_back(std::move(scan));
    return out;
}

} // namespace

class ToyPlugin : public QObject, public scantag::plugins::ImporterPlugin {
    Q_OBJECT
    Q_PLUGIN_METADATA(IID ScanTagImporterPlugin_iid FILE TOY_METADATA_FILE)
    Q_INTERFACES(scantag::plugins::ImporterPlugin)
public:
    ToyPlugin() {
#if !defined(TOY_GOOD) && !defined(TOY_WRONG_ID)
        std::abort(); // refused metadata: the host must never get this far
#endif
    }
    std::vector<std::unique_ptr<scantag::io::Importer>> create() const override {
        scantag::io::FormatInfo info{TOY_IMPORTER_ID, "Toy", "0.1", {"toy"}};
        std::vector<std::unique_ptr<scantag::io::Importer>> out;
        out.push_back(std::make_unique<scantag::io::FunctionImporter>(
            info, [](const std::filesystem::path&, std::string_view head) { return head.substr(0, 4) == "TOY\n" ? 0.9 : 0.0; },
            [](std::string_view b, const std::filesystem::path& f, const scantag::ParameterSet&, const scantag::TaskContext&) {
                return parseToy(b, f);
            }));
        return out;
    }
};

#include "ToyPlugins.moc"
