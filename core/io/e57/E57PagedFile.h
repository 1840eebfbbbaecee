#pragma once
// Private to the E57 reader: the file header and the paged physical layout of ASTM E2807.
// Every physical page is 1024 bytes: 1020 bytes of payload ("logical" bytes) then a CRC-32C of
// them, stored big-endian. Offsets inside the XML are physical; sections are contiguous in the
// logical byte stream. Every page is checksummed the first time any byte of it is read; a mismatch
// is an error naming the page. Not thread-safe (it caches which pages were verified).
#include "core/base/Result.h"

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace scantag::io::e57 {

inline constexpr std::string_view kReader = "E57 reader";
inline constexpr std::uint64_t kPageBytes = 1024;
inline constexpr std::uint64_t kPagePayload = 1020;

struct FileHeader {
    std::uint32_t versionMajor = 0;
    std::uint32_t versionMinor = 0;
    std::uint64_t filePhysicalLength = 0;
    std::uint64_t xmlPhysicalOffset = 0;
    std::uint64_t xmlLogicalLength = 0;
    std::uint64_t pageSize = 0;
};

class PagedFile {
public:
    // Checks the signature, the header fields against the bytes present and page 0's CRC.
    // `bytes` must outlive the PagedFile.
    static Result<PagedFile> open(std::string_view bytes, const std::filesystem::path& file);

    const FileHeader& header() const { return header_; }
    const std::filesystem::path& file() const { return file_; }
    std::uint64_t logicalSize() const { return pageCount_ * kPagePayload; }

    // Logical offset of a physical one; false if it points into a page's CRC or past the end.
    bool toLogical(std::uint64_t physical, std::uint64_t& logical) const;
    static std::uint64_t toPhysical(std::uint64_t logical) {
        return logical / kPagePayload * kPageBytes + logical % kPagePayload;
    }

    // Copies `size` logical bytes starting at logical offset `logical` into out[0..size).
    // MalformedFile if the range passes the end of the file or a page fails its CRC; `what` names
    // the structure being read, for the message.
    Status read(std::uint64_t logical, std::size_t size, void* out, std::string_view what);

    // "E57 reader: hall.e57: <position>: <what>".
    Error error(std::string_view position, std::string_view what, ErrorCode code = ErrorCode::MalformedFile) const;
    // "byte N" for a logical offset (shown as the physical offset, which a hex viewer understands).
    static std::string at(std::uint64_t logical);

private:
    Status verifyPage(std::uint64_t page);

    std::string_view bytes_;
    std::filesystem::path file_;
    FileHeader header_;
    std::uint64_t pageCount_ = 0;
    std::vector<std::uint8_t> verified_;
};

} // namespace scantag::io::e57
