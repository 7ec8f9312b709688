// The report's charts drawn from the calibration result alone (no drive needed), through
// report/plots (VTK off-screen): the utility of every candidate image, the cost curves around
// the optimum (the paper's Fig. 8) and the convergence of f_sum.
#pragma once

#include <filesystem>

#include "calib/calibrator.h"

namespace roadcalib {

// U_I of every analysed image against its frame number, the chosen ones marked. False (nothing
// written) when no image was analysed.
bool WriteUtilityPlot(const ImageSelection& selection, const std::filesystem::path& png);

// A 2x3 grid, one chart per swept parameter (x, y, z in metres; roll, pitch, yaw in degrees):
// each cost term and f_sum, each scaled to 0 at its lowest and 1 at its highest value over the
// sweep so that their shapes compare (the terms' units differ). False when there is no sweep.
bool WriteCostCurves(const std::vector<CostSweep>& sweeps, const std::filesystem::path& png);

// f_sum against the evaluation number, one colour per stage (lateral grid, probe along the road,
// each pyramid level), and the best value so far; the plane-first stage, whose cost is f_plane
// alone, is left out. False when nothing is left to draw.
bool WriteConvergencePlot(const std::vector<TraceEntry>& trace, const std::filesystem::path& png);

}  // namespace roadcalib
