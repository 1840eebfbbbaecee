#include "core/structure/StructureDetector.h"

#include "core/base/FileIO.h"
#include "core/structure/Parallel.h"
#include "core/structure/Stages.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <chrono>
#include <exception>

namespace scantag::structure {

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

Error cancelled() { return makeError(ErrorCode::Cancelled, "structure: cancelled"); }

} // namespace

namespace detail {

void markUsedPoints(const StructureParams& p, StructureResult& out, int threads) {
    const Cloud& c = out.cloud;
    out.use.assign(c.size(), PointUse::Free);
    const double band = p.planeBandM;
    parallelChunks(c.size(), threads, [&](std::size_t b, std::size_t e, std::size_t) {
        for (std::size_t i = b; i < e; ++i) {
            const Eigen::Vector3d q = c.positions[i].cast<double>() + c.origin;
            const double inside = signedDistanceInside(out.polygon, q.head<2>());
            PointUse u = PointUse::Free;
            if (inside < -band || q.z() < out.floor.z - band || q.z() > out.ceiling.z + band) u = PointUse::Outside;
            else if (std::abs(q.z() - out.floor.z) <= band) u = PointUse::Floor;
            else if (std::abs(q.z() - out.ceiling.z) <= band) u = PointUse::Ceiling;
            else if (inside <= band) u = PointUse::Wall;
            else
                for (const Column& col : out.columns) {
                    const double r = 0.5 * col.sizeM + band;
                    const Eigen::Vector2d d = q.head<2>() - col.centre;
                    if (col.kind == ColumnKind::Cylinder ? d.norm() <= r : d.cwiseAbs().maxCoeff() <= r * 1.42) { u = PointUse::Column; break; }
                }
            out.use[i] = u;
        }
    });
}

} // namespace detail

Result<StructureResult> detectStructure(std::span<const Scan> scans, const ParameterSet& set,
                                        std::span<const rfid::TagRecord> tags, const TaskContext& ctx) {
    try {
        return detectStructure(scans, StructureParams::from(set), tags, ctx);
    } catch (const std::out_of_range&) {
        return makeError(ErrorCode::InvalidArgument, "structure: parameter set '" + set.name() + "' is not a structure parameter set");
    }
}

