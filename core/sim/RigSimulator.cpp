#include "core/sim/RigSimulator.h"

#include "core/base/FileIO.h"
#include "core/geometry/Pose2DTrack.h"
#include "core/sim/RayCaster.h"
#include "core/sim/SimRandom.h"
#include "core/sim/TextFormat.h"

#include <algorithm>
#include <cmath>

namespace scantag::sim {

namespace {


constexpr double kPi = std::numbers::pi;

// Salts keep the noise streams of different quantities independent for the same indices.
constexpr std::uint64_t kSaltRange = 0x52414e4745ULL, kSaltPot = 0x504f54ULL, kSaltImu = 0x494d55ULL, kSaltPose = 0x504f5345ULL;

Error badOption(const std::string& rig, const std::string& what) {
    return makeError(ErrorCode::InvalidArgument, rig + " rig simulator: " + what);
}

bool inRange(double v, double lo, double hi) { return v >= lo && v <= hi; }

Status checkRanges(const std::string& rig, double noise, double lo, double hi) {
    if (!inRange(noise, 0, 1)) return badOption(rig, "range noise " + std::to_string(noise) + " m is outside 0..1");
    if (!(lo >= 0 && lo < hi && hi <= 1000)) return badOption(rig, "range interval must satisfy 0 <= min < max <= 1000 m");
    return {};
}

// One beam: casts, adds noise, rounds as written, and records truth when the written range is a return.
struct BeamWriter {
    const SceneSpec& scene;
    const RayCaster& caster;
    double noiseM, minM, maxM;
    RigLog& log;

