// `scantag-cli tags encode|decode|epc|import`: the RFID core on the command line. Flags in, hex or JSON
// out; every check lives in core/rfid so the CLI accepts exactly what the GUI and files accept.
#include "Commands.h"

#include "core/rfid/EpcDecoder.h"
#include "core/rfid/HexBytes.h"
#include "core/rfid/TagImport.h"
#include "core/rfid/TagPayload.h"
#include "core/rfid/TagTableCsv.h"
#include "plugins/sdk/PluginHost.h"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <iostream>

namespace scantag::cli {

class TagsCommand {
public:
    CLI::App* tags = nullptr;
    CLI::App* encode = nullptr;
    CLI::App* decode = nullptr;
    CLI::App* epc = nullptr;
    CLI::App* import = nullptr;

    std::string element, kind, colour, label, hex;
    double dims[rfid::kFieldCount - 1] = {};
    CLI::Option* dimOpts[rfid::kFieldCount - 1] = {};
    int openings = 0;
    CLI::Option* openingsOpt = nullptr;
    CLI::Option* colourOpt = nullptr;
    CLI::Option* labelOpt = nullptr;
    std::vector<double> position;

    std::vector<std::string> importFiles;
    std::string out, poses, antennas;
    double timeOffsetS = 0;
};

namespace {

// "--length-m" from "length_m".
std::string flagOf(rfid::Field f) {
    std::string s = "--" + std::string(rfid::columnName(f));
    for (char& c : s)
        if (c == '_') c = '-';
    return s;
}

nlohmann::ordered_json recordJson(const rfid::TagRecord& t) {
    nlohmann::ordered_json j;
    j["element"] = std::string(toString(t.element));
    if (t.kind != rfid::Kind::None) j["kind"] = std::string(toString(t.kind));
    for (int i = 0; i < rfid::kFieldCount - 1; ++i)
        if (const auto& v = t.dimension(rfid::Field(i))) j[std::string(rfid::columnName(rfid::Field(i)))] = *v;
    if (t.openings) j["openings"] = *t.openings;
    if (t.colour) j["colour"] = rfid::toHex(*t.colour);
    if (t.position) {
        j["x"] = t.position->x();
        j["y"] = t.position->y();
        j["z"] = t.position->z();
    }
    if (!t.label.empty()) j["label"] = t.label;
    return j;
}

nlohmann::ordered_json epcJson(const rfid::EpcDecoded& d) {
    nlohmann::ordered_json j;
    j["hex"] = d.hex;
    j["bits"] = d.bits;
    j["scheme"] = std::string(toString(d.scheme));
    j["pure_uri"] = d.pureUri;
    j["tag_uri"] = d.tagUri;
    if (d.scheme == rfid::EpcScheme::Raw) return j;
    j["filter"] = d.filter;
    j["partition"] = d.partition;
    j["company_prefix"] = d.companyPrefix;
    j["reference"] = d.reference;
    if (!d.serial.empty()) j["serial"] = d.serial;
    j["gs1"] = d.gs1Keys;
    return j;
}

int runEncode(const TagsCommand& c) {
    const std::string who = "scantag-cli tags encode: ";
    rfid::TagRecord t;
    const auto element = rfid::parseElement(c.element);
    if (!element) {
        printError(who + "--element: '" + c.element + "' is not an element (wall, floor, ceiling, opening, molding, "
                                                       "column, table, wardrobe, chair, sofa)");
        return 1;
    }
    t.element = *element;
    const auto kind = rfid::parseKind(c.kind);
    if (!kind) {
        printError(who + "--kind: '" + c.kind + "' is not a kind");
        return 1;
    }
    t.kind = *kind;
    for (int i = 0; i < rfid::kFieldCount - 1; ++i)
        if (c.dimOpts[i]->count() > 0) t.dimension(rfid::Field(i)) = c.dims[i];
    if (c.openingsOpt->count() > 0) t.openings = c.openings;
    if (c.colourOpt->count() > 0) {
        t.colour = rfid::parseHexColour(c.colour);
        if (!t.colour) {
            printError(who + "--colour: '" + c.colour + "' is not a #rrggbb colour");
            return 1;
        }
    }
    if (!c.position.empty()) t.position = Eigen::Vector3d(c.position[0], c.position[1], c.position[2]);
    t.label = c.label;
    auto bytes = rfid::encodeTagPayload(t);
    if (!bytes) {
        printError(who + bytes.error().message);
        return 1;
    }
    std::cout << rfid::toHexString(*bytes) << '\n';
    return 0;
}

int runDecode(const TagsCommand& c) {
    const std::string who = "scantag-cli tags decode: ";
    auto bytes = rfid::parseHexBytes(c.hex, "payload hex");
    if (!bytes) {
        printError(who + bytes.error().message);
        return 1;
    }
    auto t = rfid::decodeTagPayload(*bytes);
    if (!t) {
        printError(who + t.error().message);
        return 1;
    }
    std::cout << recordJson(*t).dump() << '\n';
    return 0;
}

int runEpc(const TagsCommand& c) {
    auto d = rfid::decodeEpc(c.hex);
    if (!d) {
        printError("scantag-cli tags epc: " + d.error().message);
        return 1;
    }
    std::cout << epcJson(*d).dump() << '\n';
    return 0;
}

// Problems printed to stderr before the rest is only counted, so a broken export of a million
// rows does not flood the terminal.
constexpr std::size_t kMaxWarnings = 100;

int runImport(const TagsCommand& c) {
    const std::string who = "scantag-cli tags import: ";
    rfid::ImportOptions options;
    if (!c.poses.empty()) {
        auto poses = rfid::readPoseLog(c.poses);
        if (!poses) {
            printError(who + poses.error().message);
            return 1;
        }
        auto antennas = rfid::readAntennaConfig(c.antennas);
        if (!antennas) {
            printError(who + antennas.error().message);
            return 1;
        }
        options.track = rfid::RobotTrack{std::move(*poses), std::move(*antennas), c.timeOffsetS};
    }
    std::vector<std::filesystem::path> paths(c.importFiles.begin(), c.importFiles.end());
    auto imported = rfid::importReads(paths, plugins::applicationTagReadImporters(), {}, options);
    if (!imported) {
        printError(who + imported.error().message);
        return 1;
    }
    if (auto st = plugins::applicationExporters().write("tag-csv", {.tags = &imported->tags}, c.out); !st) {
        printError(who + st.error().message);
        return 1;
    }
    for (const auto& f : imported->files) {
        std::string line = f.file.string() + ": " + f.importerId + ": " + std::to_string(f.reads) + " reads, " +
                           std::to_string(f.skipped) + " skipped";
        for (const auto& n : f.notes) line += "; " + n;
        std::cerr << line << '\n';
    }
    std::size_t shown = 0;
    auto warn = [&](const std::string& text) {
        if (shown++ < kMaxWarnings) std::cerr << "warning: " << text << '\n';
    };
    for (const auto& p : imported->problems) warn(p.describe());
    for (const auto& p : imported->positionProblems) warn(p);
    if (shown > kMaxWarnings) std::cerr << "warning: " << shown - kMaxWarnings << " more not shown\n";
    std::size_t placed = 0;
    for (const auto& t : imported->tags) placed += t.position ? 1 : 0;
    std::cerr << c.out << ": " << imported->tags.size() << " tags (" << placed << " with a position)\n";
    return 0;
}

} // namespace

std::shared_ptr<TagsCommand> addTagsCommand(CLI::App& app) {
    auto c = std::make_shared<TagsCommand>();
    c->tags = app.add_subcommand("tags", "RFID tags: encode/decode the user-memory payload, decode EPCs, import reader exports");
    c->tags->require_subcommand(1);

    c->encode = c->tags->add_subcommand("encode", "Print the user-memory payload (hex) for a tag given as flags");
    c->encode->add_option("--element", c->element, "wall, floor, ceiling, opening, molding, column, table, wardrobe, chair, sofa")
        ->required();
    c->encode->add_option("--kind", c->kind, "door|window|closet|hole (opening), door|window|wall (molding), "
                                             "cylinder|square (column), chair, sofa");
    for (int i = 0; i < rfid::kFieldCount - 1; ++i) {
        const auto f = rfid::Field(i);
        c->dimOpts[i] = c->encode->add_option(flagOf(f), c->dims[i], std::string(rfid::columnName(f)));
    }
    c->openingsOpt = c->encode->add_option("--openings", c->openings, "Number of openings in a wall (0..255)");
    c->colourOpt = c->encode->add_option("--colour", c->colour, "Colour as #rrggbb");
    c->encode->add_option("--position", c->position, "Where the tag is stuck: X Y Z in metres")->expected(3);
    c->labelOpt = c->encode->add_option("--label", c->label, "Short UTF-8 label (at most 128 bytes)");

    c->decode = c->tags->add_subcommand("decode", "Print a user-memory payload (hex) as a JSON record");
    c->decode->add_option("hex", c->hex, "Payload bytes in hex")->required();

    c->epc = c->tags->add_subcommand("epc", "Decode a 96-bit EPC (SGTIN, SSCC, SGLN, GRAI, GIAI; others raw) as JSON");
    c->epc->add_option("hex", c->hex, "EPC in hex (24 digits for EPC-96)")->required();

    c->import = c->tags->add_subcommand("import", "Merge reader exports (reader CSV, user-memory log, LLRP capture) "
                                                  "into the canonical tag table");
    c->import->add_option("files", c->importFiles, "Reader exports; the format is detected per file")->required();
    c->import->add_option("--out", c->out, "Tag table to write (canonical CSV)")->required();
    auto* poses = c->import->add_option("--poses", c->poses, "Robot pose log CSV (time_s,x_m,y_m,heading_deg)");
    auto* antennas = c->import->add_option("--antennas", c->antennas, "Antenna mounts CSV (antenna,side,offset_m,height_m,...)");
    auto* offset = c->import->add_option("--time-offset", c->timeOffsetS, "Seconds to add to read times to get pose times");
    poses->needs(antennas);
    antennas->needs(poses);
    offset->needs(poses);
    return c;
}

bool tagsChosen(const TagsCommand& c) { return c.tags && c.tags->parsed(); }

int runTags(const TagsCommand& c) {
    if (c.encode->parsed()) return runEncode(c);
    if (c.decode->parsed()) return runDecode(c);
    if (c.epc->parsed()) return runEpc(c);
    if (c.import->parsed()) return runImport(c);
    return 2;
}

} // namespace scantag::cli