Result<StructureResult> detectStructure(std::span<const Scan> scans, const StructureParams& p,
                                        std::span<const rfid::TagRecord> tags, const TaskContext& ctx) {
    StructureResult out;
    try {
        auto t0 = Clock::now();
        // 1. Preprocess.
        auto merged = voxelMerge(scans, p.voxelSizeM, p.threads, ctx.sub(0.0, 0.25));
        if (!merged) return merged.error();
        out.inputPoints = merged->inputPoints;
        out.times.voxelS = since(t0);
        const auto tOutliers = Clock::now();
        // The normals come with the outlier filter's searches; the top view uses them to leave out
        // horizontal surfaces (a ceiling that is not flat, tops of furniture) in its band.
        auto keep = statisticalInliers(merged->cloud, p.outlierNeighbours, p.outlierSigma, p.threads, ctx.sub(0.25, 0.45),
                                       &merged->cloud.normals, p.outlierRelative);
        if (!keep) return keep.error();
        compact(*merged, *keep);
        out.times.outliersS = since(tOutliers);
        out.times.preprocessS = since(t0);
        if (ctx.cancelled()) return cancelled();
        ctx.info("structure: " + std::to_string(out.inputPoints) + " points, " + std::to_string(merged->cloud.size()) +
                 " after the voxel grid and outlier removal");

        // 2. Floor and ceiling.
        t0 = Clock::now();
        if (auto st = detail::detectFloorCeiling(merged->cloud, merged->scanners, p, out); !st) return st.error();
        out.times.floorCeilingS = since(t0);
        ctx.report(0.5);
        if (ctx.cancelled()) return cancelled();

        // 3. Walls.
        t0 = Clock::now();
        std::vector<detail::TopViewIsland> islands;
        if (auto st = detail::detectWalls(*merged, p, out, islands, ctx.sub(0.5, 0.7)); !st)
            return st.error();
        if (detail::refineFloorInside(merged->cloud, merged->scanners, p, out)) {
            ctx.info("structure: floor moved after the walls were found; walls fitted again");
            islands.clear();
            if (auto st = detail::detectWalls(*merged, p, out, islands, ctx.sub(0.5, 0.7)); !st)
                return st.error();
        }
        out.times.wallsS = since(t0);

        // 4. Occupancy labelling (all points: those behind the walls are the evidence for openings).
        t0 = Clock::now();
        std::vector<detail::WallEvidence> evidence;
        if (auto st = detail::labelWalls(*merged, p, out, evidence, ctx.sub(0.7, 0.9)); !st) return st.error();
        out.times.labellingS = since(t0);

        // 5. Openings and columns.
        t0 = Clock::now();
        if (auto st = detail::detectOpenings(p, evidence, out); !st) return st.error();
        out.times.openingsS = since(t0);
        if (ctx.cancelled()) return cancelled();
        t0 = Clock::now();
        if (auto st = detail::refineOpeningEdges(scans, p, out, ctx); !st) return st.error();
        out.times.openingEdgesS = since(t0);
        t0 = Clock::now();
        if (auto st = detail::detectColumns(merged->cloud, islands, p, out); !st) return st.error();
        out.times.columnsS = since(t0);
        ctx.report(0.95);

        // 6. Tags, then the moldings measured from the refined openings and their own tags.
        // 7. Point use (molding points lie within the walls' band and count as wall).
        t0 = Clock::now();
        detail::refineWithTags(tags, p, out);
        out.times.tagsS = since(t0);
        t0 = Clock::now();
        if (auto st = detail::detectMoldings(scans, p, out, ctx); !st) return st.error();
        out.times.moldingsS = since(t0);
        t0 = Clock::now();
        detail::refineMoldingsWithTags(tags, p, out);
        out.times.tagsS += since(t0);
        out.cloud = std::move(merged->cloud);
        detail::markUsedPoints(p, out, p.threads);
        ctx.report(1.0);
        return out;
    } catch (const std::bad_alloc&) {
        return makeError(ErrorCode::Internal, "structure: out of memory");
    } catch (const std::exception& e) {
        return makeError(ErrorCode::Internal, std::string("structure: internal error: ") + e.what());
    }
}

Status writeLabelImagePng(const std::filesystem::path& file, const Wall& wall, std::span<const Opening> openings) {
    const LabelImage& img = wall.labels;
    if (img.cells.empty()) return makeError(ErrorCode::InvalidArgument, "structure: wall " + wall.id + " has no label image");
    cv::Mat m(img.rows, img.cols, CV_8UC3);
    for (int r = 0; r < img.rows; ++r)
        for (int c = 0; c < img.cols; ++c) {
            cv::Vec3b colour;
            switch (img.at(c, r)) {
            case CellLabel::Empty: colour = {255, 255, 255}; break;
            case CellLabel::Occupied: colour = {128, 128, 128}; break;
            case CellLabel::Occluded: colour = {40, 40, 220}; break; // BGR red
            case CellLabel::Unseen: colour = {0, 0, 0}; break;
            }
            m.at<cv::Vec3b>(img.rows - 1 - r, c) = colour;
        }
    for (const Opening& o : openings) {
        if (o.wall != wall.id) continue;
        const int c0 = int(o.u0 / img.cellM), c1 = int(o.u1 / img.cellM) - 1;
        const int r0 = img.rows - 1 - int(o.z1 / img.cellM - 1), r1 = img.rows - 1 - int(o.z0 / img.cellM);
        cv::rectangle(m, cv::Point(c0, r0), cv::Point(c1, r1), cv::Scalar(220, 60, 0), 1);
    }
    std::vector<uchar> png;
    if (!cv::imencode(".png", m, png)) return makeError(ErrorCode::Internal, "structure: PNG encoding failed for " + file.string());
    return writeWholeFile(file, {reinterpret_cast<const char*>(png.data()), png.size()}, "structure label image");
}

} // namespace scantag::structure
