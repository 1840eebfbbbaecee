#include "core/io/ImporterRegistry.h"

#include "core/io/IoSupport.h"

#include <cstdio>

namespace scantag::io {

namespace fs = std::filesystem;

namespace {

constexpr std::string_view kScanImport = "scan import";
constexpr std::size_t kHeadBytes = 4096;

// The first bytes, printable, for the "unrecognised format" message.
std::string printable(std::string_view b) {
    std::string out;
    for (char c : b.substr(0, 8)) {
        const auto u = static_cast<unsigned char>(c);
        if (u >= 0x20 && u < 0x7f) {
            out += c;
        } else {
            static const char* hex = "0123456789abcdef";
            out += "\\x";
            out += hex[u >> 4];
            out += hex[u & 15];
        }
    }
    return out;
}

} // namespace

Result<ReadOutcome> ImporterRegistry::finish(Result<ReadOutcome> r, const fs::path& file) const {
    if (!r) return r;
    for (Scan& s : r->scans) {
        s.sourceFile = file;
        if (auto st = s.cloud.validate(std::string(kScanImport) + ": " + file.filename().string() + ": " + s.name); !st)
            return st.error();
    }
    return r;
}

namespace {
Error unsupported(const fs::path& file, std::string_view head, const ImporterRegistry& registry) {
    return detail::fileError(ErrorCode::UnsupportedFormat, kScanImport, file, {},
                             "unrecognised format (extension '" + file.extension().string() + "', first bytes '" +
                                 printable(head) + "'; supported: " + registry.knownNames() + ")");
}
} // namespace

Result<ReadOutcome> ImporterRegistry::readBytes(std::string_view bytes, const fs::path& file, const TaskContext& ctx,
                                                const ParameterSet* params) const {
    const Importer* imp = choose(file, bytes.substr(0, kHeadBytes));
    if (!imp) return unsupported(file, bytes, *this);
    const ParameterSet defaults = imp->parameters();
    return finish(imp->parse(bytes, file, params ? *params : defaults, ctx), file);
}

Result<ReadOutcome> ImporterRegistry::readFile(const fs::path& file, const TaskContext& ctx, const ParameterSet* params) const {
    if (auto st = detail::checkReadableFile(file, kScanImport); !st) return st.error();
    std::string head(kHeadBytes, '\0');
    std::FILE* f = std::fopen(file.c_str(), "rb");
    if (!f) return detail::fileError(ErrorCode::IoError, kScanImport, file, {}, "cannot open for reading");
    head.resize(std::fread(head.data(), 1, head.size(), f));
    std::fclose(f);
    const Importer* imp = choose(file, head);
    if (!imp) return unsupported(file, head, *this);
    const ParameterSet defaults = imp->parameters();
    return finish(imp->read(file, params ? *params : defaults, ctx), file);
}

} // namespace scantag::io
