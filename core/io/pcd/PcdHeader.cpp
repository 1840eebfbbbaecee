// PCD header parsing. PCL's own reader is lenient about order but strict about consistency (SIZE,
// TYPE and COUNT must each give one entry per field); we follow that and additionally bound every
// number, since the header is the untrusted part that sizes everything after it.
#include "core/io/pcd/PcdHeader.h"

#include "core/io/IoSupport.h"
#include "core/io/TextScanner.h"

#include <cmath>
#include <limits>

namespace scantag::io::pcd {

namespace fs = std::filesystem;
using detail::fileError;
using detail::TextScanner;

namespace {

// A point record wider than this is not a point cloud (PCL's widest descriptors, SHOT1344, are
// 1344 floats); it also keeps recordBytes * points arithmetic far from overflow.
constexpr std::uint64_t kMaxCountPerField = 1u << 16;
constexpr std::size_t kMaxFields = 4096;

std::string lower(std::string_view s) {
    std::string out(s);
    for (char& c : out)
        if (c >= 'A' && c <= 'Z') c = char(c - 'A' + 'a');
    return out;
}

class HeaderParser {
public:
    HeaderParser(std::string_view bytes, const fs::path& file) : bytes_(bytes), file_(file) {}

    Result<PcdHeader> run() {
        if (bytes_.empty()) return bad(0, "file is empty");
        TextScanner sc(bytes_);
        bool haveFields = false, haveSize = false, haveType = false, haveWidth = false, havePoints = false, haveCount = false;
        std::vector<int> sizes, counts;
        std::vector<char> types;
        std::size_t sizeLine = 0, typeLine = 0, countLine = 0, widthLine = 0;
        while (!sc.atEnd()) {
            const std::size_t lineNo = sc.line();
            std::string_view line = sc.takeLine();
            TextScanner ls(line, lineNo);
            const std::string_view key = ls.token();
            if (key.empty()) continue;
            if (key.front() == '#') continue;
            std::vector<std::string_view> args;
            for (std::string_view t = ls.token(); !t.empty(); t = ls.token()) {
                if (args.size() > kMaxFields) return bad(lineNo, "more than " + std::to_string(kMaxFields) + " entries");
                args.push_back(t);
            }
            if (key == "VERSION") {
                continue; // 0.5 .. 0.7 differ only in which lines are optional, handled by the defaults
            } else if (key == "FIELDS" || key == "COLUMNS") {
                if (args.empty()) return bad(lineNo, "FIELDS lists no field");
                h_.fields.clear();
                for (std::string_view a : args) h_.fields.push_back(PcdField{lower(a), 'F', 4, 1, 0});
                h_.fieldsLine = lineNo;
                haveFields = true;
            } else if (key == "SIZE") {
                sizes.clear();
                for (std::string_view a : args) {
                    std::int64_t v = 0;
                    if (!TextScanner::toInt64(a, v) || !(v == 1 || v == 2 || v == 4 || v == 8))
                        return bad(lineNo, "SIZE entry '" + clip(a) + "' is not 1, 2, 4 or 8");
                    sizes.push_back(int(v));
                }
                sizeLine = lineNo;
                haveSize = true;
            } else if (key == "TYPE") {
                types.clear();
                for (std::string_view a : args) {
                    if (a.size() != 1 || (a[0] != 'F' && a[0] != 'U' && a[0] != 'I'))
                        return bad(lineNo, "TYPE entry '" + clip(a) + "' is not F, U or I");
                    types.push_back(a[0]);
                }
                typeLine = lineNo;
                haveType = true;
            } else if (key == "COUNT") {
                counts.clear();
                for (std::string_view a : args) {
                    std::int64_t v = 0;
                    if (!TextScanner::toInt64(a, v) || v < 1 || std::uint64_t(v) > kMaxCountPerField)
                        return bad(lineNo, "COUNT entry '" + clip(a) + "' is not an integer in 1.." + std::to_string(kMaxCountPerField));
                    counts.push_back(int(v));
                }
                countLine = lineNo;
                haveCount = true;
            } else if (key == "WIDTH" || key == "HEIGHT" || key == "POINTS") {
                if (args.size() != 1) return bad(lineNo, std::string(key) + " takes one number, got " + std::to_string(args.size()));
                std::int64_t v = 0;
                if (!TextScanner::toInt64(args[0], v) || v < 0)
                    return bad(lineNo, std::string(key) + " '" + clip(args[0]) + "' is not a non-negative integer");
                if (key == "WIDTH") {
                    h_.width = std::uint64_t(v);
                    widthLine = lineNo;
                    haveWidth = true;
                } else if (key == "HEIGHT") {
                    h_.height = std::uint64_t(v);
                } else {
                    h_.points = std::uint64_t(v);
                    h_.pointsLine = lineNo;
                    havePoints = true;
                }
            } else if (key == "VIEWPOINT") {
                if (args.size() != 7) return bad(lineNo, "VIEWPOINT takes 7 numbers (tx ty tz qw qx qy qz), got " + std::to_string(args.size()));
                for (std::size_t i = 0; i < 7; ++i)
                    if (!TextScanner::toDouble(args[i], h_.viewpoint[i]) || !std::isfinite(h_.viewpoint[i]))
                        return bad(lineNo, "VIEWPOINT entry '" + clip(args[i]) + "' is not a finite number");
                h_.viewpointLine = lineNo;
            } else if (key == "DATA") {
                if (args.size() != 1) return bad(lineNo, "DATA takes one word (ascii, binary or binary_compressed)");
                const std::string enc = lower(args[0]);
                if (enc == "ascii") h_.encoding = PcdEncoding::Ascii;
                else if (enc == "binary") h_.encoding = PcdEncoding::Binary;
                else if (enc == "binary_compressed") h_.encoding = PcdEncoding::BinaryCompressed;
                else return bad(lineNo, "DATA '" + clip(args[0]) + "' is not ascii, binary or binary_compressed");
                h_.dataOffset = sc.offset();
                h_.dataLine = lineNo + 1;
                if (!haveFields) return bad(lineNo, "header has no FIELDS line before DATA");
                if (!haveSize) return bad(lineNo, "header has no SIZE line before DATA");
                if (!haveType) return bad(lineNo, "header has no TYPE line before DATA");
                if (!haveWidth) return bad(lineNo, "header has no WIDTH line before DATA");
                return finish(sizes, types, counts, haveCount, havePoints, sizeLine, typeLine, countLine, widthLine);
            } else {
                return bad(lineNo, "'" + clip(key) + "' is not a PCD header keyword (VERSION FIELDS SIZE TYPE COUNT WIDTH HEIGHT VIEWPOINT POINTS DATA)" +
                                       (lineNo == 1 ? "; the file has no PCD header" : ""));
            }
        }
        return bad(sc.line(), "file ends before the header's DATA line");
    }

private:
    Error bad(std::size_t line, std::string_view what) const {
        return fileError(ErrorCode::MalformedFile, kPcdReader, file_, line ? "line " + std::to_string(line) : "", what);
    }
    static std::string clip(std::string_view s) { return std::string(s.substr(0, 40)); }

