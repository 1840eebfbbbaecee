#include "PeerOpen3d.h"

#include <cstdio>
#include <string>

namespace scantag::bench {

namespace {

constexpr const char* kPython = "/usr/bin/python3"; // where Debian's python3-open3d installs

// The read is timed alone; the resident-set rise is measured as PeakRss does, around the read.
constexpr const char* kScript = R"PY(
import gc, sys, time
import open3d as o3d
def kb(key):
    for line in open('/proc/self/status'):
        if line.startswith(key): return int(line.split()[1])
    return -1
gc.collect()
try:
    open('/proc/self/clear_refs', 'w').write('5'); base = kb('VmRSS:')
except OSError:
    base = -1
t = time.perf_counter()
pc = o3d.io.read_point_cloud(sys.argv[1])
dt = time.perf_counter() - t
rise = (kb('VmHWM:') - base) * 1024 if base >= 0 else -1
print('SCANTAG_O3D', dt, len(pc.points), rise)
)PY";

std::string quoted(const std::string& s) {
    std::string out = "'";
    for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return out + "'";
}

std::optional<std::string> run(const std::string& command) {
    std::FILE* p = popen(command.c_str(), "r");
    if (!p) return std::nullopt;
    std::string out;
    char buf[4096];
    while (std::size_t n = std::fread(buf, 1, sizeof buf, p)) out.append(buf, n);
    if (pclose(p) != 0) return std::nullopt;
    return out;
}

} // namespace

bool open3dAvailable() {
    const auto out = run(std::string(kPython) + " -c 'import open3d' 2>/dev/null && echo ok");
    return out && out->find("ok") != std::string::npos;
}

std::optional<Open3dRun> open3dRead(const std::filesystem::path& file) {
    const auto out = run(std::string(kPython) + " -c " + quoted(kScript) + " " + quoted(file.string()) + " 2>/dev/null");
    if (!out) return std::nullopt;
    const std::size_t at = out->find("SCANTAG_O3D ");
    if (at == std::string::npos) return std::nullopt;
    Open3dRun r;
    long long points = 0, rise = -1;
    if (std::sscanf(out->c_str() + at, "SCANTAG_O3D %lf %lld %lld", &r.seconds, &points, &rise) != 3) return std::nullopt;
    r.points = std::uint64_t(points);
    if (rise >= 0) r.peakRiseBytes = rise;
    return r;
}

} // namespace scantag::bench
