// libFuzzer entry for the LAS reader: any bytes must give a value or an error, never a crash, a
// hang or a huge allocation. Internal errors (caught bugs) abort so the fuzzer records them.
// Most mutations of a header break one of its cross-checks (version, sizes, offsets, the point
// count against the bytes present), so each input runs again with those fields repaired to agree,
// which lets mutations of the scales, bounds, VLRs and records reach the point decoder.
#include "core/io/LasIO.h"
#include "core/io/las/LasFormat.h"

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string>
#include <string_view>

namespace {

using namespace scantag::io::las;

template <class T>
void store(std::string& b, std::size_t at, T v) {
    std::memcpy(b.data() + at, &v, sizeof v); // little-endian, as LAS and this machine are
}

// The header fields that must agree with each other and with the file's size, made to agree.
bool repairHeader(std::string& b) {
    if (b.size() < kHeaderSize12 || b.compare(0, 4, "LASF") != 0) return false;
    const std::string before = b;
    b[24] = 1;
    b[25] = char(std::uint8_t(b[25]) % 5);
    const int minor = b[25];
    const std::size_t need = minor <= 2 ? kHeaderSize12 : minor == 3 ? kHeaderSize13 : kHeaderSize14;
    if (b.size() < need) return false;
    const std::uint8_t format = std::uint8_t(std::uint8_t(b[104]) & 0x3F) % (kMaxPointFormat + 1);
    b[104] = char(format);
    std::uint16_t headerSize = loadLe<std::uint16_t>(b.data() + 94);
    if (headerSize < need || headerSize > b.size()) headerSize = std::uint16_t(need);
    store(b, 94, headerSize);
    std::uint32_t offset = loadLe<std::uint32_t>(b.data() + 96);
    if (offset < headerSize || offset > b.size()) offset = headerSize;
    store(b, 96, offset);
    std::uint16_t record = loadLe<std::uint16_t>(b.data() + 105);
    record = std::max(record, kPointFormats[format].minRecordBytes);
    store(b, 105, record);
    const std::uint64_t present = (b.size() - offset) / record;
    store(b, 107, std::uint32_t(std::min<std::uint64_t>(present, loadLe<std::uint32_t>(b.data() + 107))));
    if (minor >= 4) store(b, 247, std::min<std::uint64_t>(present, loadLe<std::uint64_t>(b.data() + 247)));
    return b != before;
}

void check(std::string_view bytes, const scantag::TaskContext& ctx) {
    auto r = scantag::io::parseLasBytes(bytes, "fuzz.las", ctx);
    if (!r.ok()) {
        if (r.error().code == scantag::ErrorCode::Internal) std::abort();
        return;
    }
    for (const auto& scan : r.value().scans)
        if (!scan.cloud.validate("fuzz").ok()) std::abort();
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view bytes(reinterpret_cast<const char*>(data), size);
    // With a log sink, as the GUI and CLI read: the warnings' own code runs too.
    scantag::TaskContext ctx;
    ctx.log = [](scantag::LogLevel, std::string_view message) {
        if (message.empty()) std::abort();
    };
    (void)scantag::io::parseLasBytes(bytes, "fuzz.laz", ctx); // the LAZ path refuses with its own message
    check(bytes, ctx);
    std::string repaired(bytes);
    if (repairHeader(repaired)) check(repaired, ctx);
    return 0;
}
