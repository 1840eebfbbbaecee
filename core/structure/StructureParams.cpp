#include "core/structure/StructureParams.h"

#include "core/params/ParamTable.h"

namespace scantag::structure {

namespace {
const ParamTable& table() {
    using P = ParamSpec;
    using S = StructureParams;
    static const ParamTable t = ParamTable("structure")
        .add(P::real("voxel_size_m", "Voxel size", "m", 0.02, 0.005, 0.2, "Downsampling grid for the detection stages"),
             &S::voxelSizeM)
        .add(P::integer("outlier_neighbours", "Outlier neighbours", "", 8, 0, 64, "k of the statistical outlier "
             "filter; 0 turns it off"),
             &S::outlierNeighbours)
        .add(P::real("outlier_sigma", "Outlier sigma", "", 3.0, 0.5, 20, "Drop points whose mean k-NN distance "
             "exceeds mean + sigma * std"),
             &S::outlierSigma)
        .add(P::real("outlier_relative", "Outlier neighbour ratio", "", 2.0, 0.0, 20, "Keep such a point when its "
             "mean k-NN distance is at most this times its neighbours' (a far or grazing surface is sparse all over); "
             "0 drops them all, as PCL's filter"),
             &S::outlierRelative)
        .add(P::real("plane_band_m", "Plane band", "m", 0.03, 0.005, 0.2, "Half-width of the band of points fitted to "
             "floor, ceiling and walls"),
             &S::planeBandM)
        .add(P::real("histogram_bin_m", "Height histogram bin", "m", 0.01, 0.002, 0.1),
             &S::histogramBinM)
        .add(P::real("top_view_cell_m", "Top-view cell", "m", 0.02, 0.005, 0.2, "Pixel size of the top-view image I"),
             &S::topViewCellM)
        .add(P::real("wall_band_below_ceiling_m", "Wall band depth", "m", 0.18, 0.06, 2.0, "The top view uses points "
             "from this far below the ceiling up to 4 cm below it: above wardrobes, doors and windows"),
             &S::wallBandBelowCeilingM)
        .add(P::real("min_wall_length_m", "Minimum wall length", "m", 0.4, 0.1, 5.0),
             &S::minWallLengthM)
        .add(P::real("wall_assign_m", "Wall assignment distance", "m", 0.06, 0.01, 0.3),
             &S::wallAssignM)
        .add(P::real("wall_fit_m", "Wall fit band", "m", 0.015, 0.003, 0.1, "Half-width of the final least-squares "
             "refit"),
             &S::wallFitM)
        .add(P::real("label_cell_m", "Occupancy cell", "m", 0.02, 0.005, 0.2),
             &S::labelCellM)
        .add(P::real("label_on_plane_m", "On-plane tolerance", "m", 0.03, 0.005, 0.2, "A return this close to the "
             "wall plane occupies its cell"),
             &S::labelOnPlaneM)
        .add(P::real("min_opening_size_m", "Minimum opening size", "m", 0.3, 0.05, 3.0),
             &S::minOpeningSizeM)
        .add(P::real("door_floor_gap_m", "Door floor gap", "m", 0.1, 0.0, 0.5, "An opening starting this close to the "
             "floor is a door"),
             &S::doorFloorGapM)
        .add(P::real("hole_max_depth_m", "Hole depth", "m", 4.0, 0.2, 50.0, "A sill opening whose interior is three "
             "quarters seen closer than this is a hole (interior), otherwise a window"),
             &S::holeMaxDepthM)
        .add(P::boolean("detect_moldings", "Detect moldings", true, "Skirting boards, crown moldings and architraves "
             "around openings"),
             &S::detectMoldings)
        .add(P::real("molding_min_depth_m", "Molding minimum depth", "m", 0.006, 0.002, 0.03, "A molding stands at "
             "least this far proud of the wall; posters and paint stay below it"),
             &S::moldingMinDepthM)
        .add(P::real("molding_max_depth_m", "Molding maximum depth", "m", 0.025, 0.01, 0.15, "Deepest molding looked "
             "for; raise it for deep crowns (furniture close to a wall then comes into view)"),
             &S::moldingMaxDepthM)
        .add(P::real("molding_max_profile_m", "Molding maximum profile", "m", 0.25, 0.05, 0.6, "Widest skirting, "
             "crown or architrave face looked for beside the floor, the ceiling and each opening"),
             &S::moldingMaxProfileM)
        .add(P::real("column_min_size_m", "Column minimum size", "m", 0.1, 0.02, 2.0),
             &S::columnMinSizeM)
        .add(P::real("column_max_size_m", "Column maximum size", "m", 1.2, 0.1, 5.0),
             &S::columnMaxSizeM)
        .add(P::real("tag_tolerance_m", "Tag tolerance", "m", 0.06, 0.005, 0.5, "A tag matches when each dimension is "
             "this close"),
             &S::tagToleranceM)
        .add(P::integer("threads", "Threads", "", 2, 1, 16),
             &S::threads);
    return t;
}
} // namespace

ParameterSet structureParameters() { return table().parameters(); }

StructureParams::StructureParams() { table().defaults(*this); }

StructureParams StructureParams::from(const ParameterSet& s) { return table().read<StructureParams>(s); }

} // namespace scantag::structure
