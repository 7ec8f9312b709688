// The alignment score (MeasurePaintDistance, calib/cost/edge_alignment_cost.h) in words, as the
// calibration report and the QA page show it.
#pragma once

#include <string>

#include "calib/cost/edge_alignment_cost.h"

namespace roadcalib {

// "3.2 px", "at least 50 px" where clipped, or why the alignment was not measured.
std::string PaintDistanceText(const PaintDistance& distance);

}  // namespace roadcalib
