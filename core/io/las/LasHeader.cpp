// LAS public header, VLR and EVLR layout checks. Every count and offset in the header is
// untrusted: each is checked against the bytes actually present before it is used, and walks over
// VLRs advance by at least a record header per step, so a garbage count cannot make us loop long.
#include "core/io/las/LasHeader.h"

#include "core/io/IoSupport.h"
#include "core/io/LasIO.h"
#include "core/io/las/LasFormat.h"

#include <cmath>
#include <cstdio>

namespace scantag::io::las {

namespace fs = std::filesystem;
using detail::fileError;

namespace {

std::string num(std::uint64_t v) { return std::to_string(v); }

bool hasLazExtension(const fs::path& file) {
    std::string ext = file.extension().string();
    for (char& c : ext)
        if (c >= 'A' && c <= 'Z') c = char(c - 'A' + 'a');
    return ext == ".laz";
}

// VLR / EVLR user ids are NUL-padded 16-byte fields.
std::string_view userId(const char* p) {
    std::size_t n = 0;
    while (n < 16 && p[n] != '\0') ++n;
    return {p, n};
}

struct HeaderParser {
    std::string_view bytes;
    const fs::path& file;
    const TaskContext& ctx;

    Error fail(ErrorCode code, std::string_view position, std::string_view what) const {
        return fileError(code, kLasReader, file, position, what);
    }
    Error laz(std::string_view why) const {
        return fail(ErrorCode::UnsupportedFormat, {}, "compressed LAS (LAZ) is not supported (" + std::string(why) + ")");
    }
    void warn(std::string_view position, std::string_view what) const {
        ctx.warn(std::string(kLasReader) + ": " + file.filename().string() + ": " + std::string(position) + ": " + std::string(what));
    }
    template <typename T>
    T at(std::size_t pos) const { return loadLe<T>(bytes.data() + pos); }

    Status checkScales(const LasHeader& h) const {
        for (int k = 0; k < 3; ++k) {
            const char axis = "xyz"[k];
            if (!std::isfinite(h.scale[k]) || h.scale[k] == 0)
                return fail(ErrorCode::MalformedFile, "header", std::string(1, axis) + " scale factor " + std::to_string(h.scale[k]) +
                                                                    " is not a finite non-zero number");
            if (!std::isfinite(h.offset[k]))
                return fail(ErrorCode::MalformedFile, "header", std::string(1, axis) + " offset is not a finite number");
        }
        return {};
    }

    // VLRs sit between the header and the point data; all of them must fit there.
    Status walkVlrs(const LasHeader& h) const {
        std::size_t pos = h.headerSize;
        const std::size_t end = h.pointDataOffset;
        for (std::uint32_t i = 0; i < h.vlrCount; ++i) {
            const std::string where = "VLR " + num(i + 1) + " of " + num(h.vlrCount) + " (byte " + num(pos) + ")";
            if (end - pos < kVlrHeaderBytes)
                return fail(ErrorCode::MalformedFile, where,
                            "its 54-byte record header would run past the point data offset " + num(end) +
                                (i > 0 ? "; the header's VLR count " + num(h.vlrCount) + " is larger than the " + num(i) +
                                             " VLRs that fit"
                                       : "; no VLR fits before the point data"));
            const std::size_t length = at<std::uint16_t>(pos + 20);
            if (userId(bytes.data() + pos + 2) == "laszip encoded") return laz("VLR " + num(i + 1) + " is a laszip VLR");
            if (end - pos - kVlrHeaderBytes < length)
                return fail(ErrorCode::MalformedFile, where,
                            "its " + num(length) + " bytes of data run past the point data offset " + num(end));
            pos += kVlrHeaderBytes + length;
        }
        return {};
    }

    // EVLRs follow the points. We never need their content, so a damaged EVLR area costs a
    // warning, not the scan.
    void walkEvlrs(const LasHeader& h) const {
        const std::uint64_t start = at<std::uint64_t>(235);
        const std::uint32_t count = at<std::uint32_t>(243);
        if (count == 0) return;
        const std::uint64_t pointsEnd = std::uint64_t(h.pointDataOffset) + h.pointCount * h.recordLength;
        if (start < pointsEnd) {
            warn("header", "EVLRs start at byte " + num(start) + ", inside the point data (which ends at byte " + num(pointsEnd) +
                               "); ignored");
            return;
        }
        std::uint64_t pos = start;
        for (std::uint32_t i = 0; i < count; ++i) {
            const std::string where = "EVLR " + num(i + 1) + " of " + num(count) + " (byte " + num(pos) + ")";
            if (pos > bytes.size() || bytes.size() - pos < kEvlrHeaderBytes) {
                warn(where, "its record header does not fit the file (" + num(bytes.size()) + " bytes); ignored");
                return;
            }
            const std::uint64_t length = at<std::uint64_t>(std::size_t(pos) + 20);
            if (length > bytes.size() - pos - kEvlrHeaderBytes) {
                warn(where, "its " + num(length) + " bytes of data run past the end of the file (" + num(bytes.size()) +
                                " bytes); ignored");
                return;
            }
            pos += kEvlrHeaderBytes + length;
        }
    }

