#include "core/io/RigLogIO.h"

#include "core/io/IoSupport.h"
#include "core/params/ParamTable.h"
#include "core/io/rig/RigLogText.h"

namespace scantag::io {

namespace fs = std::filesystem;

namespace {
const ParamTable& table() {
    using P = ParamSpec;
    using R = RotatingPlatformParams;
    static const ParamTable t = ParamTable("rig-rotating-platform")
        .add(P::real("pot_variance_rad2", "Potentiometer variance", "rad^2", 4e-6, 0, 10,
                     "Q of the platform-angle Kalman filter: error variance of the potentiometer angle"),
             &R::potVarianceRad2)
        .add(P::real("imu_variance_rad2", "IMU variance", "rad^2", 1e-6, 0, 10,
                     "R of the platform-angle Kalman filter: error variance of the IMU angle"),
             &R::imuVarianceRad2)
        .add(P::real("process_variance_rad2", "Process variance", "rad^2", 0.0, 0, 10,
                     "Added to Q for platform motion between rows; 0 is the seed's filter"),
             &R::processVarianceRad2)
        .add(P::real("range_min_m", "Minimum range", "m", 0.0, 0, 1e4, "Ranges at or below are no return"), &R::rangeMinM)
        .add(P::real("range_max_m", "Maximum range", "m", 6.0, 0, 1e4, "Ranges at or above are no return"), &R::rangeMaxM)
        .add(P::boolean("prefer_header_values", "Prefer the log header", true,
                        "Use the variances and range interval stated in the log header when present"),
             &R::preferHeaderValues);
    return t;
}
} // namespace

RotatingPlatformParams::RotatingPlatformParams() { table().defaults(*this); }

ParameterSet rotatingPlatformParameters() { return table().parameters(); }

Result<RotatingPlatformParams> rotatingPlatformParamsFrom(const ParameterSet& set) {
    RotatingPlatformParams p;
    try {
        table().read(set, p);
    } catch (const std::exception& e) {
        return makeError(ErrorCode::InvalidArgument, "rotating-platform parameters: set '" + set.name() + "': " + e.what());
    }
    if (!(p.rangeMinM < p.rangeMaxM))
        return makeError(ErrorCode::InvalidArgument, "rotating-platform parameters: range_min_m must be below range_max_m");
    return p;
}

bool looksLikeRigLog(std::string_view firstBytes, std::string* kind) {
    const std::string_view line = firstBytes.substr(0, firstBytes.find('\n'));
    std::string k;
    long version = 0;
    if (!rig::parseMagicLine(line, k, version) || (k != "rotating-platform" && k != "trolley")) return false;
    if (kind) *kind = k;
    return true;
}

Result<ReadOutcome> parseRigLogBytes(std::string_view bytes, const fs::path& file, const RotatingPlatformParams& params,
                                     const TaskContext& ctx) {
    std::string kind;
    if (!looksLikeRigLog(bytes, &kind))
        return detail::fileError(ErrorCode::UnsupportedFormat, "rig log reader", file, "line 1",
                                 "not a rig log (expected '# scantag-rig rotating-platform 1' or '# scantag-rig trolley 1')");
    if (kind == "trolley") return parseTrolleyBytes(bytes, file, ctx);
    return parseRotatingPlatformBytes(bytes, file, params, ctx);
}

} // namespace scantag::io
