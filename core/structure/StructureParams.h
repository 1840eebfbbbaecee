#pragma once
// The structure stage's parameters: one ParameterSet ("structure") for GUI forms, CLI
// `--param structure.name=value` and saved projects, and the typed struct the algorithms read.
// Defaults work on the simulated rooms and the sample project at 0.1-0.2 deg steps.
#include "core/params/ParameterSet.h"

namespace scantag::structure {

ParameterSet structureParameters();

struct StructureParams {
    double voxelSizeM = 0.02;
    int outlierNeighbours = 8;
    double outlierSigma = 3.0;
    double outlierRelative = 2.0;    // 0: PCL's global test alone (see statisticalInliers)
    double planeBandM = 0.03;        // floor/ceiling/wall inlier half-band
    double histogramBinM = 0.01;
    double topViewCellM = 0.02;
    double wallBandBelowCeilingM = 0.18; // top-view band: [ceiling - this, ceiling - 0.04]
    double minWallLengthM = 0.4;
    double wallAssignM = 0.06;
    double wallFitM = 0.015;
    double labelCellM = 0.02;
    double labelOnPlaneM = 0.03;
    double minOpeningSizeM = 0.3;
    double doorFloorGapM = 0.1;
    double holeMaxDepthM = 4.0;      // seen-through depth below which a sill opening is a hole
    bool detectMoldings = true;
    double moldingMinDepthM = 0.006;  // proud of the wall by at least this (a poster is ~1 mm)
    double moldingMaxDepthM = 0.025;  // and at most this (points further out are not looked at)
    double moldingMaxProfileM = 0.25; // widest skirting, crown or architrave face looked for
    double columnMinSizeM = 0.1, columnMaxSizeM = 1.2;
    double tagToleranceM = 0.06;
    int threads = 2;

    // Reads the values of a set made by structureParameters() (unknown names are a bug).
    static StructureParams from(const ParameterSet& set);
};

} // namespace scantag::structure
