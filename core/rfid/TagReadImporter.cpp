#include "core/rfid/TagReadImporter.h"

#include "core/base/FileIO.h"
#include "core/rfid/LlrpReader.h"
#include "core/rfid/ReaderCsv.h"

#include <algorithm>

namespace scantag::rfid {

namespace fs = std::filesystem;

namespace {

constexpr std::string_view kTagImport = "tag import";
constexpr std::size_t kHeadBytes = 4096;

// The extension adds a little, so that of two importers that both recognise the content, the one
// whose extension matches wins; alone it never makes a file readable.
double withExtension(const FormatInfo& info, const fs::path& file, double content) {
    if (content <= 0) return 0;
    return std::min(1.0, content + 0.1 * extensionConfidence(info, file));
}

std::unique_ptr<TagReadImporter> readerCsv(ReaderCsvMode mode) {
    const bool reads = mode == ReaderCsvMode::Reads;
    FormatInfo info{reads ? "rfid-reader-csv" : "rfid-user-memory-log",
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
    FormatInfo info{"rfid-llrp", "LLRP capture (RO_ACCESS_REPORT messages)", "1.0", {"bin", "llrp"}};
    return std::make_unique<FunctionTagReadImporter>(
        info, [info](const fs::path& f, std::string_view head) { return withExtension(info, f, llrpConfidence(f, head)); },
        [](std::string_view bytes, const fs::path& f, const TaskContext& ctx) { return parseLlrpCapture(bytes, f, ctx); });
}

} // namespace

Result<ReadLog> TagReadImporterRegistry::readBytes(std::string_view bytes, const fs::path& file, const TaskContext& ctx,
                                                   const TagReadImporter** chosen) const {
    const TagReadImporter* imp = choose(file, bytes.substr(0, kHeadBytes));
    if (chosen) *chosen = imp;
    if (!imp)
        return fileError(ErrorCode::UnsupportedFormat, kTagImport, file, {},
                         "not a reader export this build knows (supported: " + knownNames() + ")");
    return imp->parse(bytes, file, ctx);
}

Result<ReadLog> TagReadImporterRegistry::readFile(const fs::path& file, const TaskContext& ctx,
                                                  const TagReadImporter** chosen) const {
    auto bytes = readWholeFile(file, kTagImport);
    if (!bytes) return bytes.error();
    return readBytes(bytes->view(), file, ctx, chosen);
}

std::vector<std::unique_ptr<TagReadImporter>> builtinTagReadImporters() {
    std::vector<std::unique_ptr<TagReadImporter>> out;
    out.push_back(readerCsv(ReaderCsvMode::Reads));
    out.push_back(readerCsv(ReaderCsvMode::UserMemory));
    out.push_back(llrp());
    return out;
}

std::unique_ptr<TagReadImporter> makeBuiltinTagReadImporter(const std::string& id) {
    return takeById(builtinTagReadImporters(), id);
}

std::string ReadProblem::describe() const {
    std::string s = file;
    if (line > 0) s += ": line " + std::to_string(line);
    else if (byte >= 0) s += ": byte " + std::to_string(byte);
    return s + ": " + problem;
}

} // namespace scantag::rfid
