// libFuzzer entry: opening and loading a damaged project file. A real project (two small scans,
// every table) is built once; each input is a list of patches to it, 5 bytes each (a 32-bit
// little-endian offset into the file, then a byte to XOR there), and an input whose length is
// not a multiple of 5 also truncates the file at offset (its last byte * file size / 256).
// SQLite reads files, not buffers, so the patched bytes go through a per-process temp file.
// Any Error is fine; a crash, a leak, a hang, undefined behaviour or a modified file is a bug.
#include "core/project/ProjectStore.h"

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace fs = std::filesystem;
using namespace scantag;

namespace {

std::string g_template;
fs::path g_file;

std::string readAll(const fs::path& f) {
    std::ifstream in(f, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
}

std::string buildTemplate(const fs::path& dir) {
    const fs::path f = dir / "template.stproj";
    for (const char* s : {"", "-wal", "-shm"}) fs::remove(f.string() + s);
    project::ProjectContent c;
    c.metadata["name"] = "fuzz";
    for (int k = 0; k < 2; ++k) {
        Scan s;
        s.name = "s" + std::to_string(k);
        for (int i = 0; i < 3000; ++i) {
            s.cloud.positions.emplace_back(float(i % 50) * 0.1f, float(i / 50) * 0.1f, float(k));
            s.cloud.intensity.push_back(float(i % 7) / 7.f);
        }
        s.cloud.grid.rows = 60;
        s.cloud.grid.cols = 50;
        for (int i = 0; i < 3000; ++i) s.cloud.grid.cellToPoint.push_back(i);
        c.scans.push_back(std::make_shared<const Scan>(std::move(s)));
    }
    rfid::TagRecord t;
    t.epc = "3034257bf400b7800004cb2f";
    t.element = rfid::Element::Wall;
    t.lengthM = 4.2;
    t.heightM = 2.6;
    t.openings = 1;
    c.tags.push_back(t);
    c.picks.push_back({"T1", "s0", {1, 2, 3}});
    c.elements.push_back({1, "wall", R"({"id":"W1"})"});
    c.reviewDecisions.push_back({1, project::Decision::Accepted, "ok"});
    c.undoCheckpoints.push_back({1, "Edit", "bytes"});
    if (auto st = project::saveProject(f, c); !st) {
        std::fprintf(stderr, "fuzz_project: %s\n", st.error().describe().c_str());
        std::abort();
    }
    return readAll(f);
}

} // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
    const fs::path dir = fs::temp_directory_path() / ("scantag-fuzz-project-" + std::to_string(getpid()));
    fs::create_directories(dir);
    g_template = buildTemplate(dir);
    g_file = dir / "patched.stproj";
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    std::string bytes = g_template;
    std::size_t i = 0;
    for (; i + 5 <= size; i += 5) {
        const std::uint32_t at = std::uint32_t(data[i]) | std::uint32_t(data[i + 1]) << 8 |
                                 std::uint32_t(data[i + 2]) << 16 | std::uint32_t(data[i + 3]) << 24;
        bytes[at % bytes.size()] = char(bytes[at % bytes.size()] ^ data[i + 4]);
    }
    if (i < size) bytes.resize(bytes.size() * data[size - 1] / 256);
    for (const char* s : {"-wal", "-shm"}) fs::remove(g_file.string() + s);
    {
        std::ofstream out(g_file, std::ios::binary | std::ios::trunc);
        out.write(bytes.data(), std::streamsize(bytes.size()));
    }
    (void)project::loadProject(g_file);
    { auto rw = project::ProjectStore::open(g_file, project::Access::ReadWrite); }
    if (readAll(g_file) != bytes) std::abort(); // refused or read, a damaged file is never written
    return 0;
}
