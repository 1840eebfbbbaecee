#include "core/rfid/TagReadImporter.h"

#include "core/io/IoSupport.h"
#include "core/rfid/LlrpReader.h"
#include "core/rfid/ReaderCsv.h"

#include <algorithm>
#include <cstdio>

namespace scantag::rfid {

namespace fs = std::filesystem;

namespace {

constexpr std::string_view kTagImport = "tag import";
constexpr std::size_t kHeadBytes = 4096;

// The extension adds a little, so that of two importers that both recognise the content, the one
// whose extension matches wins; alone it never makes a file readable.
double withExtension(const io::FormatInfo& info, const fs::path& file, double content) {
    if (content <= 0) return 0;
    return std::min(1.0, content + 0.1 * io::extensionConfidence(info, file));
}

std::unique_ptr<TagReadImporter> readerCsv(ReaderCsvMode mode) {
    const bool reads = mode == ReaderCsvMode::Reads;
    io::FormatInfo info{reads ? "rfid-reader-csv" : "rfid-user-memory-log",
                        reads ? "RFID reader export (CSV)" : "RFID user-memory log (CSV with hex user memory)", "1.0",
                        {"csv", "tsv", "txt", "log"}};
    return std::make_unique<FunctionTagReadImporter>(
        info,
        [info, mode](const fs::path& f, std::string_view head) {
            return withExtension(info, f, readerCsvConfidence(f, head, mode));
        },
        [mode](std::string_view bytes, const fs::path& f, const TaskContext& ctx) {
            return parseReaderCsv(bytes, f, mode, ctx);
        });
}

std::unique_ptr<TagReadImporter> llrp() {
    io::FormatInfo info{"rfid-llrp", "LLRP capture (RO_ACCESS_REPORT messages)", "1.0", {"bin", "llrp"}};
    return std::make_unique<FunctionTagReadImporter>(
        info, [info](const fs::path& f, std::string_view head) { return withExtension(info, f, llrpConfidence(f, head)); },
        [](std::string_view bytes, const fs::path& f, const TaskContext& ctx) { return parseLlrpCapture(bytes, f, ctx); });
}

} // namespace

Status TagReadImporterRegistry::add(std::unique_ptr<TagReadImporter> importer) {
    if (!importer) return makeError(ErrorCode::InvalidArgument, "tag-read importers: null importer");
    if (find(importer->info().id))
        return makeError(ErrorCode::InvalidArgument,
                         "tag-read importers: a second importer with id '" + importer->info().id + "'");
    importers_.push_back(std::move(importer));
    return {};
}

const TagReadImporter* TagReadImporterRegistry::find(const std::string& id) const {
    for (const auto& i : importers_)
        if (i->info().id == id) return i.get();
    return nullptr;
}

const TagReadImporter* TagReadImporterRegistry::choose(const fs::path& file, std::string_view head) const {
    const TagReadImporter* best = nullptr;
    double bestScore = 0;
    for (const auto& i : importers_) {
        const double c = i->confidence(file, head);
        if (c > bestScore) { best = i.get(); bestScore = c; }
    }
    return best;
}

Result<ReadLog> TagReadImporterRegistry::readBytes(std::string_view bytes, const fs::path& file, const TaskContext& ctx,
                                                   const TagReadImporter** chosen) const {
    const TagReadImporter* imp = choose(file, bytes.substr(0, kHeadBytes));
    if (chosen) *chosen = imp;
    if (!imp) {
        std::string known;
        for (const auto& i : importers_) known += (known.empty() ? "" : ", ") + i->info().name;
        return io::detail::fileError(ErrorCode::UnsupportedFormat, kTagImport, file, {},
                                     "not a reader export this build knows (supported: " +
                                         (known.empty() ? std::string("none loaded") : known) + ")");
    }
    return imp->parse(bytes, file, ctx);
}

Result<ReadLog> TagReadImporterRegistry::readFile(const fs::path& file, const TaskContext& ctx,
                                                  const TagReadImporter** chosen) const {
    auto bytes = io::detail::readWholeFile(file, kTagImport);
    if (!bytes) return bytes.error();
    return readBytes(bytes->view(), file, ctx, chosen);
}

std::string TagReadImporterRegistry::fileDialogFilter() const {
    std::vector<std::string> allGlobs;
    std::string each;
    for (const auto& i : importers_) {
        std::string globs;
        for (const auto& e : i->info().extensions) {
            globs += (globs.empty() ? "*." : " *.") + e;
            if (std::find(allGlobs.begin(), allGlobs.end(), "*." + e) == allGlobs.end()) allGlobs.push_back("*." + e);
        }
        each += ";;" + i->info().name + " (" + globs + ")";
    }
    std::string all;
    for (const auto& g : allGlobs) all += (all.empty() ? "" : " ") + g;
    return "Reader exports (" + all + ")" + each + ";;All files (*)";
}

std::vector<std::unique_ptr<TagReadImporter>> builtinTagReadImporters() {
    std::vector<std::unique_ptr<TagReadImporter>> out;
    out.push_back(readerCsv(ReaderCsvMode::Reads));
    out.push_back(readerCsv(ReaderCsvMode::UserMemory));
    out.push_back(llrp());
    return out;
}

std::unique_ptr<TagReadImporter> makeBuiltinTagReadImporter(const std::string& id) {
    for (auto& i : builtinTagReadImporters())
        if (i->info().id == id) return std::move(i);
    return nullptr;
}

std::string ReadProblem::describe() const {
    std::string s = file;
    if (line > 0) s += ": line " + std::to_string(line);
    else if (byte >= 0) s += ": byte " + std::to_string(byte);
    return s + ": " + problem;
}

} // namespace scantag::rfid
