#include "BenchFiles.h"

#include "PeerPcl.h"
#include "core/io/ScanIO.h"
#include "tests/support/SynthE57.h"
#include "tests/support/SynthLas.h"

#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>

namespace scantag::bench {

namespace fs = std::filesystem;

namespace {

struct SplitMix {
    std::uint64_t s;
    std::uint64_t next() {
        std::uint64_t z = (s += 0x9e3779b97f4a7c15ull);
        z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
        z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
        return z ^ (z >> 31);
    }
    double uniform() { return double(next() >> 11) * 0x1.0p-53; }
};

// An axis-aligned rectangle: `axis` is its normal, `at` its coordinate on that axis, (u0..u1, v0..v1)
// its extent on the other two axes in increasing axis order.
struct Patch {
    int axis;
    double at, u0, u1, v0, v1;
    float intensity;
    Rgb8 colour;
    double area() const { return (u1 - u0) * (v1 - v0); }
};

std::vector<Patch> roomPatches() {
    const double X = 9.0, Y = 6.5, Z = 3.0;
    std::vector<Patch> p = {
        {2, 0.0, 0, X, 0, Y, 0.35f, {150, 120, 90}},   // floor (wood)
        {2, Z, 0, X, 0, Y, 0.80f, {235, 235, 230}},    // ceiling
        {1, 0.0, 0, X, 0, Z, 0.60f, {200, 190, 170}},  // walls
        {1, Y, 0, X, 0, Z, 0.60f, {200, 190, 170}},
        {0, 0.0, 0, Y, 0, Z, 0.55f, {180, 200, 210}},
        {0, X, 0, Y, 0, Z, 0.55f, {180, 200, 210}},
    };
    // Table tops and cabinet fronts.
    const std::array<std::array<double, 4>, 4> tables = {{{1.0, 2.6, 1.0, 1.8}, {5.0, 7.0, 4.0, 5.2}, {6.5, 8.5, 0.5, 1.3}, {2.0, 3.2, 4.5, 6.0}}};
    for (const auto& t : tables) {
        p.push_back({2, 0.74, t[0], t[1], t[2], t[3], 0.45f, {110, 80, 60}});
        p.push_back({1, t[2], t[0], t[1], 0, 0.74, 0.40f, {90, 70, 50}});
        p.push_back({0, t[0], t[2], t[3], 0, 0.74, 0.40f, {90, 70, 50}});
    }
    return p;
}

std::uint8_t jitter(std::uint8_t c, SplitMix& rng) {
    const int v = int(c) + int(rng.next() % 21) - 10;
    return std::uint8_t(std::clamp(v, 0, 255));
}

Status writeFile(const fs::path& p, const std::string& bytes) {
    const fs::path tmp = fs::path(p.string() + ".partial");
    std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
    f.write(bytes.data(), std::streamsize(bytes.size()));
    f.close();
    if (!f) return makeError(ErrorCode::IoError, "bench: cannot write " + tmp.string());
    fs::rename(tmp, p);
    return {};
}

// Fixed-point text with `decimals` digits, as scanners' exporters write.
void appendFixed(std::string& out, double v, int decimals) {
    char buf[48];
    auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, decimals);
    out.append(buf, r.ptr);
}

void appendInt(std::string& out, long v) {
    char buf[24];
    auto r = std::to_chars(buf, buf + sizeof buf, v);
    out.append(buf, r.ptr);
}

Status writeText(const fs::path& p, const Cloud& c, bool pts) {
    std::string out;
    out.reserve(c.size() * (pts ? 40 : 22) + 32);
    if (pts) {
        appendInt(out, long(c.size()));
        out += '\n';
    }
    for (std::size_t i = 0; i < c.size(); ++i) {
        const Eigen::Vector3d q = c.pointD(i);
        for (int k = 0; k < 3; ++k) {
            if (k) out += ' ';
            appendFixed(out, q[k], 3);
        }
        if (pts) {
            out += ' ';
            appendInt(out, std::lround(c.intensity[i] * 4095.0f) - 2048); // Leica's -2048..2047
            for (int k = 0; k < 3; ++k) {
                out += ' ';
                appendInt(out, c.rgb[i][std::size_t(k)]);
            }
        }
        out += '\n';
    }
    return writeFile(p, out);
}

Status writeLas(const fs::path& p, const Cloud& c) {
    testlas::LasSpec spec;
    spec.minor = 2;
    spec.format = 3; // xyz, intensity, GPS time, RGB: what mobile mappers commonly export
    for (int k = 0; k < 3; ++k) spec.scale[k] = 0.0005;
    spec.points.resize(c.size());
    for (std::size_t i = 0; i < c.size(); ++i) {
        const Eigen::Vector3d q = c.pointD(i);
        testlas::RawPoint& r = spec.points[i];
        r.x = std::int32_t(std::lround(q.x() / 0.0005));
        r.y = std::int32_t(std::lround(q.y() / 0.0005));
        r.z = std::int32_t(std::lround(q.z() / 0.0005));
        r.intensity = std::uint16_t(std::lround(c.intensity[i] * 65535.0f));
        r.r = std::uint16_t(c.rgb[i][0] * 257);
        r.g = std::uint16_t(c.rgb[i][1] * 257);
        r.b = std::uint16_t(c.rgb[i][2] * 257);
    }
    return writeFile(p, testlas::makeLas(spec));
}

// One scan: Float xyz (single), Integer intensity 0..2047 (11 bits, so values straddle bytes)
// and Integer colour 0..255, in data packets of kRecordsPerPacket records.
Status writeE57(const fs::path& p, const Cloud& c) {
    using namespace testio::e57synth;
    constexpr std::size_t kRecordsPerPacket = 3200; // ~52 KiB per packet, below the 64 KiB limit
    std::vector<std::string> packets;
    for (std::size_t first = 0; first < c.size(); first += kRecordsPerPacket) {
        const std::size_t last = std::min(c.size(), first + kRecordsPerPacket);
        Packet pk;
        pk.buffers.resize(7);
        BitWriter intensity;
        for (std::size_t i = first; i < last; ++i) {
            for (int k = 0; k < 3; ++k) put<float>(pk.buffers[std::size_t(k)], c.positions[i][k]);
            intensity.write(std::uint64_t(std::lround(c.intensity[i] * 2047.0f)), 11);
            for (int k = 0; k < 3; ++k) pk.buffers[std::size_t(4 + k)] += char(c.rgb[i][std::size_t(k)]);
        }
        pk.buffers[3] = std::move(intensity.bytes);
        packets.push_back(dataPacket(pk));
    }
    const std::size_t n = c.size();
    const std::string file = buildFile({packets}, [n](const std::vector<std::uint64_t>& off) {
        const std::string proto =
            "<prototype type=\"Structure\">"
            "<cartesianX type=\"Float\" precision=\"single\"/><cartesianY type=\"Float\" precision=\"single\"/>"
            "<cartesianZ type=\"Float\" precision=\"single\"/><intensity type=\"Integer\" minimum=\"0\" maximum=\"2047\"/>"
            "<colorRed type=\"Integer\" minimum=\"0\" maximum=\"255\"/><colorGreen type=\"Integer\" minimum=\"0\" maximum=\"255\"/>"
            "<colorBlue type=\"Integer\" minimum=\"0\" maximum=\"255\"/></prototype>"
            "<codecs type=\"Vector\" allowHeterogeneousChildren=\"1\"/>";
        return xmlRoot("<vectorChild type=\"Structure\"><guid type=\"String\">bench-room</guid><name type=\"String\">room</name>"
                       "<points type=\"CompressedVector\" fileOffset=\"" +
                       std::to_string(off[0]) + "\" recordCount=\"" + std::to_string(n) + "\">" + proto + "</points></vectorChild>");
    });
    return writeFile(p, file);
}

} // namespace

