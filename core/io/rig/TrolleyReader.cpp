// Trolley log reader (seed 002). The pose track is read completely before any profile is mapped,
// because a profile needs the poses on both sides of its timestamp and loggers interleave the two
// streams in arrival order, not time order.
#include "core/io/IoSupport.h"
#include "core/io/RigLogIO.h"
#include "core/io/TextScanner.h"
#include "core/geometry/Pose2DTrack.h"
#include "core/io/rig/RigLogText.h"

#include <cmath>

namespace scantag::io {

namespace fs = std::filesystem;
using namespace rig;

namespace {

constexpr std::string_view kReader = "trolley log reader";
constexpr double kMaxPositionM = 1e7;

struct ProfileRow {
    std::size_t line = 0;
    std::string_view text;
};

class TrolleyParser {
public:
    TrolleyParser(std::string_view bytes, const fs::path& file, const TaskContext& ctx) : bytes_(bytes), ctx_(ctx), header_(kReader, file) {}

    Result<ReadOutcome> run() {
        if (Status s = header_.parse(bytes_, "trolley"); !s) return s.error();
        if (Status s = readHeader(); !s) return s.error();
        if (Status s = collectRows(); !s) return s.error();
        if (track_.empty() && !profiles_.empty())
            return header_.error(ErrorCode::MalformedFile, profiles_.front().line, "profile rows but no valid pose row to place them");
        if (Status s = mapProfiles(); !s) return s.error();
        if (Status s = tally_.finish(header_, ctx_, "pose or profile"); !s) return s.error();
        if (outside_ > 0)
            ctx_.warn(std::string(kReader) + ": " + header_.file().filename().string() + ": skipped " + std::to_string(outside_) +
                      " profile" + (outside_ == 1 ? "" : "s") + " outside the pose track's time span, the first at line " +
                      std::to_string(firstOutsideLine_));

        scan_.name = header_.file().stem().string();
        scan_.sourceFile = header_.file();
        if (Status s = scan_.cloud.validate(std::string(kReader) + ": " + header_.file().filename().string()); !s) return s.error();
        ReadOutcome out;
        out.format = "rig-trolley";
        out.scans.push_back(std::move(scan_));
        ctx_.report(1.0);
        return out;
    }

private:
    Status readHeader() {
        double z = 0, t[3] = {0, 0, 0}, rpy[3] = {0, 0, 0};
        if (Status s = header_.number("scanner_z_m", z, true, -100, 100); !s) return s;
        if (Status s = header_.numbers("mount_xyz_m", t, 3, true, 100); !s) return s;
        if (Status s = header_.numbers("mount_rpy_rad", rpy, 3, true, 10); !s) return s;
        if (Status s = header_.rangeAndUnits(rangeMin_, rangeMax_, true); !s) return s;
        header_.warnUnknown({"rig_id", "units", "columns", "scanner_z_m", "mount_xyz_m", "mount_rpy_rad", "range_min_m", "range_max_m"}, ctx_);
        scannerZ_ = z;
        // Roll about x first, then pitch about y, then yaw about z (the usual aerospace order).
        mount_ = Eigen::Translation3d(t[0], t[1], t[2]) * Eigen::AngleAxisd(rpy[2], Eigen::Vector3d::UnitZ()) *
                 Eigen::AngleAxisd(rpy[1], Eigen::Vector3d::UnitY()) * Eigen::AngleAxisd(rpy[0], Eigen::Vector3d::UnitX());
        return {};
    }

    Status collectRows() {
        detail::TextScanner sc(header_.body(), header_.bodyFirstLine());
        std::vector<std::string_view> f;
        std::size_t lastPoseLine = 0;
        std::size_t rows = 0;
        while (!sc.atEnd()) {
            const std::size_t line = sc.line();
            const std::string_view text = sc.takeLine();
            const std::size_t firstChar = text.find_first_not_of(" \t\r");
            if (firstChar == std::string_view::npos || text[firstChar] == '#') continue;
            if (++rows % kRowStride == 0) {
                if (ctx_.cancelled()) return header_.error(ErrorCode::Cancelled, line, "cancelled");
                ctx_.report(0.3 * double(sc.offset()) / double(header_.body().size() + 1));
            }
            const std::size_t comma = text.find(',');
            const std::string_view kind = text.substr(0, comma).substr(firstChar);
            if (kind.rfind("profile", 0) == 0 && (kind.size() == 7 || kind[7] == ' ' || kind[7] == '\t')) {
                profiles_.push_back({line, text});
                continue;
            }
            splitFields(text, f);
            if (f[0] != "pose") {
                tally_.bad(line, "row kind '" + std::string(f[0].substr(0, 40)) + "' is neither 'pose' nor 'profile'");
                continue;
            }
            if (f.size() != 5) {
                tally_.bad(line, "expected pose,t_s,x_m,y_m,theta_rad, got " + std::to_string(f.size()) + " fields");
                continue;
            }
            double v[4];
            bool ok = true;
            for (int i = 0; i < 4 && ok; ++i) {
                const double limit = i == 3 ? kMaxAngleRad : kMaxPositionM;
                ok = finiteNumber(f[std::size_t(i) + 1], v[i]) && (i == 0 || std::abs(v[i]) <= limit);
                if (!ok) tally_.bad(line, "pose field " + std::to_string(i + 2) + " '" + std::string(f[std::size_t(i) + 1].substr(0, 40)) + "' is not a finite number in range");
            }
            if (!ok) continue;
            if (!track_.empty() && !(v[0] > track_.back().tS))
                return header_.error(ErrorCode::MalformedFile, line,
                                     "pose time " + std::string(f[1].substr(0, 40)) + " s does not follow the pose on line " +
                                         std::to_string(lastPoseLine) + " (pose rows must have strictly increasing t_s)");
            track_.push_back({v[0], v[1], v[2], v[3]});
            lastPoseLine = line;
            tally_.good();
        }
        return {};
    }

