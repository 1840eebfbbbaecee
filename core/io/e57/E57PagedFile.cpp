#include "core/io/e57/E57PagedFile.h"

#include "core/io/IoSupport.h"
#include "core/io/e57/E57Crc.h"

#include <cstring>

namespace scantag::io::e57 {

namespace fs = std::filesystem;

namespace {

template <typename T>
T loadLe(const char* p) {
    T v;
    std::memcpy(&v, p, sizeof v); // E57 is little-endian, as are our targets (static_assert in E57Crc.cpp)
    return v;
}

std::string hex32(std::uint32_t v) {
    static const char* digits = "0123456789abcdef";
    std::string s = "0x";
    for (int i = 7; i >= 0; --i) s += digits[(v >> (4 * i)) & 0xF];
    return s;
}

} // namespace

Error PagedFile::error(std::string_view position, std::string_view what, ErrorCode code) const {
    return detail::fileError(code, kReader, file_, position, what);
}

std::string PagedFile::at(std::uint64_t logical) { return "byte " + std::to_string(toPhysical(logical)); }

Result<PagedFile> PagedFile::open(std::string_view bytes, const fs::path& file) {
    PagedFile f;
    f.bytes_ = bytes;
    f.file_ = file;
    if (bytes.size() < 48 || bytes.substr(0, 8) != "ASTM-E57")
        return f.error({}, bytes.size() >= 8 && bytes.substr(0, 8) == "ASTM-E57"
                               ? "file ends inside the 48-byte file header (" + std::to_string(bytes.size()) + " bytes)"
                               : "no ASTM-E57 signature: not an E57 file");
    const char* p = bytes.data();
    FileHeader& h = f.header_;
    h.versionMajor = loadLe<std::uint32_t>(p + 8);
    h.versionMinor = loadLe<std::uint32_t>(p + 12);
    h.filePhysicalLength = loadLe<std::uint64_t>(p + 16);
    h.xmlPhysicalOffset = loadLe<std::uint64_t>(p + 24);
    h.xmlLogicalLength = loadLe<std::uint64_t>(p + 32);
    h.pageSize = loadLe<std::uint64_t>(p + 40);

    if (h.versionMajor != 1)
        return f.error("file header", "format version " + std::to_string(h.versionMajor) + "." + std::to_string(h.versionMinor) +
                                          " is not supported (only 1.x)",
                       ErrorCode::UnsupportedFormat);
    if (h.pageSize != kPageBytes)
        return f.error("file header", "page size " + std::to_string(h.pageSize) + " is not supported (only 1024)",
                       ErrorCode::UnsupportedFormat);
    if (h.filePhysicalLength == 0 || h.filePhysicalLength % kPageBytes != 0)
        return f.error("file header", "physical length " + std::to_string(h.filePhysicalLength) +
                                          " is not a positive multiple of the 1024-byte page size");
    if (h.filePhysicalLength > bytes.size())
        return f.error("file header", "the header says the file has " + std::to_string(h.filePhysicalLength) +
                                          " bytes but only " + std::to_string(bytes.size()) + " are present (truncated?)");
    // Bytes past the stated length are not part of the E57 structure (some tools append padding).
    f.pageCount_ = h.filePhysicalLength / kPageBytes;
    f.verified_.assign(f.pageCount_, 0);
    if (auto s = f.verifyPage(0); !s) return s.error();

    std::uint64_t xmlLogical = 0;
    if (!f.toLogical(h.xmlPhysicalOffset, xmlLogical))
        return f.error("file header", "XML offset " + std::to_string(h.xmlPhysicalOffset) + " lies outside the file's pages");
    if (h.xmlLogicalLength == 0 || h.xmlLogicalLength > f.logicalSize() - xmlLogical)
        return f.error("file header", "XML section of " + std::to_string(h.xmlLogicalLength) + " bytes at byte " +
                                          std::to_string(h.xmlPhysicalOffset) + " does not fit in the file");
    return f;
}

bool PagedFile::toLogical(std::uint64_t physical, std::uint64_t& logical) const {
    const std::uint64_t page = physical / kPageBytes, inPage = physical % kPageBytes;
    if (page >= pageCount_ || inPage >= kPagePayload) return false;
    logical = page * kPagePayload + inPage;
    return true;
}

Status PagedFile::verifyPage(std::uint64_t page) {
    if (verified_[page]) return {};
    const char* p = bytes_.data() + page * kPageBytes;
    const std::uint32_t computed = crc32c(p, kPagePayload);
    const auto* q = reinterpret_cast<const unsigned char*>(p + kPagePayload);
    const std::uint32_t stored = std::uint32_t(q[0]) << 24 | std::uint32_t(q[1]) << 16 | std::uint32_t(q[2]) << 8 | q[3];
    if (computed != stored)
        return error("page " + std::to_string(page), "CRC mismatch (stored " + hex32(stored) + ", computed " + hex32(computed) +
                                                         "): the file is damaged");
    verified_[page] = 1;
    return {};
}

Status PagedFile::read(std::uint64_t logical, std::size_t size, void* out, std::string_view what) {
    if (logical > logicalSize() || size > logicalSize() - logical)
        return error(at(std::min(logical, logicalSize())), std::string(what) + ": " + std::to_string(size) +
                                                               " bytes needed, the file ends first");
    auto* dst = static_cast<char*>(out);
    while (size > 0) {
        const std::uint64_t page = logical / kPagePayload, inPage = logical % kPagePayload;
        if (auto s = verifyPage(page); !s) return s;
        const std::size_t n = std::size_t(std::min<std::uint64_t>(size, kPagePayload - inPage));
        std::memcpy(dst, bytes_.data() + page * kPageBytes + inPage, n);
        dst += n;
        logical += n;
        size -= n;
    }
    return {};
}

} // namespace scantag::io::e57
