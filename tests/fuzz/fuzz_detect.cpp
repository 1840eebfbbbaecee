// Structure-aware libFuzzer entry for structure detection (floor, ceiling, walls, openings,
// columns, tags) on small clouds the input describes, degenerate ones included: points on one
// plane or one line, a single point, NaN and infinite coordinates, huge coordinates, a room shell
// with holes and displaced points, one or two scans, with and without tags. Detection must give a
// result or an error, never crash or hang; a result's walls and openings must be finite.
//
// Input: byte 0 the scene kind and flags, bytes 1-4 the scene's sizes, then 6-byte records
// (three int16) whose meaning depends on the kind: points for the free-form kinds, moves of the
// shell's points for the room.
#include "core/structure/StructureDetector.h"

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <vector>

using namespace scantag;

namespace {

// Small enough that one detection takes tens of milliseconds under the sanitizers.
constexpr std::size_t kMaxPoints = 6000;

float coordinate(std::int16_t v) {
    if (v == 0x7fff) return std::numeric_limits<float>::quiet_NaN();
    if (v == -0x7fff) return std::numeric_limits<float>::infinity();
    if (v == -0x8000) return 1e30f;
    return float(v) * 1e-3f; // +-32 m in millimetres
}

struct Reader {
    const std::uint8_t* p;
    std::size_t n;
    bool next(std::int16_t (&v)[3]) {
        if (n < 6) return false;
        std::memcpy(v, p, 6);
        p += 6;
        n -= 6;
        return true;
    }
};

// A box room w x d x h sampled every `step` metres, the scanner inside at (sx, sy, 1.2 m), with a
// door-sized gap in the first wall so the opening stages have something to find.
void roomShell(Cloud& c, double w, double d, double h, double step) {
    auto add = [&](double x, double y, double z) {
        if (c.positions.size() < kMaxPoints) c.positions.emplace_back(float(x), float(y), float(z));
    };
    for (double x = 0; x <= w; x += step)
        for (double y = 0; y <= d; y += step) {
            add(x, y, 0);
            add(x, y, h);
        }
    for (double z = step; z < h; z += step) {
        for (double x = 0; x <= w; x += step) {
            if (!(x > 0.6 && x < 1.5 && z < 2.0)) add(x, 0, z);
            add(x, d, z);
        }
        for (double y = step; y < d; y += step) {
            add(0, y, z);
            add(w, y, z);
        }
    }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size < 5) return 0;
    const std::uint8_t kind = data[0] & 7, flags = data[0] >> 3;
    Reader in{data + 5, size - 5};
    Scan scan;
    scan.name = "fuzz";
    Cloud& c = scan.cloud;
    std::int16_t v[3];
    switch (kind) {
    case 0: case 1: case 2: case 3: { // a room, its points moved by the records
        const double w = 2.0 + data[1] / 64.0, d = 2.0 + data[2] / 64.0, h = 2.0 + data[3] / 128.0;
        const double step = 0.1 + 0.05 * kind;
        roomShell(c, w, d, h, step);
        scan.scannerOrigin = {w * (0.2 + data[4] / 400.0), d * 0.5, 1.2};
        while (in.next(v) && !c.positions.empty()) {
            const std::size_t i = std::uint16_t(v[0]) % c.positions.size();
            c.positions[i] += Eigen::Vector3f(coordinate(v[1]), coordinate(v[2]), float(v[1] ^ v[2]) * 1e-4f);
        }
        break;
    }
    case 4: // one plane
        while (in.next(v) && c.size() < kMaxPoints) c.positions.emplace_back(coordinate(v[0]), coordinate(v[1]), float(data[1]) * 0.01f);
        break;
    case 5: // one line
        while (in.next(v) && c.size() < kMaxPoints) c.positions.emplace_back(coordinate(v[0]), float(data[1]) * 0.01f, float(data[2]) * 0.01f);
        break;
    case 6: // a point, repeated
        for (int i = 0; i < 1 + data[1] % 64; ++i) c.positions.emplace_back(float(data[2]), float(data[3]), float(data[4]));
        break;
    default: // anywhere
        while (in.next(v) && c.size() < kMaxPoints) c.positions.emplace_back(coordinate(v[0]), coordinate(v[1]), coordinate(v[2]));
        break;
    }
    if (flags & 1) c.origin = {6.0e5, 4.2e6, 100.0}; // georeferenced, as a LAS or E57 file gives
    if (flags & 2) c.intensity.assign(c.size(), 0.5f);
    std::vector<Scan> scans;
    if ((flags & 4) && c.size() > 1) { // two scans: the second half seen from elsewhere
        Scan second = scan;
        second.name = "fuzz2";
        second.cloud.positions.assign(c.positions.begin() + long(c.size() / 2), c.positions.end());
        if (!second.cloud.intensity.empty()) second.cloud.intensity.resize(second.cloud.size());
        second.scannerOrigin += Eigen::Vector3d(0.5, 0.3, 0);
        c.positions.resize(c.size() / 2);
        if (!c.intensity.empty()) c.intensity.resize(c.size());
        scans.push_back(std::move(scan));
        scans.push_back(std::move(second));
    } else {
        scans.push_back(std::move(scan));
    }
    std::vector<rfid::TagRecord> tags;
    if (flags & 8) { // a wall, a door and a column as an operator might tag them, sizes from the input
        rfid::TagRecord wall;
        wall.element = rfid::Element::Wall;
        wall.lengthM = 0.5 + data[1] / 40.0;
        wall.heightM = 2.0 + data[3] / 128.0;
        wall.openings = data[4] % 3;
        rfid::TagRecord door;
        door.element = rfid::Element::Opening;
        door.kind = rfid::Kind::Door;
        door.widthM = 0.5 + data[2] / 200.0;
        door.heightM = 1.5 + data[4] / 200.0;
        rfid::TagRecord column;
        column.element = rfid::Element::Column;
        column.kind = rfid::Kind::Square;
        column.widthM = column.depthM = 0.3;
        column.heightM = 2.5;
        tags = {wall, door, column};
    }
    structure::StructureParams params;
    params.threads = 1;
    if (flags & 16) params.detectMoldings = false;
    auto r = structure::detectStructure(scans, params, tags);
    if (!r) return 0;
    if (!std::isfinite(r->floor.z) || !std::isfinite(r->ceiling.z)) std::abort();
    for (const auto& w : r->walls)
        if (!w.start.allFinite() || !w.end.allFinite() || !w.plane.allFinite()) std::abort();
    for (const auto& o : r->openings)
        if (!std::isfinite(o.u0) || !std::isfinite(o.u1) || !std::isfinite(o.z0) || !std::isfinite(o.z1) || !o.centre.allFinite())
            std::abort();
    return 0;
}
