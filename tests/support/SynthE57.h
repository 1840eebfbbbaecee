#pragma once
// Test-only E57 writer: lays out a file header, binary sections and an XML section in the logical
// byte stream, then cuts it into 1024-byte pages with CRC-32C, so tests control every byte the
// reader sees (packet boundaries, bit packing, counts) without a third-party writer.
// Shared by the reader tests (tests/core) and the import benchmark (tests/bench); no gtest here.
#include "core/io/e57/E57Crc.h"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

namespace scantag::testio::e57synth {

inline std::uint64_t toPhysical(std::uint64_t logical) { return logical / 1020 * 1024 + logical % 1020; }

template <typename T>
void put(std::string& s, T v) {
    char b[sizeof(T)];
    std::memcpy(b, &v, sizeof v);
    s.append(b, sizeof b);
}

// LSB-first bit packing, as E57 bytestreams for Integer/ScaledInteger fields.
class BitWriter {
public:
    // Up to 64 bits of v, a byte's worth at a time (the benchmark packs tens of millions of values).
    void write(std::uint64_t v, int bits) {
        if (bits < 64) v &= (std::uint64_t(1) << bits) - 1;
        while (bits > 0) {
            const int used = int(used_ % 8);
            if (used == 0) bytes.push_back(0);
            const int take = std::min(8 - used, bits);
            const auto part = static_cast<unsigned>(v & ((1u << take) - 1));
            bytes.back() = char(static_cast<unsigned char>(bytes.back()) | (part << used));
            v >>= take;
            bits -= take;
            used_ += std::uint64_t(take);
        }
    }
    std::string bytes;

private:
    std::uint64_t used_ = 0;
};

struct Packet {
    std::vector<std::string> buffers; // one per field
};

// One data packet (type 1) followed by padding to a multiple of 4 bytes.
inline std::string dataPacket(const Packet& p) {
    std::string body;
    put<std::uint16_t>(body, std::uint16_t(p.buffers.size()));
    for (const auto& b : p.buffers) put<std::uint16_t>(body, std::uint16_t(b.size()));
    for (const auto& b : p.buffers) body += b;
    std::string out;
    out += char(1);
    out += char(0);
    std::size_t len = 4 + body.size();
    len = (len + 3) / 4 * 4;
    put<std::uint16_t>(out, std::uint16_t(len - 1));
    out += body;
    out.resize(len, '\0');
    return out;
}

// Builds a file: `sections` are appended after the header (each gets a CompressedVector section
// header), `xmlFor(offsets)` returns the XML given each section's physical offset.
template <typename XmlFn>
std::string buildFile(const std::vector<std::vector<std::string>>& sectionsPackets, XmlFn xmlFor, bool indexPacketFirst = false) {
    std::string logical(48, '\0');
    std::vector<std::uint64_t> offsets;
    for (const auto& packets : sectionsPackets) {
        while (logical.size() % 4) logical += '\0';
        const std::uint64_t begin = logical.size();
        offsets.push_back(toPhysical(begin));
        std::string body;
        if (indexPacketFirst) { // an index packet the reader must skip
            body += char(0);
            body += char(0);
            put<std::uint16_t>(body, 15);
            body.append(12, '\0');
        }
        for (const auto& p : packets) body += p;
        std::string h;
        h += char(1);
        h.append(7, '\0');
        put<std::uint64_t>(h, 32 + body.size());
        put<std::uint64_t>(h, toPhysical(begin + 32));
        put<std::uint64_t>(h, 0);
        logical += h + body;
    }
    const std::string xml = xmlFor(offsets);
    const std::uint64_t xmlLogical = logical.size();
    logical += xml;
    const std::uint64_t pages = (logical.size() + 1019) / 1020;
    logical.resize(pages * 1020, '\0');
    std::string header = "ASTM-E57";
    put<std::uint32_t>(header, 1);
    put<std::uint32_t>(header, 0);
    put<std::uint64_t>(header, pages * 1024);
    put<std::uint64_t>(header, toPhysical(xmlLogical));
    put<std::uint64_t>(header, xml.size());
    put<std::uint64_t>(header, 1024);
    logical.replace(0, 48, header);
    std::string file;
    for (std::uint64_t p = 0; p < pages; ++p) {
        const char* page = logical.data() + p * 1020;
        file.append(page, 1020);
        const std::uint32_t c = io::e57::crc32c(page, 1020);
        file += char(c >> 24);
        file += char(c >> 16);
        file += char(c >> 8);
        file += char(c);
    }
    return file;
}

// Recomputes every page CRC after a test edited bytes in place.
inline void fixCrcs(std::string& file) {
    for (std::size_t p = 0; (p + 1) * 1024 <= file.size(); ++p) {
        char* page = file.data() + p * 1024;
        const std::uint32_t c = io::e57::crc32c(page, 1020);
        page[1020] = char(c >> 24);
        page[1021] = char(c >> 16);
        page[1022] = char(c >> 8);
        page[1023] = char(c);
    }
}

inline std::string xmlRoot(const std::string& data3DChildren, const std::string& images = {}) {
    return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<e57Root type=\"Structure\" xmlns=\"http://www.astm.org/COMMIT/E57/2010-e57-v1.0\">\n"
           "<formatName type=\"String\"><![CDATA[ASTM E57 3D Imaging Data File]]></formatName>\n"
           "<guid type=\"String\"><![CDATA[synthetic]]></guid><versionMajor type=\"Integer\">1</versionMajor>"
           "<versionMinor type=\"Integer\"/>\n<data3D type=\"Vector\" allowHeterogeneousChildren=\"1\">" +
           data3DChildren + "</data3D><images2D type=\"Vector\" allowHeterogeneousChildren=\"1\">" + images + "</images2D></e57Root>\n";
}

// A real file with its XML section edited: `edit(xml)` returns the new XML, which replaces the old
// one at the same offset and ends the file (writers put the XML last; what follows it is unused
// page space, e.g. pye57 leaves stale bytes there); the header's lengths and every page CRC are
// rewritten. Returns "" when `physical` is no E57 file. Lets a test give a real scan a pose no
// shared file has, e.g. a known rotation.
template <typename EditFn>
std::string withEditedXml(const std::string& physical, EditFn edit) {
    if (physical.size() < 1024 || physical.size() % 1024 || physical.compare(0, 8, "ASTM-E57") != 0) return {};
    std::string logical;
    for (std::size_t p = 0; p < physical.size() / 1024; ++p) logical.append(physical, p * 1024, 1020);
    std::uint64_t xmlPhysical = 0, xmlLength = 0;
    std::memcpy(&xmlPhysical, logical.data() + 24, 8);
    std::memcpy(&xmlLength, logical.data() + 32, 8);
    const std::uint64_t xmlLogical = xmlPhysical / 1024 * 1020 + xmlPhysical % 1024;
    if (xmlLogical + xmlLength > logical.size()) return {};
    const std::string xml = edit(logical.substr(xmlLogical, xmlLength));
    logical.resize(xmlLogical);
    logical += xml;
    const std::uint64_t pages = (logical.size() + 1019) / 1020, fileLength = pages * 1024, newLength = xml.size();
    logical.resize(pages * 1020, '\0');
    std::memcpy(logical.data() + 16, &fileLength, 8);
    std::memcpy(logical.data() + 32, &newLength, 8);
    std::string file;
    for (std::uint64_t p = 0; p < pages; ++p) file.append(logical, p * 1020, 1020).append(4, '\0');
    fixCrcs(file);
    return file;
}

} // namespace scantag::testio::e57synth
