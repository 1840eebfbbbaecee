// Rotating-platform log reader (seed 003). The platform angle of each row is fused from the
// potentiometer and the IMU with the seed's Kalman filter, one filter per station, because the
// stations are separate set-ups whose sensors restart. Points stay in the station frame and the
// station offset becomes the scan pose, as the seed merges its two stations "with the translation
// of 5 meters along -x" after reconstructing each one.
#include "core/io/IoSupport.h"
#include "core/io/RigLogIO.h"
#include "core/io/TextScanner.h"
#include "core/io/rig/Kalman1D.h"
#include "core/geometry/Pose2DTrack.h"
#include "core/io/rig/RigLogText.h"

#include <cmath>
#include <optional>

namespace scantag::io {

namespace fs = std::filesystem;
using namespace rig;

namespace {

constexpr std::string_view kReader = "rotating-platform log reader";
constexpr double kMaxOffsetM = 1e7;
constexpr std::size_t kMaxStationIdLength = 32;

bool validStationId(std::string_view id) {
    if (id.empty() || id.size() > kMaxStationIdLength) return false;
    for (char c : id)
        if (!((c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' || c == '-' || c == '.'))
            return false;
    return true;
}

struct Station {
    std::string id;
    Eigen::Isometry3d worldFromStation = Eigen::Isometry3d::Identity();
    std::size_t headerLine = 0;
    std::optional<Kalman1D> filter;
    double lastTimeS = 0;
    std::size_t lastLine = 0;
    bool seen = false;
    bool originSet = false;
    Cloud cloud;
};

class RotatingParser {
public:
    RotatingParser(std::string_view bytes, const fs::path& file, const RotatingPlatformParams& params, const TaskContext& ctx)
        : bytes_(bytes), params_(params), ctx_(ctx), header_(kReader, file) {}

    Result<ReadOutcome> run() {
        if (Status s = header_.parse(bytes_, "rotating-platform"); !s) return s.error();
        if (Status s = readHeader(); !s) return s.error();
        if (Status s = readRows(); !s) return s.error();
        if (Status s = tally_.finish(header_, ctx_, "scan"); !s) return s.error();

        ReadOutcome out;
        out.format = "rig-rotating-platform";
        const std::string stem = header_.file().stem().string();
        std::size_t seen = 0;
        for (const Station& st : stations_) seen += st.seen ? 1 : 0;
        for (Station& st : stations_) {
            if (!st.seen) {
                ctx_.warn(std::string(kReader) + ": " + header_.file().filename().string() + ": line " + std::to_string(st.headerLine) +
                          ": station " + st.id + " has no scan rows");
                continue;
            }
            Scan scan;
            scan.name = seen == 1 ? stem : stem + "_" + st.id;
            scan.sourceFile = header_.file();
            scan.worldFromScan = st.worldFromStation;
            scan.scannerOrigin = Eigen::Vector3d(xR_, 0, zR_);
            scan.cloud = std::move(st.cloud);
            if (Status s = scan.cloud.validate(std::string(kReader) + ": " + header_.file().filename().string() + ": station " + st.id); !s)
                return s.error();
            out.scans.push_back(std::move(scan));
        }
        ctx_.report(1.0);
        return out;
    }

private:
    Status readHeader() {
        if (Status s = header_.number("x_r_m", xR_, true, -100, 100); !s) return s;
        if (Status s = header_.number("z_r_m", zR_, true, -100, 100); !s) return s;
        q_ = params_.potVarianceRad2;
        r_ = params_.imuVarianceRad2;
        rangeMin_ = params_.rangeMinM;
        rangeMax_ = params_.rangeMaxM;
        if (params_.preferHeaderValues) {
            if (Status s = header_.number("pot_variance_rad2", q_, false, 0, 10); !s) return s;
            if (Status s = header_.number("imu_variance_rad2", r_, false, 0, 10); !s) return s;
        }
        if (!(q_ >= 0 && r_ >= 0 && std::isfinite(q_) && std::isfinite(r_) && params_.processVarianceRad2 >= 0 &&
              std::isfinite(params_.processVarianceRad2)))
            return makeError(ErrorCode::InvalidArgument, std::string(kReader) + ": Kalman variances must be finite and >= 0");
        if (Status s = header_.rangeAndUnits(rangeMin_, rangeMax_, params_.preferHeaderValues); !s) return s;

        std::vector<std::string_view> f;
        for (const HeaderEntry* e : header_.all("station")) {
            splitFields(e->value, f);
            if (f.size() != 5) return header_.error(ErrorCode::MalformedFile, e->line, "station: expected id,x_m,y_m,z_m,yaw_rad");
            if (!validStationId(f[0]))
                return header_.error(ErrorCode::MalformedFile, e->line,
                                     "station id '" + std::string(f[0].substr(0, 40)) + "' must be 1-32 of A-Z a-z 0-9 _ - .");
            double v[4];
            for (int i = 0; i < 4; ++i)
                if (!finiteNumber(f[std::size_t(i) + 1], v[i]) || std::abs(v[i]) > kMaxOffsetM)
                    return header_.error(ErrorCode::MalformedFile, e->line,
                                         "station " + std::string(f[0]) + ": '" + std::string(f[std::size_t(i) + 1].substr(0, 40)) +
                                             "' is not a finite number of magnitude <= 1e7");
            for (const Station& other : stations_)
                if (other.id == f[0])
                    return header_.error(ErrorCode::MalformedFile, e->line,
                                         "station " + other.id + " is declared again (first on line " + std::to_string(other.headerLine) + ")");
            Station st;
            st.id = std::string(f[0]);
            st.headerLine = e->line;
            st.worldFromStation = Eigen::Translation3d(v[0], v[1], v[2]) * Eigen::AngleAxisd(v[3], Eigen::Vector3d::UnitZ());
            st.filter.emplace(q_ + params_.processVarianceRad2, r_);
            stations_.push_back(std::move(st));
        }
        if (stations_.empty()) return header_.error(ErrorCode::MalformedFile, 0, "header declares no '# station=id,x_m,y_m,z_m,yaw_rad'");
        header_.warnUnknown({"rig_id", "units", "columns", "x_r_m", "z_r_m", "pot_variance_rad2", "imu_variance_rad2",
                             "range_min_m", "range_max_m", "station"},
                            ctx_);
        return {};
    }

    Station* station(std::string_view id) {
        for (Station& st : stations_)
            if (st.id == id) return &st;
        return nullptr;
    }

    Status readRows() {
        detail::TextScanner sc(header_.body(), header_.bodyFirstLine());
        std::vector<std::string_view> f;
        std::size_t rows = 0;
        while (!sc.atEnd()) {
            const std::size_t line = sc.line();
            const std::string_view text = sc.takeLine();
            const std::size_t firstChar = text.find_first_not_of(" \t\r");
            if (firstChar == std::string_view::npos || text[firstChar] == '#') continue;
            if (++rows % kRowStride == 0) {
                if (ctx_.cancelled()) return header_.error(ErrorCode::Cancelled, line, "cancelled");
                ctx_.report(double(sc.offset()) / double(header_.body().size() + 1));
            }
            splitFields(text, f);
            if (Status s = row(f, line); !s) return s;
        }
        return {};
    }

    // Bad content is tallied (the row is skipped); only time going backwards stops the read, because
    // the filter's sequence would be wrong for every later row.
    Status row(const std::vector<std::string_view>& f, std::size_t line) {
        if (f[0] != "scan") {
            tally_.bad(line, "row kind '" + std::string(f[0].substr(0, 40)) + "' is not 'scan'");
            return {};
        }
        if (f.size() < 8) {
            tally_.bad(line, "expected scan,station,t_s,theta2_pot_rad,theta2_imu_rad,theta1_start_rad,theta1_step_rad and at "
                             "least one range, got " + std::to_string(f.size()) + " fields");
            return {};
        }
        Station* st = station(f[1]);
        if (!st) {
            tally_.bad(line, "station '" + std::string(f[1].substr(0, 40)) + "' is not declared in the header");
            return {};
        }
        double v[5];
        for (int i = 0; i < 5; ++i) {
            if (!finiteNumber(f[std::size_t(i) + 2], v[i]) || (i > 0 && std::abs(v[i]) > kMaxAngleRad)) {
                tally_.bad(line, "field " + std::to_string(i + 3) + " '" + std::string(f[std::size_t(i) + 2].substr(0, 40)) +
                                     "' is not a finite number" + (i > 0 ? " of magnitude <= 1000 rad" : ""));
                return {};
            }
        }
        const std::size_t n = f.size() - 7;
        ranges_.resize(n);
        for (std::size_t i = 0; i < n; ++i) {
            if (!finiteNumber(f[7 + i], ranges_[i])) {
                tally_.bad(line, "range " + std::to_string(i + 1) + " '" + std::string(f[7 + i].substr(0, 40)) + "' is not a finite number");
                return {};
            }
        }
        const double tS = v[0];
        if (st->seen && !(tS > st->lastTimeS))
            return header_.error(ErrorCode::MalformedFile, line,
                                 "station " + st->id + ": time " + std::string(f[2].substr(0, 40)) + " s does not follow line " +
                                     std::to_string(st->lastLine) + " (rows of a station must have increasing t_s)");
        st->seen = true;
        st->lastTimeS = tS;
        st->lastLine = line;
        tally_.good();

        // The innovation is taken on the circle so a reading pair straddling +-pi does not pull the
        // estimate half a turn away.
        const double pot = v[1];
        st->filter->predict(pot);
        st->filter->correct(pot + wrapAngle(v[2] - pot));
        const double theta2 = st->filter->estimate();
        const double c2 = std::cos(theta2), s2 = std::sin(theta2);
        const double start = v[3], step = v[4];
        Cloud& cloud = st->cloud;
        for (std::size_t i = 0; i < n; ++i) {
            const double r = ranges_[i];
            if (!(r > rangeMin_ && r < rangeMax_)) continue;
            const double theta1 = start + double(i) * step;
            const double a = r * std::cos(theta1), b = r * std::sin(theta1);
            // Trans(X_R, 0, Z_R) * Rot(Y, theta2) * [a, b, 0]
            const Eigen::Vector3d p(xR_ + c2 * a, b, zR_ - s2 * a);
            if (!st->originSet) {
                cloud.origin = detail::chooseOrigin(p);
                st->originSet = true;
            }
            cloud.positions.push_back((p - cloud.origin).cast<float>());
        }
        return {};
    }

    std::string_view bytes_;
    const RotatingPlatformParams& params_;
    const TaskContext& ctx_;
    RigHeader header_;
    RowTally tally_;
    std::vector<Station> stations_;
    std::vector<double> ranges_;
    double xR_ = 0, zR_ = 0, q_ = 0, r_ = 0, rangeMin_ = 0, rangeMax_ = 0;
};

} // namespace

Result<ReadOutcome> parseRotatingPlatformBytes(std::string_view bytes, const fs::path& file, const RotatingPlatformParams& params,
                                               const TaskContext& ctx) {
    return RotatingParser(bytes, file, params, ctx).run();
}

Result<ReadOutcome> readRotatingPlatformLog(const fs::path& file, const RotatingPlatformParams& params, const TaskContext& ctx) {
    auto bytes = detail::readWholeFile(file, kReader);
    if (!bytes) return bytes.error();
    return parseRotatingPlatformBytes(bytes->view(), file, params, ctx);
}

} // namespace scantag::io