    Result<PcdHeader> finish(const std::vector<int>& sizes, const std::vector<char>& types, const std::vector<int>& counts, bool haveCount,
                             bool havePoints, std::size_t sizeLine, std::size_t typeLine, std::size_t countLine, std::size_t widthLine) {
        const std::size_t n = h_.fields.size();
        auto mismatch = [&](std::size_t line, std::string_view what, std::size_t got) {
            return bad(line, std::string(what) + " has " + std::to_string(got) + " entries for the " + std::to_string(n) + " FIELDS (line " +
                                 std::to_string(h_.fieldsLine) + ")");
        };
        if (sizes.size() != n) return mismatch(sizeLine, "SIZE", sizes.size());
        if (types.size() != n) return mismatch(typeLine, "TYPE", types.size());
        if (haveCount && counts.size() != n) return mismatch(countLine, "COUNT", counts.size());
        std::size_t offset = 0, tokens = 0;
        for (std::size_t i = 0; i < n; ++i) {
            PcdField& f = h_.fields[i];
            f.size = sizes[i];
            f.type = types[i];
            f.count = haveCount ? counts[i] : 1;
            if (f.type == 'F' && f.size != 4 && f.size != 8)
                return fileError(ErrorCode::UnsupportedFormat, kPcdReader, file_, "line " + std::to_string(typeLine),
                                 "field '" + f.name + "' is a " + std::to_string(f.size) + "-byte float; only 4 and 8 are supported");
            f.offset = offset;
            offset += f.bytes();
            tokens += std::size_t(f.count);
        }
        h_.recordBytes = offset;
        h_.tokensPerPoint = tokens;
        if (h_.height == 0) return bad(widthLine, "HEIGHT is 0");
        const std::uint64_t cells = h_.width * h_.height; // both < 2^63 but bounded below before use
        if (h_.width > std::uint64_t(std::numeric_limits<std::int32_t>::max()) ||
            h_.height > std::uint64_t(std::numeric_limits<std::int32_t>::max()) ||
            cells > std::uint64_t(std::numeric_limits<std::int32_t>::max()))
            return bad(widthLine, "WIDTH x HEIGHT = " + std::to_string(h_.width) + " x " + std::to_string(h_.height) +
                                      " is more than 2^31-1 points");
        if (!havePoints) {
            h_.points = cells;
        } else if (h_.points != cells) {
            return bad(h_.pointsLine, "POINTS " + std::to_string(h_.points) + " differs from WIDTH x HEIGHT = " + std::to_string(cells));
        }
        const auto& v = h_.viewpoint;
        if (v[3] == 0 && v[4] == 0 && v[5] == 0 && v[6] == 0) return bad(h_.viewpointLine, "VIEWPOINT quaternion is zero");
        return std::move(h_);
    }

    std::string_view bytes_;
    const fs::path& file_;
    PcdHeader h_;
};

} // namespace

int PcdHeader::find(std::string_view lowerName) const {
    for (std::size_t i = 0; i < fields.size(); ++i)
        if (fields[i].name == lowerName) return int(i);
    return -1;
}

Result<PcdHeader> parsePcdHeader(std::string_view bytes, const fs::path& file) { return HeaderParser(bytes, file).run(); }

} // namespace scantag::io::pcd
