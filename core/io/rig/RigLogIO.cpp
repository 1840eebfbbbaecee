#include "core/io/RigLogIO.h"

#include "core/io/IoSupport.h"
#include "core/io/rig/RigLogText.h"

namespace scantag::io {

namespace fs = std::filesystem;

ParameterSet rotatingPlatformParameters() {
    const RotatingPlatformParams d;
    return ParameterSet(
        "rig-rotating-platform",
        {ParamSpec::real("pot_variance_rad2", "Potentiometer variance", "rad^2", d.potVarianceRad2, 0, 10,
                         "Q of the platform-angle Kalman filter: error variance of the potentiometer angle"),
         ParamSpec::real("imu_variance_rad2", "IMU variance", "rad^2", d.imuVarianceRad2, 0, 10,
                         "R of the platform-angle Kalman filter: error variance of the IMU angle"),
         ParamSpec::real("process_variance_rad2", "Process variance", "rad^2", d.processVarianceRad2, 0, 10,
                         "Added to Q for platform motion between rows; 0 is the seed's filter"),
         ParamSpec::real("range_min_m", "Minimum range", "m", d.rangeMinM, 0, 1e4, "Ranges at or below are no return"),
         ParamSpec::real("range_max_m", "Maximum range", "m", d.rangeMaxM, 0, 1e4, "Ranges at or above are no return"),
         ParamSpec::boolean("prefer_header_values", "Prefer the log header", d.preferHeaderValues,
                            "Use the variances and range interval stated in the log header when present")});
}

Result<RotatingPlatformParams> rotatingPlatformParamsFrom(const ParameterSet& set) {
    RotatingPlatformParams p;
    try {
        p.potVarianceRad2 = set.getDouble("pot_variance_rad2");
        p.imuVarianceRad2 = set.getDouble("imu_variance_rad2");
        p.processVarianceRad2 = set.getDouble("process_variance_rad2");
        p.rangeMinM = set.getDouble("range_min_m");
        p.rangeMaxM = set.getDouble("range_max_m");
        p.preferHeaderValues = set.getBool("prefer_header_values");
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
