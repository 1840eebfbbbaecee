#include "core/rfid/LlrpReader.h"

#include "core/rfid/HexBytes.h"
#include "core/rfid/TagPayload.h"

#include <limits>
#include <map>
#include <span>

namespace scantag::rfid {

namespace {

// LLRP 1.1 §16 (binary encoding). Message types and parameter type numbers as in the standard's
// tables; TV parameters carry no length, so their sizes are part of the standard too.
constexpr int kRoAccessReport = 61;
constexpr int kTagReportData = 240;
constexpr int kEpcData = 241;
constexpr int kC1G2ReadOpSpecResult = 349;
enum TvType { TvAntennaId = 1, TvFirstSeenUtc = 2, TvLastSeenUtc = 4, TvPeakRssi = 6, TvTagSeenCount = 8, TvEpc96 = 13 };

// Value bytes of TV parameters 1..20 (index = type); -1: not a TV type.
constexpr int kTvLength[21] = {-1, 2, 8, 8, 8, 8, 1, 2, 2, 4, 2, 2, 2, 12, 2, 2, 4, 2, 4, 2, 2};

constexpr std::size_t kHeaderBytes = 10;
constexpr int kMaxEpcBits = 496; // Gen2's EPC field

struct NamedType {
    int type;
    const char* name;
};
constexpr NamedType kMessages[] = {
    {1, "GET_READER_CAPABILITIES"}, {2, "GET_READER_CONFIG"}, {3, "SET_READER_CONFIG"},
    {4, "CLOSE_CONNECTION_RESPONSE"}, {11, "GET_READER_CAPABILITIES_RESPONSE"}, {12, "GET_READER_CONFIG_RESPONSE"},
    {13, "SET_READER_CONFIG_RESPONSE"}, {14, "CLOSE_CONNECTION"}, {20, "ADD_ROSPEC"}, {21, "DELETE_ROSPEC"},
    {22, "START_ROSPEC"}, {23, "STOP_ROSPEC"}, {24, "ENABLE_ROSPEC"}, {25, "DISABLE_ROSPEC"}, {26, "GET_ROSPECS"},
    {30, "ADD_ROSPEC_RESPONSE"}, {31, "DELETE_ROSPEC_RESPONSE"}, {32, "START_ROSPEC_RESPONSE"},
    {33, "STOP_ROSPEC_RESPONSE"}, {34, "ENABLE_ROSPEC_RESPONSE"}, {35, "DISABLE_ROSPEC_RESPONSE"},
    {36, "GET_ROSPECS_RESPONSE"}, {40, "ADD_ACCESSSPEC"}, {41, "DELETE_ACCESSSPEC"}, {42, "ENABLE_ACCESSSPEC"},
    {43, "DISABLE_ACCESSSPEC"}, {44, "GET_ACCESSSPECS"}, {45, "CLIENT_REQUEST_OP"}, {46, "GET_SUPPORTED_VERSION"},
    {47, "SET_PROTOCOL_VERSION"}, {50, "ADD_ACCESSSPEC_RESPONSE"}, {51, "DELETE_ACCESSSPEC_RESPONSE"},
    {52, "ENABLE_ACCESSSPEC_RESPONSE"}, {53, "DISABLE_ACCESSSPEC_RESPONSE"}, {54, "GET_ACCESSSPECS_RESPONSE"},
    {55, "CLIENT_REQUEST_OP_RESPONSE"}, {56, "GET_SUPPORTED_VERSION_RESPONSE"},
    {57, "SET_PROTOCOL_VERSION_RESPONSE"}, {60, "GET_REPORT"}, {61, "RO_ACCESS_REPORT"}, {62, "KEEPALIVE"},
    {63, "READER_EVENT_NOTIFICATION"}, {64, "ENABLE_EVENTS_AND_REPORTS"}, {72, "KEEPALIVE_ACK"},
    {100, "ERROR_MESSAGE"}, {1023, "CUSTOM_MESSAGE"},
};

bool knownMessage(int type) {
    for (const auto& m : kMessages)
        if (m.type == type) return true;
    return false;
}

std::uint64_t be(std::string_view b, std::size_t at, int n) {
    std::uint64_t v = 0;
    for (int i = 0; i < n; ++i) v = (v << 8) | static_cast<unsigned char>(b[at + std::size_t(i)]);
    return v;
}

struct Header {
    int version = 0, type = 0;
    std::uint32_t length = 0;
};

Header headerAt(std::string_view b, std::size_t at) {
    const auto vt = std::uint16_t(be(b, at, 2));
    return Header{(vt >> 10) & 7, vt & 0x3ff, std::uint32_t(be(b, at + 2, 4))};
}

// Why a message header cannot be framed, or empty.
std::string headerProblem(const Header& h, std::size_t remaining) {
    if (h.version != 1 && h.version != 2)
        return "LLRP version " + std::to_string(h.version) + " (expected 1 or 2)";
    if (h.length < kHeaderBytes) return "message length " + std::to_string(h.length) + " is below the 10-byte header";
    if (h.length > remaining)
        return "message length " + std::to_string(h.length) + " runs past the end of the file (" +
               std::to_string(remaining) + " bytes left)";
    return {};
}

class ReportParser {
public:
    ReportParser(std::string_view bytes, const std::filesystem::path& file, ReadLog& log)
        : b_(bytes), file_(file.string()), log_(log) {}