Scan makeRoomCloud(std::size_t n, std::uint64_t seed) {
    const std::vector<Patch> patches = roomPatches();
    std::vector<double> cumulative;
    double total = 0;
    for (const Patch& q : patches) cumulative.push_back(total += q.area());
    SplitMix rng{seed};
    Scan scan;
    scan.name = "bench-room";
    Cloud& c = scan.cloud;
    c.positions.resize(n);
    c.intensity.resize(n);
    c.rgb.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        const double pick = rng.uniform() * total;
        const std::size_t k = std::size_t(std::lower_bound(cumulative.begin(), cumulative.end(), pick) - cumulative.begin());
        const Patch& q = patches[std::min(k, patches.size() - 1)];
        const double u = q.u0 + rng.uniform() * (q.u1 - q.u0), v = q.v0 + rng.uniform() * (q.v1 - q.v0);
        const double noise = (rng.uniform() + rng.uniform() + rng.uniform() - 1.5) * 0.004; // ~2 mm
        double xyz[3];
        xyz[q.axis] = q.at + noise;
        xyz[q.axis == 0 ? 1 : 0] = u;
        xyz[q.axis == 2 ? 1 : 2] = v;
        c.positions[i] = Eigen::Vector3f(float(xyz[0]), float(xyz[1]), float(xyz[2]));
        c.intensity[i] = std::clamp(q.intensity + float(rng.uniform() - 0.5) * 0.2f, 0.0f, 1.0f);
        c.rgb[i] = {jitter(q.colour[0], rng), jitter(q.colour[1], rng), jitter(q.colour[2], rng)};
    }
    return scan;
}

Result<std::vector<BenchFile>> prepareFiles(const fs::path& dir, std::size_t n) {
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) return makeError(ErrorCode::IoError, "bench: cannot create " + dir.string() + ": " + ec.message());
    const std::string stem = "room_" + std::to_string(n);
    std::vector<BenchFile> files = {
        {"PLY binary", "ply", dir / (stem + ".ply"), n},
        {"PCD ascii", "pcd", dir / (stem + "_ascii.pcd"), n},
        {"PCD binary", "pcd", dir / (stem + ".pcd"), n},
        {"PCD binary_compressed", "pcd", dir / (stem + "_compressed.pcd"), n},
        {"E57", "e57", dir / (stem + ".e57"), n},
        {"LAS 1.2 pf3", "las", dir / (stem + ".las"), n},
        {"PTS ASCII", "pts", dir / (stem + ".pts"), n},
        {"XYZ ASCII", "xyz", dir / (stem + ".xyz"), n},
    };
    bool missing = false;
    for (const auto& f : files) missing = missing || !fs::exists(f.path);
    if (!missing) return files;

    std::fprintf(stderr, "bench: writing the %zu-point files into %s ...\n", n, dir.c_str());
    const Scan scan = makeRoomCloud(n);
    for (const auto& f : files) {
        if (fs::exists(f.path)) continue;
        Status s;
        if (f.kind == "ply") s = io::writePly(f.path, scan, true);
        else if (f.kind == "pcd")
            s = writePcdWithPcl(f.path, scan.cloud,
                                f.label.find("compressed") != std::string::npos ? PcdData::BinaryCompressed
                                : f.label.find("ascii") != std::string::npos    ? PcdData::Ascii
                                                                                : PcdData::Binary);
        else if (f.kind == "e57") s = writeE57(f.path, scan.cloud);
        else if (f.kind == "las") s = writeLas(f.path, scan.cloud);
        else s = writeText(f.path, scan.cloud, f.kind == "pts");
        if (!s) return s.error();
    }
    return files;
}

} // namespace scantag::bench
