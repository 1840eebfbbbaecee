#include "core/project/SourceChecksum.h"

#include <bit>
#include <cstdio>
#include <cstring>
#include <memory>
#include <vector>

namespace scantag::project {

namespace {

constexpr std::uint64_t P1 = 11400714785074694791ULL;
constexpr std::uint64_t P2 = 14029467366897019727ULL;
constexpr std::uint64_t P3 = 1609587929392839161ULL;
constexpr std::uint64_t P4 = 9650029242287828579ULL;
constexpr std::uint64_t P5 = 2870177450012600261ULL;

std::uint64_t read64(const std::uint8_t* p) { std::uint64_t v; std::memcpy(&v, p, 8); return v; }
std::uint32_t read32(const std::uint8_t* p) { std::uint32_t v; std::memcpy(&v, p, 4); return v; }
std::uint64_t round(std::uint64_t acc, std::uint64_t in) { return std::rotl(acc + in * P2, 31) * P1; }
std::uint64_t merge(std::uint64_t acc, std::uint64_t v) { return (acc ^ round(0, v)) * P1 + P4; }

static_assert(std::endian::native == std::endian::little, "XXH64 reads little-endian lanes");

// Streaming state, so a large file is hashed through a fixed buffer.
struct Xxh64 {
    std::uint64_t v[4];
    std::uint64_t total = 0;
    std::uint8_t tail[32];
    std::size_t tailSize = 0;
    std::uint64_t seed;

    explicit Xxh64(std::uint64_t s) : v{s + P1 + P2, s + P2, s, s - P1}, seed(s) {}

    void stripe(const std::uint8_t* p) {
        for (int i = 0; i < 4; ++i) v[i] = round(v[i], read64(p + 8 * i));
    }
    void update(const std::uint8_t* p, std::size_t n) {
        total += n;
        if (tailSize) {
            const std::size_t take = std::min(n, 32 - tailSize);
            std::memcpy(tail + tailSize, p, take);
            tailSize += take;
            p += take;
            n -= take;
            if (tailSize < 32) return;
            stripe(tail);
            tailSize = 0;
        }
        for (; n >= 32; p += 32, n -= 32) stripe(p);
        std::memcpy(tail, p, n);
        tailSize = n;
    }
    std::uint64_t digest() const {
        std::uint64_t h = total >= 32 ? merge(merge(merge(merge(std::rotl(v[0], 1) + std::rotl(v[1], 7) +
                                                                     std::rotl(v[2], 12) + std::rotl(v[3], 18),
                                                                 v[0]),
                                                           v[1]),
                                                     v[2]),
                                               v[3])
                                     : seed + P5;
        h += total;
        const std::uint8_t* p = tail;
        std::size_t n = tailSize;
        for (; n >= 8; p += 8, n -= 8) h = std::rotl(h ^ round(0, read64(p)), 27) * P1 + P4;
        if (n >= 4) {
            h = std::rotl(h ^ (std::uint64_t(read32(p)) * P1), 23) * P2 + P3;
            p += 4;
            n -= 4;
        }
        for (; n > 0; ++p, --n) h = std::rotl(h ^ (*p * P5), 11) * P1;
        h ^= h >> 33;
        h *= P2;
        h ^= h >> 29;
        h *= P3;
        h ^= h >> 32;
        return h;
    }
};

struct FileClose { void operator()(std::FILE* f) const { std::fclose(f); } };

} // namespace

std::uint64_t xxh64(const void* data, std::size_t size, std::uint64_t seed) {
    Xxh64 s(seed);
    s.update(static_cast<const std::uint8_t*>(data), size);
    return s.digest();
}

Result<std::string> checksumFile(const std::filesystem::path& file, const TaskContext& ctx) {
    std::error_code ec;
    const auto size = std::filesystem::file_size(file, ec);
    if (ec)
        return Error{std::filesystem::exists(file) ? ErrorCode::IoError : ErrorCode::NotFound,
                     "source checksum: " + file.string() + ": " + ec.message()};
    std::unique_ptr<std::FILE, FileClose> f(std::fopen(file.c_str(), "rb"));
    if (!f) return Error{ErrorCode::IoError, "source checksum: " + file.string() + ": cannot open for reading"};
    Xxh64 s(0);
    std::vector<std::uint8_t> buf(std::size_t(4) << 20);
    std::uint64_t done = 0;
    for (;;) {
        const std::size_t got = std::fread(buf.data(), 1, buf.size(), f.get());
        if (got == 0) break;
        s.update(buf.data(), got);
        done += got;
        if (ctx.cancelled()) return Error{ErrorCode::Cancelled, "source checksum: " + file.string() + ": cancelled"};
        if (size) ctx.report(double(done) / double(size));
    }
    if (std::ferror(f.get())) return Error{ErrorCode::IoError, "source checksum: " + file.string() + ": read failed"};
    char hex[17];
    std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(s.digest()));
    return std::string("xxh64:") + hex;
}

} // namespace scantag::project