    // The parameters of one RO_ACCESS_REPORT body [begin, end).
    void message(std::size_t begin, std::size_t end) {
        std::size_t p = begin;
        while (p < end) {
            if (static_cast<unsigned char>(b_[p]) & 0x80) {
                skip(p, "a TV parameter at RO_ACCESS_REPORT level; rest of the message skipped");
                return;
            }
            if (end - p < 4) {
                skip(p, "truncated parameter header; rest of the message skipped");
                return;
            }
            const int type = int(be(b_, p, 2) & 0x3ff);
            const std::size_t len = be(b_, p + 2, 2);
            if (len < 4 || len > end - p) {
                skip(p, "parameter " + std::to_string(type) + " has length " + std::to_string(len) +
                            ", outside 4.." + std::to_string(end - p) + "; rest of the message skipped");
                return;
            }
            if (type == kTagReportData) tagReport(p, p + len);
            p += len;
        }
    }

private:
    void skip(std::size_t at, std::string problem) {
        log_.skipped.push_back(ReadProblem{file_, 0, std::int64_t(at), std::move(problem)});
    }

    // One TagReportData (header at `at`, parameters up to `end`): a whole read or a skip.
    void tagReport(std::size_t at, std::size_t end) {
        TagRead r;
        r.byte = std::int64_t(at);
        bool haveEpc = false;
        std::uint32_t seenTv = 0;
        std::size_t q = at + 4;
        auto fail = [&](std::size_t where, const std::string& why) {
            skip(where, "TagReportData at byte " + std::to_string(at) + " skipped: " + why);
        };
        while (q < end) {
            const auto first = static_cast<unsigned char>(b_[q]);
            if (first & 0x80) {
                const int type = first & 0x7f;
                const int len = type < 21 ? kTvLength[type] : -1;
                if (len < 0) return fail(q, "unknown TV parameter type " + std::to_string(type) + " (its length is not known)");
                if (std::size_t(len) + 1 > end - q) return fail(q, "TV parameter " + std::to_string(type) + " runs past the report");
                if (seenTv & (1u << type)) return fail(q, "TV parameter " + std::to_string(type) + " appears twice");
                seenTv |= 1u << type;
                const std::size_t v = q + 1;
                switch (type) {
                case TvEpc96:
                    if (haveEpc) return fail(q, "two EPCs");
                    r.epc = toHexString(std::span(reinterpret_cast<const std::uint8_t*>(b_.data() + v), 12));
                    haveEpc = true;
                    break;
                case TvAntennaId:
                    // Antenna 0 means "no particular antenna" in LLRP; the read keeps no antenna.
                    if (const auto a = int(be(b_, v, 2)); a != 0) r.antenna = a;
                    break;
                case TvPeakRssi: r.rssiDbm = double(static_cast<std::int8_t>(b_[v])); break;
                case TvFirstSeenUtc:
                case TvLastSeenUtc: {
                    const std::uint64_t us = be(b_, v, 8);
                    if (us > std::uint64_t(std::numeric_limits<std::int64_t>::max()))
                        return fail(q, "timestamp " + std::to_string(us) + " µs is out of range");
                    (type == TvFirstSeenUtc ? r.firstUs : r.lastUs) = std::int64_t(us);
                    break;
                }
                case TvTagSeenCount: {
                    const int n = int(be(b_, v, 2));
                    if (n == 0) return fail(q, "TagSeenCount 0");
                    r.count = n;
                    break;
                }
                default: break; // ROSpecID, ChannelIndex, PC, CRC, ...: not needed
                }
                q = v + std::size_t(len);
                continue;
            }
            if (end - q < 4) return fail(q, "truncated parameter header");
            const int type = int(be(b_, q, 2) & 0x3ff);
            const std::size_t len = be(b_, q + 2, 2);
            if (len < 4 || len > end - q)
                return fail(q, "parameter " + std::to_string(type) + " has length " + std::to_string(len) + ", outside 4.." +
                                   std::to_string(end - q));
            if (type == kEpcData) {
                if (haveEpc) return fail(q, "two EPCs");
                if (len < 6) return fail(q, "EPCData without a bit count");
                const int bits = int(be(b_, q + 4, 2));
                const std::size_t nbytes = (std::size_t(bits) + 7) / 8;
                if (bits == 0 || bits % 16 != 0 || bits > kMaxEpcBits)
                    return fail(q, "EPCData of " + std::to_string(bits) + " bits (expected a multiple of 16, 16..496)");
                if (6 + nbytes > len) return fail(q, "EPCData claims " + std::to_string(bits) + " bits but holds fewer");
                r.epc = toHexString(std::span(reinterpret_cast<const std::uint8_t*>(b_.data() + q + 6), nbytes));
                haveEpc = true;
            } else if (type == kC1G2ReadOpSpecResult) {
                if (auto why = readResult(q, len, r)) return fail(q, *why);
            } // other TLVs (Custom 1023, other OpSpec results): skipped by their length
            q += len;
        }
        if (!haveEpc) return fail(at, "no EPC");
        if (r.firstUs && r.lastUs && *r.lastUs < *r.firstUs) return fail(at, "last seen before first seen");
        log_.reads.push_back(std::move(r));
    }