    Result<std::uint64_t> pointCount(const LasHeader& h) const {
        const std::uint64_t legacy = at<std::uint32_t>(107);
        if (h.versionMinor < 4) return legacy;
        const std::uint64_t wide = at<std::uint64_t>(247);
        if (wide == 0 && legacy != 0) {
            warn("header", "the 64-bit point count is 0 but the legacy count is " + num(legacy) + "; using the legacy count");
            return legacy;
        }
        if (legacy != 0 && legacy != wide)
            warn("header", "the legacy point count " + num(legacy) + " differs from the 64-bit count " + num(wide) +
                               "; using the 64-bit count");
        return wide;
    }

    Result<LasHeader> parse() const {
        if (!looksLikeLas(bytes)) return fail(ErrorCode::MalformedFile, {}, "not a LAS file: it does not start with \"LASF\"");
        if (hasLazExtension(file)) return laz(".laz file name");
        if (bytes.size() < kHeaderSize12)
            return fail(ErrorCode::MalformedFile, "header",
                        "the file ends at byte " + num(bytes.size()) + ", inside the 227-byte LAS header");
        LasHeader h;
        const int major = std::uint8_t(bytes[24]);
        h.versionMinor = std::uint8_t(bytes[25]);
        if (major != 1 || h.versionMinor > 4)
            return fail(ErrorCode::UnsupportedFormat, "header",
                        "LAS version " + num(std::uint64_t(major)) + "." + num(std::uint64_t(h.versionMinor)) +
                            " is not supported (1.0 to 1.4 are)");
        const std::uint8_t formatByte = std::uint8_t(bytes[104]);
        // Bit 7 marks LASzip compression, bit 6 the LAS 1.4 LASzip variant; either way the records
        // are not the plain layout.
        if (formatByte & 0xC0) {
            char hex[8];
            std::snprintf(hex, sizeof hex, "0x%02X", unsigned(formatByte));
            return laz(std::string("point format byte ") + hex + " has a compression bit set");
        }
        const std::size_t need = h.versionMinor <= 2 ? kHeaderSize12 : h.versionMinor == 3 ? kHeaderSize13 : kHeaderSize14;
        h.headerSize = at<std::uint16_t>(94);
        if (h.headerSize < need)
            return fail(ErrorCode::MalformedFile, "header",
                        "header size " + num(h.headerSize) + " is smaller than the " + num(need) + " bytes of a LAS 1." +
                            num(std::uint64_t(h.versionMinor)) + " header");
        if (h.headerSize > bytes.size())
            return fail(ErrorCode::MalformedFile, "header",
                        "header size " + num(h.headerSize) + " is larger than the file (" + num(bytes.size()) + " bytes)");
        h.pointDataOffset = at<std::uint32_t>(96);
        h.vlrCount = at<std::uint32_t>(100);
        h.pointFormat = formatByte;
        h.recordLength = at<std::uint16_t>(105);
        if (h.pointFormat > kMaxPointFormat)
            return fail(ErrorCode::UnsupportedFormat, "header",
                        "point format " + num(std::uint64_t(h.pointFormat)) + " is not defined (LAS has 0 to 10)");
        const std::uint16_t minRecord = kPointFormats[std::size_t(h.pointFormat)].minRecordBytes;
        if (h.recordLength < minRecord)
            return fail(ErrorCode::MalformedFile, "header",
                        "point record length " + num(h.recordLength) + " is shorter than the " + num(minRecord) +
                            " bytes point format " + num(std::uint64_t(h.pointFormat)) + " needs");
        if (h.pointDataOffset < h.headerSize)
            return fail(ErrorCode::MalformedFile, "header",
                        "point data offset " + num(h.pointDataOffset) + " is inside the header (" + num(h.headerSize) + " bytes)");
        if (h.pointDataOffset > bytes.size())
            return fail(ErrorCode::MalformedFile, "header",
                        "point data offset " + num(h.pointDataOffset) + " is past the end of the file (" + num(bytes.size()) +
                            " bytes)");
        for (int k = 0; k < 3; ++k) {
            h.scale[k] = at<double>(131 + 8 * std::size_t(k));
            h.offset[k] = at<double>(155 + 8 * std::size_t(k));
            h.boundsMax[k] = at<double>(179 + 16 * std::size_t(k));
            h.boundsMin[k] = at<double>(187 + 16 * std::size_t(k));
        }
        if (auto s = checkScales(h); !s) return s.error();
        if (auto s = walkVlrs(h); !s) return s.error();

        auto count = pointCount(h);
        if (!count) return count.error();
        h.pointCount = count.value();
        // The allocation that follows is sized from this count, so it must be backed by bytes.
        const std::uint64_t present = (bytes.size() - h.pointDataOffset) / h.recordLength;
        if (h.pointCount > present)
            return fail(ErrorCode::MalformedFile,
                        "point record " + num(present + 1) + " of " + num(h.pointCount) + " (byte " +
                            num(h.pointDataOffset + present * h.recordLength) + ")",
                        "the file ends at byte " + num(bytes.size()) + ": the header declares " + num(h.pointCount) +
                            " points of " + num(h.recordLength) + " bytes, only " + num(present) + " are present");
        if (h.versionMinor >= 4) walkEvlrs(h);
        return h;
    }
};

} // namespace

std::string LasHeader::formatName() const {
    return "las-1." + std::to_string(versionMinor) + "-pf" + std::to_string(pointFormat);
}

Result<LasHeader> parseLasHeader(std::string_view bytes, const fs::path& file, const TaskContext& ctx) {
    return HeaderParser{bytes, file, ctx}.parse();
}

} // namespace scantag::io::las
