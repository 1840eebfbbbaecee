#include "core/io/IoSupport.h"
#include "core/io/PlyFormat.h"
#include "core/io/TextScanner.h"

#include <cmath>
#include <limits>

namespace scantag::io::detail {

namespace fs = std::filesystem;

std::size_t plyTypeBytes(PlyType t) {
    switch (t) {
    case PlyType::Int8:
    case PlyType::UInt8: return 1;
    case PlyType::Int16:
    case PlyType::UInt16: return 2;
    case PlyType::Int32:
    case PlyType::UInt32:
    case PlyType::Float32: return 4;
    case PlyType::Float64: return 8;
    }
    return 0;
}

bool plyTypeIsInteger(PlyType t) { return t != PlyType::Float32 && t != PlyType::Float64; }

std::optional<PlyType> plyTypeFromName(std::string_view n) {
    if (n == "char" || n == "int8") return PlyType::Int8;
    if (n == "uchar" || n == "uint8") return PlyType::UInt8;
    if (n == "short" || n == "int16") return PlyType::Int16;
    if (n == "ushort" || n == "uint16") return PlyType::UInt16;
    if (n == "int" || n == "int32") return PlyType::Int32;
    if (n == "uint" || n == "uint32") return PlyType::UInt32;
    if (n == "float" || n == "float32") return PlyType::Float32;
    if (n == "double" || n == "float64") return PlyType::Float64;
    return std::nullopt;
}

bool PlyElement::hasLists() const {
    for (const auto& p : props)
        if (p.isList) return true;
    return false;
}

std::size_t PlyElement::minBinaryBytes() const {
    std::size_t n = 0;
    for (const auto& p : props) n += p.isList ? plyTypeBytes(p.countType) : plyTypeBytes(p.type);
    return n;
}

std::size_t PlyElement::minAsciiBytes() const { return 2 * props.size(); }

namespace {

// Splits a header line into its whitespace-separated tokens.
std::vector<std::string_view> splitTokens(std::string_view line) {
    std::vector<std::string_view> out;
    TextScanner sc(line);
    for (;;) {
        auto t = sc.token();
        if (t.empty()) break;
        out.push_back(t);
    }
    return out;
}

bool parseVector3(const std::vector<std::string_view>& tok, std::size_t first, Eigen::Vector3d& out) {
    if (tok.size() != first + 3) return false;
    for (int i = 0; i < 3; ++i)
        if (!TextScanner::toDouble(tok[first + std::size_t(i)], out[i]) || !std::isfinite(out[i])) return false;
    return true;
}

} // namespace

Result<PlyHeader> parsePlyHeader(std::string_view bytes, const fs::path& file) {
    auto bad = [&](std::size_t line, std::string_view what) {
        return fileError(ErrorCode::MalformedFile, kPlyReader, file, line ? "line " + std::to_string(line) : "", what);
    };
    if (bytes.empty()) return bad(0, "file is empty");

    TextScanner sc(bytes);
    {
        const std::string_view first = sc.takeLine();
        const auto tok = splitTokens(first);
        if (tok.size() != 1 || tok[0] != "ply") return bad(1, "missing 'ply' magic at the start of the file");
    }

    PlyHeader h;
    bool haveFormat = false, haveEnd = false;
    while (!sc.atEnd()) {
        const std::size_t lineNo = sc.line();
        const std::string_view line = sc.takeLine();
        const auto tok = splitTokens(line);
        if (tok.empty()) continue;
        const std::string_view key = tok[0];
        if (key == "end_header") {
            haveEnd = true;
            break;
        }
        if (key == "format") {
            if (haveFormat) return bad(lineNo, "second format line");
            if (tok.size() != 3) return bad(lineNo, "format line needs an encoding and a version");
            if (tok[1] == "ascii") h.encoding = PlyEncoding::Ascii;
            else if (tok[1] == "binary_little_endian") h.encoding = PlyEncoding::BinaryLittleEndian;
            else if (tok[1] == "binary_big_endian") h.encoding = PlyEncoding::BinaryBigEndian;
            else return bad(lineNo, "unknown format '" + std::string(tok[1]) + "'");
            haveFormat = true;
        } else if (key == "element") {
            std::int64_t count = -1;
            if (tok.size() != 3 || !TextScanner::toInt64(tok[2], count) || count < 0)
                return bad(lineNo, "element line must be 'element NAME COUNT' with COUNT >= 0");
            PlyElement e;
            e.name = std::string(tok[1]);
            e.count = std::uint64_t(count);
            e.headerLine = lineNo;
            h.elements.push_back(std::move(e));
        } else if (key == "property") {
            if (h.elements.empty()) return bad(lineNo, "property before any element");
            PlyProperty p;
            if (tok.size() == 5 && tok[1] == "list") {
                auto ct = plyTypeFromName(tok[2]);
                auto it = plyTypeFromName(tok[3]);
                if (!ct || !plyTypeIsInteger(*ct)) return bad(lineNo, "list count type '" + std::string(tok[2]) + "' is not an integer type");
                if (!it) return bad(lineNo, "unknown property type '" + std::string(tok[3]) + "'");
                p.isList = true;
                p.countType = *ct;
                p.type = *it;
                p.name = std::string(tok[4]);
            } else if (tok.size() == 3) {
                auto t = plyTypeFromName(tok[1]);
                if (!t) return bad(lineNo, "unknown property type '" + std::string(tok[1]) + "'");
                p.type = *t;
                p.name = std::string(tok[2]);
            } else {
                return bad(lineNo, "property line must be 'property TYPE NAME' or 'property list COUNTTYPE TYPE NAME'");
            }
            h.elements.back().props.push_back(std::move(p));
        } else if (key == "comment") {
            if (tok.size() < 2) continue;
            if (tok[1] == "scantag_grid") {
                std::int64_t rows = 0, cols = 0;
                if (tok.size() != 4 || !TextScanner::toInt64(tok[2], rows) || !TextScanner::toInt64(tok[3], cols) || rows <= 0 ||
                    cols <= 0 || rows * cols > std::numeric_limits<std::int32_t>::max())
                    return bad(lineNo, "scantag_grid needs ROWS COLS, both positive, at most 2^31-1 cells");
                h.grid = std::array<int, 2>{int(rows), int(cols)};
            } else if (tok[1] == "scantag_scanner_origin" || tok[1] == "scantag_origin") {
                Eigen::Vector3d v;
                if (!parseVector3(tok, 2, v)) return bad(lineNo, std::string(tok[1]) + " needs three finite numbers X Y Z");
                (tok[1] == "scantag_origin" ? h.origin : h.scannerOrigin) = v;
            } else if (tok[1] == "scantag_world_from_scan") {
                std::array<double, 16> m{};
                bool ok = tok.size() == 18;
                for (std::size_t i = 0; ok && i < 16; ++i) ok = TextScanner::toDouble(tok[2 + i], m[i]);
                if (!ok) return bad(lineNo, "scantag_world_from_scan needs 16 numbers (row-major 4x4)");
                h.worldFromScan = m;
            }
        } else if (key == "obj_info") {
            continue;
        } else {
            return bad(lineNo, "unknown header keyword '" + std::string(key) + "'");
        }
    }
    if (!haveEnd) return bad(0, "header has no end_header line");
    if (!haveFormat) return bad(0, "header has no format line");
    h.dataOffset = sc.offset();
    h.dataLine = sc.line();

    // Every declared record must fit in what follows the header; checked with saturating
    // arithmetic before anyone allocates for the counts.
    const std::uint64_t available = bytes.size() - h.dataOffset;
    std::uint64_t needed = 0;
    const bool binary = h.encoding != PlyEncoding::Ascii;
    for (const auto& e : h.elements) {
        const std::uint64_t per = binary ? e.minBinaryBytes() : e.minAsciiBytes();
        const std::uint64_t slack = binary ? 0 : 1; // the last ASCII number needs no separator
        if (per == 0) continue;
        const bool overflow = e.count > (std::numeric_limits<std::uint64_t>::max() - needed) / per;
        const std::uint64_t total = overflow ? std::numeric_limits<std::uint64_t>::max() : needed + e.count * per;
        if (overflow || total > available + slack)
            return bad(e.headerLine, "element '" + e.name + "' declares " + std::to_string(e.count) + " records of at least " +
                                         std::to_string(per) + " bytes; with the elements before it that needs " +
                                         (overflow ? std::string("more than 2^64") : std::to_string(total)) +
                                         " bytes after the header, but only " + std::to_string(available) + " follow");
        needed = total;
    }
    return h;
}

} // namespace scantag::io::detail
