// libFuzzer entry for the rig log readers (docs/formats/rig-logs.md). Both readers run on every
// input, the first line rewritten to each kind, so the fuzzer reaches the row parsers without
// having to discover the magic line first. Any crash, hang or invalid cloud is a finding.
#include "core/io/RigLogIO.h"

#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

namespace {

void check(const scantag::Result<scantag::io::ReadOutcome>& r) {
    if (!r.ok()) return;
    for (const scantag::Scan& s : r->scans)
        if (!s.cloud.validate("fuzz").ok()) std::abort();
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view bytes(reinterpret_cast<const char*>(data), size);
    check(scantag::io::parseRigLogBytes(bytes, "fuzz.csv"));
    for (const char* magic : {"# scantag-rig rotating-platform 1\n# x_r_m=0.1\n# z_r_m=1\n# station=A,0,0,0,0\n",
                              "# scantag-rig trolley 1\n# scanner_z_m=0.5\n# mount_xyz_m=0,0,0\n# mount_rpy_rad=0,0,0\n"}) {
        const std::string text = std::string(magic) + std::string(bytes);
        check(scantag::io::parseRigLogBytes(text, "fuzz.csv"));
    }
    return 0;
}
