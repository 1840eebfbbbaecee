// libFuzzer entry for the parameter sets' JSON (a project's saved parameters) and for
// `--param name=value` lines, on every parameter set. A set that accepts a document must write it
// back so that a fresh set reads the same values: a saved project reopens as it was saved.
#include "core/io/RigLogIO.h"
#include "core/params/ParameterSet.h"
#include "core/registration/Icp.h"
#include "core/registration/NetworkAdjustment.h"
#include "core/registration/SphereProposals.h"
#include "core/registration/TargetFit.h"
#include "core/registration/TargetQa.h"
#include "core/structure/StructureParams.h"

#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

namespace {

scantag::ParameterSet setNumber(unsigned k) {
    using namespace scantag;
    switch (k % 7) {
    case 0: return structure::structureParameters();
    case 1: return registration::proposalParameters();
    case 2: return registration::adjustParameters();
    case 3: return registration::icpParameters();
    case 4: return registration::targetFitParameters();
    case 5: return registration::qaParameters();
    default: return io::rotatingPlatformParameters();
    }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size == 0) return 0;
    const std::string text(reinterpret_cast<const char*>(data) + 1, size - 1);
    scantag::ParameterSet set = setNumber(data[0]);
    if (data[0] & 0x80) {
        // Lines of name=value, as the CLI takes them; a refused line leaves the set valid.
        std::string_view rest = text;
        while (!rest.empty()) {
            const std::size_t nl = rest.find('\n');
            (void)set.assign(std::string(rest.substr(0, nl)));
            rest = nl == std::string_view::npos ? std::string_view{} : rest.substr(nl + 1);
        }
    } else if (!set.fromJson(text)) {
        return 0;
    }
    const std::string written = set.toJson();
    scantag::ParameterSet fresh = setNumber(data[0]);
    if (!fresh.fromJson(written)) std::abort();
    if (fresh.toJson() != written) std::abort();
    return 0;
}