    // C1G2ReadOpSpecResult: Result u8, OpSpecID u16, ReadData u16v. Only a successful read that
    // holds our payload (magic "ST") is decoded: readers also read TID and other banks this way.
    std::optional<std::string> readResult(std::size_t q, std::size_t len, TagRead& r) {
        if (len < 9) return std::string("C1G2ReadOpSpecResult shorter than its fields");
        const int result = static_cast<unsigned char>(b_[q + 4]);
        const std::size_t words = be(b_, q + 7, 2);
        if (9 + 2 * words > len) return "C1G2ReadOpSpecResult claims " + std::to_string(words) + " words but holds fewer";
        if (result != 0 || words == 0 || b_[q + 9] != 'S' || b_[q + 10] != 'T') return std::nullopt;
        if (r.payload) return std::string("two user-memory payloads");
        auto payload = decodeTagPayload(std::span(reinterpret_cast<const std::uint8_t*>(b_.data() + q + 9), 2 * words));
        if (!payload) return "user memory: " + payload.error().message;
        r.payload = std::move(*payload);
        return std::nullopt;
    }

    std::string_view b_;
    std::string file_;
    ReadLog& log_;
};

} // namespace

std::string llrpMessageName(int type) {
    for (const auto& m : kMessages)
        if (m.type == type) return m.name;
    return "message type " + std::to_string(type);
}

double llrpConfidence(const std::filesystem::path& /*file*/, std::string_view head) {
    if (head.size() < kHeaderBytes) return 0;
    const Header h = headerAt(head, 0);
    if ((h.version != 1 && h.version != 2) || h.length < kHeaderBytes || !knownMessage(h.type)) return 0;
    return 0.95;
}

Result<ReadLog> parseLlrpCapture(std::string_view bytes, const std::filesystem::path& file, const TaskContext& ctx) {
    const std::string where = "LLRP reader: " + file.string() + ": ";
    if (bytes.size() < kHeaderBytes)
        return makeError(ErrorCode::MalformedFile, where + "not an LLRP capture (" + std::to_string(bytes.size()) +
                                                       " bytes, shorter than one message header)");
    if (const std::string why = headerProblem(headerAt(bytes, 0), bytes.size()); !why.empty())
        return makeError(ErrorCode::MalformedFile, where + "byte 0: not an LLRP capture: " + why);
    ReadLog log;
    ReportParser parser(bytes, file, log);
    std::map<int, std::size_t> counts;
    std::size_t pos = 0, messages = 0;
    while (pos < bytes.size()) {
        if ((++messages & 255) == 0) {
            if (ctx.cancelled()) return makeError(ErrorCode::Cancelled, where + "cancelled");
            ctx.report(double(pos) / double(bytes.size()));
        }
        if (bytes.size() - pos < kHeaderBytes) {
            log.skipped.push_back(ReadProblem{file.string(), 0, std::int64_t(pos),
                                              "truncated message header (" + std::to_string(bytes.size() - pos) + " bytes)"});
            break;
        }
        const Header h = headerAt(bytes, pos);
        if (const std::string why = headerProblem(h, bytes.size() - pos); !why.empty()) {
            log.skipped.push_back(ReadProblem{file.string(), 0, std::int64_t(pos), why + "; rest of the file skipped"});
            break;
        }
        ++counts[h.type];
        if (h.type == kRoAccessReport) parser.message(pos + kHeaderBytes, pos + h.length);
        pos += h.length;
    }
    for (const auto& [type, n] : counts) log.notes.push_back(llrpMessageName(type) + " x" + std::to_string(n));
    ctx.report(1.0);
    return log;
}

} // namespace scantag::rfid
