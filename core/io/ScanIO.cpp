// readScanFile: one read of the file, then the reader chosen by magic bytes first (a PLY renamed
// to .txt still reads) and by extension for formats without magic (PTX).
#include "core/io/ScanIO.h"

#include "core/io/IoSupport.h"

namespace scantag::io {

namespace fs = std::filesystem;
using namespace detail;

namespace {

constexpr std::string_view kScanImport = "scan import";

std::string lowerExtension(const fs::path& file) {
    std::string e = file.extension().string();
    for (char& c : e)
        if (c >= 'A' && c <= 'Z') c = char(c - 'A' + 'a');
    return e;
}

// "ply" alone on the first line; trailing blanks and CR happen in the wild (PDAL's test files).
bool hasPlyMagic(std::string_view b) {
    if (b.substr(0, 3) != "ply") return false;
    for (std::size_t i = 3; i < b.size(); ++i) {
        if (b[i] == '\n') return true;
        if (b[i] != ' ' && b[i] != '\t' && b[i] != '\r') return false;
    }
    return false;
}

// The first bytes, printable, for the "unrecognised format" message.
std::string firstBytes(std::string_view b) {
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

Result<ReadOutcome> readScanBytes(std::string_view bytes, const fs::path& file, const TaskContext& ctx) {
    const std::string ext = lowerExtension(file);
    Result<ReadOutcome> r = [&]() -> Result<ReadOutcome> {
        if (hasPlyMagic(bytes) || ext == ".ply") return parsePly(bytes, file, ctx);
        if (ext == ".ptx") return parsePtx(bytes, file, ctx);
        return fileError(ErrorCode::UnsupportedFormat, kScanImport, file, {},
                         "unrecognised format (extension '" + ext + "', first bytes '" + firstBytes(bytes) +
                             "'; supported: PLY, PTX)");
    }();
    if (!r) return r;
    for (Scan& s : r->scans) {
        s.sourceFile = file;
        if (auto st = s.cloud.validate(std::string(kScanImport) + ": " + file.filename().string() + ": " + s.name); !st)
            return st.error();
    }
    return r;
}

Result<ReadOutcome> readScanFile(const fs::path& file, const TaskContext& ctx) {
    auto bytes = readWholeFile(file, kScanImport);
    if (!bytes) return bytes.error();
    return readScanBytes(bytes->view(), file, ctx);
}

} // namespace scantag::io
