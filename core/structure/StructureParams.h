#pragma once
// The structure stage's parameters: one ParameterSet ("structure") for GUI forms, CLI
// `--param structure.name=value` and saved projects, and the typed struct the algorithms read.
// Each parameter is declared once, in StructureParams.cpp: name, label, unit, range, default, help
// and the member below that it fills. The set, these members' defaults and from() are derived from
// that table (core/params/ParamTable.h). Defaults work on the simulated rooms and the sample
// project at 0.1-0.2 deg steps.
#include "core/params/ParameterSet.h"

namespace scantag::structure {

ParameterSet structureParameters();

struct StructureParams {
    StructureParams(); // the declared defaults

    double voxelSizeM;
    int outlierNeighbours;
    double outlierSigma;
    double outlierRelative;    // 0: PCL's global test alone (see statisticalInliers)
    double planeBandM;        // floor/ceiling/wall inlier half-band
    double histogramBinM;
    double topViewCellM;
    double wallBandBelowCeilingM; // top-view band: [ceiling - this, ceiling - 0.04]
    double minWallLengthM;
    double wallAssignM;
    double wallFitM;
    double labelCellM;
    double labelOnPlaneM;
    double minOpeningSizeM;
    double doorFloorGapM;
    double holeMaxDepthM;      // seen-through depth below which a sill opening is a hole
    bool detectMoldings;
    double moldingMinDepthM;  // proud of the wall by at least this (a poster is ~1 mm)
    double moldingMaxDepthM;  // and at most this (points further out are not looked at)
    double moldingMaxProfileM; // widest skirting, crown or architrave face looked for
    double columnMinSizeM, columnMaxSizeM;
    double tagToleranceM;
    int threads;

    // Reads the values of a set made by structureParameters() (unknown names are a bug).
    static StructureParams from(const ParameterSet& set);
};

} // namespace scantag::structure