    Status mapProfiles() {
        std::vector<std::string_view> f;
        bool originSet = false;
        Cloud& cloud = scan_.cloud;
        for (std::size_t k = 0; k < profiles_.size(); ++k) {
            const ProfileRow& row = profiles_[k];
            if (k % kRowStride == 0) {
                if (ctx_.cancelled()) return header_.error(ErrorCode::Cancelled, row.line, "cancelled");
                ctx_.report(0.3 + 0.7 * double(k) / double(profiles_.size()));
            }
            splitFields(row.text, f);
            if (f.size() < 5) {
                tally_.bad(row.line, "expected profile,t_s,theta1_start_rad,theta1_step_rad and at least one range, got " +
                                         std::to_string(f.size()) + " fields");
                continue;
            }
            double v[3];
            bool ok = true;
            for (int i = 0; i < 3 && ok; ++i) {
                ok = finiteNumber(f[std::size_t(i) + 1], v[i]) && (i == 0 || std::abs(v[i]) <= kMaxAngleRad);
                if (!ok) tally_.bad(row.line, "profile field " + std::to_string(i + 2) + " '" + std::string(f[std::size_t(i) + 1].substr(0, 40)) + "' is not a finite number in range");
            }
            if (!ok) continue;
            const std::size_t n = f.size() - 4;
            ranges_.resize(n);
            for (std::size_t i = 0; i < n && ok; ++i) {
                ok = finiteNumber(f[4 + i], ranges_[i]);
                if (!ok) tally_.bad(row.line, "range " + std::to_string(i + 1) + " '" + std::string(f[4 + i].substr(0, 40)) + "' is not a finite number");
            }
            if (!ok) continue;
            tally_.good();
            const auto pose = interpolatePose(track_, v[0]);
            if (!pose) {
                if (outside_++ == 0) firstOutsideLine_ = row.line;
                continue;
            }
            // Trans(x, y, z) * Rot(z, theta) * S_mount
            const Eigen::Isometry3d worldFromScanner = Eigen::Translation3d(pose->xM, pose->yM, scannerZ_) *
                                                       Eigen::AngleAxisd(pose->thetaRad, Eigen::Vector3d::UnitZ()) * mount_;
            if (!originSet) {
                cloud.origin = detail::chooseOrigin(worldFromScanner.translation());
                scan_.scannerOrigin = worldFromScanner.translation();
                originSet = true;
            }
            const Eigen::Matrix3d rot = worldFromScanner.linear();
            const Eigen::Vector3d rel = worldFromScanner.translation() - cloud.origin;
            for (std::size_t i = 0; i < n; ++i) {
                const double r = ranges_[i];
                if (!(r > rangeMin_ && r < rangeMax_)) continue;
                const double theta1 = v[1] + double(i) * v[2];
                const Eigen::Vector3d p = rel + rot * Eigen::Vector3d(r * std::cos(theta1), r * std::sin(theta1), 0);
                cloud.positions.push_back(p.cast<float>());
            }
        }
        return {};
    }

    std::string_view bytes_;
    const TaskContext& ctx_;
    RigHeader header_;
    RowTally tally_;
    std::vector<Pose2D> track_;
    std::vector<ProfileRow> profiles_;
    std::vector<double> ranges_;
    Eigen::Isometry3d mount_ = Eigen::Isometry3d::Identity();
    double scannerZ_ = 0;
    // Without a header interval, the RPLIDAR of the seed: returns up to 6 m.
    double rangeMin_ = 0, rangeMax_ = 6.0;
    std::size_t outside_ = 0, firstOutsideLine_ = 0;
    Scan scan_;
};

} // namespace

Result<ReadOutcome> parseTrolleyBytes(std::string_view bytes, const fs::path& file, const TaskContext& ctx) {
    return TrolleyParser(bytes, file, ctx).run();
}

Result<ReadOutcome> readTrolleyLog(const fs::path& file, const TaskContext& ctx) {
    auto bytes = detail::readWholeFile(file, kReader);
    if (!bytes) return bytes.error();
    return parseTrolleyBytes(bytes->view(), file, ctx);
}

} // namespace scantag::io
