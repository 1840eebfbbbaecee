// The formats implemented in scantag_core, as Importers. Each row: what the format is, how sure we
// are from the name and first bytes, and which parser reads it.
#include "core/io/ImporterRegistry.h"

#include "core/io/AsciiIO.h"
#include "core/io/E57IO.h"
#include "core/io/IoSupport.h"
#include "core/io/LasIO.h"
#include "core/io/PcdIO.h"
#include "core/io/RigLogIO.h"

namespace scantag::io {

namespace fs = std::filesystem;

namespace {

// "ply" alone on the first line; trailing blanks and CR happen in the wild (PDAL's test files).
bool hasPlyMagic(std::string_view b) {
    if (b.substr(0, 3) != "ply") return false;
    for (std::size_t i = 3; i < b.size(); ++i) {
        if (b[i] == '\n') return true;
        if (b[i] != ' ' && b[i] != '\t' && b[i] != '\r') return false;
    }
    return false;
}

using Parse = Result<ReadOutcome> (*)(std::string_view, const fs::path&, const TaskContext&);

std::unique_ptr<Importer> simple(FormatInfo info, FunctionImporter::ConfidenceFn conf, Parse parse) {
    return std::make_unique<FunctionImporter>(
        std::move(info), std::move(conf),
        [parse](std::string_view b, const fs::path& f, const ParameterSet&, const TaskContext& ctx) { return parse(b, f, ctx); });
}

std::unique_ptr<Importer> makePly() {
    FormatInfo info{"ply", "PLY", "1.0", {"ply"}};
    return simple(info, [info](const fs::path& f, std::string_view head) {
        // Magic wins over the name: a PLY renamed to .txt still reads.
        return hasPlyMagic(head) ? 0.95 : extensionConfidence(info, f);
    }, &detail::parsePly);
}

std::unique_ptr<Importer> makePtx() {
    FormatInfo info{"ptx", "Leica PTX", "1.0", {"ptx"}};
    return simple(info, [info](const fs::path& f, std::string_view) { return extensionConfidence(info, f); }, &detail::parsePtx);
}

std::unique_ptr<Importer> makeE57() {
    FormatInfo info{"e57", "ASTM E57", "1.0", {"e57"}};
    return simple(info, [info](const fs::path& f, std::string_view head) {
        return looksLikeE57(head) ? 0.95 : extensionConfidence(info, f);
    }, [](std::string_view b, const fs::path& f, const TaskContext& ctx) { return parseE57Bytes(b, f, ctx); });
}

std::unique_ptr<Importer> makeLas() {
    FormatInfo info{"las", "ASPRS LAS", "1.0", {"las", "laz"}};
    // .laz files are claimed too, so that they get the reader's clear "LAZ is not supported".
    return simple(info, [info](const fs::path& f, std::string_view head) {
        return looksLikeLas(head) ? 0.95 : extensionConfidence(info, f);
    }, [](std::string_view b, const fs::path& f, const TaskContext& ctx) { return parseLasBytes(b, f, ctx); });
}

std::unique_ptr<Importer> makePcd() {
    FormatInfo info{"pcd", "PCL PCD", "1.0", {"pcd"}};
    return simple(info, [info](const fs::path& f, std::string_view head) {
        return looksLikePcd(head) ? 0.9 : extensionConfidence(info, f);
    }, [](std::string_view b, const fs::path& f, const TaskContext& ctx) { return parsePcdBytes(b, f, ctx); });
}

// Plain text columns have no magic: the name decides, and below every format that has one, so a
// rig log or a PLY saved as .txt still goes to its own reader.
std::unique_ptr<Importer> makeAscii() {
    FormatInfo info{"ascii-points", "ASCII points (PTS, XYZ, TXT, CSV)", "1.0", {"pts", "xyz", "txt", "csv", "asc"}};
    return simple(info, [info](const fs::path& f, std::string_view) { return 0.4 * extensionConfidence(info, f) / 0.5; },
                  [](std::string_view b, const fs::path& f, const TaskContext& ctx) { return parseAsciiPointsBytes(b, f, ctx); });
}

// Rig logs carry no extension of their own (.csv is everyone's), so only their first line counts.
std::unique_ptr<Importer> makeRotatingRig() {
    FormatInfo info{"rig-rotating-platform", "Rotating-platform 2D-LiDAR log", "1.0", {"csv", "log"}};
    return std::make_unique<FunctionImporter>(
        info,
        [](const fs::path&, std::string_view head) {
            std::string kind;
            return looksLikeRigLog(head, &kind) && kind == "rotating-platform" ? 0.99 : 0.0;
        },
        [](std::string_view b, const fs::path& f, const ParameterSet& params, const TaskContext& ctx) -> Result<ReadOutcome> {
            auto p = rotatingPlatformParamsFrom(params);
            if (!p) return p.error();
            return parseRotatingPlatformBytes(b, f, *p, ctx);
        },
        rotatingPlatformParameters());
}

std::unique_ptr<Importer> makeTrolleyRig() {
    FormatInfo info{"rig-trolley", "Trolley 2D-LiDAR log", "1.0", {"csv", "log"}};
    return simple(info, [](const fs::path&, std::string_view head) {
        std::string kind;
        return looksLikeRigLog(head, &kind) && kind == "trolley" ? 0.99 : 0.0;
    }, [](std::string_view b, const fs::path& f, const TaskContext& ctx) { return parseTrolleyBytes(b, f, ctx); });
}

struct Row {
    const char* id;
    std::unique_ptr<Importer> (*make)();
};
const Row kBuiltins[] = {
    {"ply", &makePly},
    {"ptx", &makePtx},
    {"e57", &makeE57},
    {"las", &makeLas},
    {"pcd", &makePcd},
    {"ascii-points", &makeAscii},
    {"rig-rotating-platform", &makeRotatingRig},
    {"rig-trolley", &makeTrolleyRig},
};

} // namespace

std::unique_ptr<Importer> makeBuiltinImporter(const std::string& id) {
    for (const auto& r : kBuiltins)
        if (id == r.id) return r.make();
    return nullptr;
}

std::vector<std::unique_ptr<Importer>> builtinImporters() {
    std::vector<std::unique_ptr<Importer>> out;
    for (const auto& r : kBuiltins) out.push_back(r.make());
    return out;
}

} // namespace scantag::io