    void beam(const Eigen::Vector3d& origin, const Eigen::Vector3d& dir, std::uint64_t key) {
        const auto hit = caster.cast(origin, dir, maxM);
        double r = 0;
        if (hit) {
            const double noisy = hit->t + (noiseM > 0 ? noiseM * gaussianFromKey(key) : 0.0);
            // Decide on the value the reader will parse, so reader and truth agree on every beam.
            const double written = std::round(noisy * 1e4) / 1e4;
            if (written > minM && written < maxM) {
                r = written;
                log.truthWorld.push_back(origin + hit->t * dir);
                log.truthRangeM.push_back(hit->t);
                log.primitiveOfPoint.push_back(hit->primitive);
            }
        }
        log.text += ',';
        log.text += r == 0 ? std::string("0") : detail::fixed(r, 4);
    }
};

} // namespace

Result<RigLog> simulateRotatingPlatformLog(const SceneSpec& scene, const RotatingRigOptions& o, const TaskContext& ctx) {
    const std::string rig = "rotating-platform";
    if (scene.scanners.empty()) return badOption(rig, "the scene has no scanner set-ups to use as stations");
    if (!(o.scansPerStation >= 2 && o.scansPerStation <= 10000)) return badOption(rig, "scans per station must be 2..10000");
    if (!(o.beamsPerScan >= 8 && o.beamsPerScan <= 20000)) return badOption(rig, "beams per scan must be 8..20000");
    if (!(inRange(o.potNoiseRad, 0, 0.5) && inRange(o.imuNoiseRad, 0, 0.5))) return badOption(rig, "angle noise must be 0..0.5 rad");
    if (!(inRange(o.xRM, -1, 1) && inRange(o.zRM, 0, 3) && inRange(o.scanPeriodS, 1e-3, 10)))
        return badOption(rig, "x_r must be -1..1 m, z_r 0..3 m, scan period 0.001..10 s");
    if (Status s = checkRanges(rig, o.rangeNoiseM, o.rangeMinM, o.rangeMaxM); !s) return s.error();
    const std::uint64_t seed = o.seed ? o.seed : scene.options.seed;
    const RayCaster caster(scene.primitives);

    RigLog log;
    std::string& t = log.text;
    t += "# scantag-rig rotating-platform 1\n";
    t += "# rig_id=scantag-sim seed " + std::to_string(seed) + "\n";
    t += "# units=m,rad,s\n";
    t += "# x_r_m=" + detail::exact(o.xRM) + "\n";
    t += "# z_r_m=" + detail::exact(o.zRM) + "\n";
    t += "# pot_variance_rad2=" + detail::exact(o.potNoiseRad * o.potNoiseRad) + "\n";
    t += "# imu_variance_rad2=" + detail::exact(o.imuNoiseRad * o.imuNoiseRad) + "\n";
    t += "# range_min_m=" + detail::exact(o.rangeMinM) + "\n";
    t += "# range_max_m=" + detail::exact(o.rangeMaxM) + "\n";
    std::vector<Eigen::Isometry3d> stations;
    for (const ScannerSpec& s : scene.scanners) {
        const Eigen::Vector3d p = s.worldFromScan.translation();
        const double yaw = s.yawDeg * kPi / 180.0;
        const Eigen::Vector3d offset(p.x(), p.y(), p.z() - o.zRM);
        stations.push_back(Eigen::Translation3d(offset) * Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
        t += "# station=" + s.name + "," + detail::exact(offset.x()) + "," + detail::exact(offset.y()) + "," +
             detail::exact(offset.z()) + "," + detail::exact(yaw) + "\n";
    }
    t += "# columns=scan,station,t_s,theta2_pot_rad,theta2_imu_rad,theta1_start_rad,theta1_step_rad,range_m...\n";

    const double step = 2 * kPi / o.beamsPerScan;
    const double start = -kPi + 0.5 * step;
    const std::string angles = "," + detail::exact(start) + "," + detail::exact(step);
    std::vector<double> cos1(std::size_t(o.beamsPerScan)), sin1(std::size_t(o.beamsPerScan));
    for (int i = 0; i < o.beamsPerScan; ++i) {
        cos1[std::size_t(i)] = std::cos(start + i * step);
        sin1[std::size_t(i)] = std::sin(start + i * step);
    }
    BeamWriter writer{scene, caster, o.rangeNoiseM, o.rangeMinM, o.rangeMaxM, log};
    const std::size_t rowsTotal = stations.size() * std::size_t(o.scansPerStation);
    for (std::size_t k = 0; k < stations.size(); ++k) {
        const Eigen::Matrix3d rot = stations[k].linear();
        const Eigen::Vector3d centre = stations[k] * Eigen::Vector3d(o.xRM, 0, o.zRM);
        for (int j = 0; j < o.scansPerStation; ++j) {
            if (ctx.cancelled()) return makeError(ErrorCode::Cancelled, rig + " rig simulator: cancelled");
            ctx.report(double(k * std::size_t(o.scansPerStation) + std::size_t(j)) / double(rowsTotal));
            const double theta2 = j * kPi / o.scansPerStation;
            const double pot = theta2 + o.potNoiseRad * gaussianFromKey(hashKey(seed ^ kSaltPot, k, std::uint64_t(j)));
            const double imu = theta2 + o.imuNoiseRad * gaussianFromKey(hashKey(seed ^ kSaltImu, k, std::uint64_t(j)));
            t += "scan," + scene.scanners[k].name + "," + detail::fixed(j * o.scanPeriodS, 3) + "," + detail::exact(pot) + "," +
                 detail::exact(imu) + angles;
            const double c2 = std::cos(theta2), s2 = std::sin(theta2);
            for (int i = 0; i < o.beamsPerScan; ++i) {
                const double a = cos1[std::size_t(i)], b = sin1[std::size_t(i)];
                const Eigen::Vector3d dir = rot * Eigen::Vector3d(c2 * a, b, -s2 * a); // Rot(Y, theta2) * beam
                writer.beam(centre, dir, hashKey(seed ^ kSaltRange, k, std::uint64_t(j), std::uint64_t(i)));
            }
            t += '\n';
        }
    }
    ctx.report(1.0);
    return log;
}

namespace {

// The trolley's planned motion as knots (time, x, y, unwrapped heading), linear in between.
std::vector<Pose2D> planTrolleyPath(const SceneSpec& scene, const TrolleyRigOptions& o) {
    std::vector<Eigen::Vector2d> way;
    for (const ScannerSpec& s : scene.scanners) way.push_back(s.worldFromScan.translation().head<2>());
    std::vector<Pose2D> knots;
    Pose2D cur{0, way[0].x(), way[0].y(), 0};
    for (std::size_t i = 1; i < way.size(); ++i) {
        const Eigen::Vector2d d = way[i] - way[i - 1];
        const double heading = std::atan2(d.y(), d.x());
        if (i == 1) {
            cur.thetaRad = heading;
            knots.push_back(cur);
        } else {
            cur.thetaRad += wrapAngle(heading - cur.thetaRad);
            cur.tS += std::abs(wrapAngle(heading - knots.back().thetaRad)) / o.turnRateRadps + 1e-6;
            knots.push_back(cur);
        }
        cur.tS += d.norm() / o.speedMps + 1e-6;
        cur.xM = way[i].x();
        cur.yM = way[i].y();
        knots.push_back(cur);
    }
    return knots;
}

// Linear in heading too, since the knots' headings are unwrapped.
Pose2D along(const std::vector<Pose2D>& knots, double tS) {
    std::size_t i = 1;
    while (i + 1 < knots.size() && knots[i].tS < tS) ++i;
    const Pose2D& a = knots[i - 1];
    const Pose2D& b = knots[i];
    const double f = std::clamp((tS - a.tS) / (b.tS - a.tS), 0.0, 1.0);
    return {tS, a.xM + f * (b.xM - a.xM), a.yM + f * (b.yM - a.yM), a.thetaRad + f * (b.thetaRad - a.thetaRad)};
}

} // namespace

Result<RigLog> simulateTrolleyLog(const SceneSpec& scene, const TrolleyRigOptions& o, const TaskContext& ctx) {
    const std::string rig = "trolley";
    if (scene.scanners.size() < 2) return badOption(rig, "the trolley needs at least two scanner set-ups to drive between");
    if (!(inRange(o.speedMps, 0.01, 5) && inRange(o.turnRateRadps, 0.01, 10)))
        return badOption(rig, "speed must be 0.01..5 m/s and turn rate 0.01..10 rad/s");
    if (!(inRange(o.poseRateHz, 0.5, 1000) && inRange(o.profileRateHz, 0.5, 1000)))
        return badOption(rig, "pose and profile rates must be 0.5..1000 Hz");
    if (!(o.beamsPerProfile >= 8 && o.beamsPerProfile <= 20000)) return badOption(rig, "beams per profile must be 8..20000");
    if (!(inRange(o.poseNoiseM, 0, 1) && inRange(o.poseNoiseRad, 0, 0.5))) return badOption(rig, "pose noise must be 0..1 m, 0..0.5 rad");
    if (!(inRange(o.scannerZM, -10, 10) && o.mountXyzM.allFinite() && o.mountXyzM.cwiseAbs().maxCoeff() <= 10 &&
          o.mountRpyRad.allFinite() && o.mountRpyRad.cwiseAbs().maxCoeff() <= 10))
        return badOption(rig, "scanner height and mount must be finite and within 10 m / 10 rad");
    if (Status s = checkRanges(rig, o.rangeNoiseM, o.rangeMinM, o.rangeMaxM); !s) return s.error();
    const std::uint64_t seed = o.seed ? o.seed : scene.options.seed;
    const RayCaster caster(scene.primitives);

    const std::vector<Pose2D> knots = planTrolleyPath(scene, o);
    const double endS = knots.back().tS;
    std::vector<Pose2D> truePoses;
    for (std::size_t k = 0; double(k) / o.poseRateHz <= endS && k < 1000000; ++k) {
        Pose2D p = along(knots, double(k) / o.poseRateHz);
        p.thetaRad = wrapAngle(p.thetaRad);
        truePoses.push_back(p);
    }
    const Eigen::Isometry3d mount = Eigen::Translation3d(o.mountXyzM) * Eigen::AngleAxisd(o.mountRpyRad.z(), Eigen::Vector3d::UnitZ()) *
                                    Eigen::AngleAxisd(o.mountRpyRad.y(), Eigen::Vector3d::UnitY()) *
                                    Eigen::AngleAxisd(o.mountRpyRad.x(), Eigen::Vector3d::UnitX());

    RigLog log;
    std::string& t = log.text;
    t += "# scantag-rig trolley 1\n";
    t += "# rig_id=scantag-sim seed " + std::to_string(seed) + "\n";
    t += "# units=m,rad,s\n";
    t += "# scanner_z_m=" + detail::exact(o.scannerZM) + "\n";
    t += "# mount_xyz_m=" + detail::exact(o.mountXyzM.x()) + "," + detail::exact(o.mountXyzM.y()) + "," + detail::exact(o.mountXyzM.z()) + "\n";
    t += "# mount_rpy_rad=" + detail::exact(o.mountRpyRad.x()) + "," + detail::exact(o.mountRpyRad.y()) + "," +
         detail::exact(o.mountRpyRad.z()) + "\n";
    t += "# range_min_m=" + detail::exact(o.rangeMinM) + "\n";
    t += "# range_max_m=" + detail::exact(o.rangeMaxM) + "\n";
    t += "# columns=pose,t_s,x_m,y_m,theta_rad | profile,t_s,theta1_start_rad,theta1_step_rad,range_m...\n";

    const double step = 2 * kPi / o.beamsPerProfile;
    const double start = -kPi + 0.5 * step;
    const std::string angles = "," + detail::exact(start) + "," + detail::exact(step);
    BeamWriter writer{scene, caster, o.rangeNoiseM, o.rangeMinM, o.rangeMaxM, log};
    const double lastPoseS = truePoses.back().tS;
    std::size_t nextPose = 0;
    // Rows are interleaved in time order, as a logger records the two streams.
    for (std::size_t j = 0;; ++j) {
        const double tProfile = (double(j) + 0.5) / o.profileRateHz;
        const bool more = tProfile <= lastPoseS;
        while (nextPose < truePoses.size() && (!more || truePoses[nextPose].tS <= tProfile)) {
            const Pose2D& p = truePoses[nextPose];
            auto noise = [&](std::uint64_t axis) { return gaussianFromKey(hashKey(seed ^ kSaltPose, nextPose, axis)); };
            t += "pose," + detail::exact(p.tS) + "," + detail::exact(p.xM + o.poseNoiseM * noise(0)) + "," +
                 detail::exact(p.yM + o.poseNoiseM * noise(1)) + "," + detail::exact(wrapAngle(p.thetaRad + o.poseNoiseRad * noise(2))) +
                 "\n";
            ++nextPose;
        }
        if (!more) break;
        if (ctx.cancelled()) return makeError(ErrorCode::Cancelled, rig + " rig simulator: cancelled");
        ctx.report(tProfile / lastPoseS);
        const Pose2D truth = *interpolatePose(truePoses, tProfile);
        const Eigen::Isometry3d worldFromScanner =
            Eigen::Translation3d(truth.xM, truth.yM, o.scannerZM) * Eigen::AngleAxisd(truth.thetaRad, Eigen::Vector3d::UnitZ()) * mount;
        const Eigen::Matrix3d rot = worldFromScanner.linear();
        t += "profile," + detail::exact(tProfile) + angles;
        for (int i = 0; i < o.beamsPerProfile; ++i) {
            const double th = start + i * step;
            writer.beam(worldFromScanner.translation(), rot * Eigen::Vector3d(std::cos(th), std::sin(th), 0),
                        hashKey(seed ^ kSaltRange, j, std::uint64_t(i)));
        }
        t += '\n';
    }
    ctx.report(1.0);
    return log;
}

Status writeRigLog(const std::filesystem::path& file, const RigLog& log) {
    return writeWholeFile(file, log.text, "rig simulator");
}

} // namespace scantag::sim
