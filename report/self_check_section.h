// The report's section on the self-checks (calib/self_checks.h): every start of the
// repeatability check, and the stereo and split comparisons, as measured.
#pragma once

#include <ostream>

#include "calib/calibrator.h"

namespace roadcalib {

void WriteSelfCheckSection(const CalibrationResult& result, std::ostream& html);

}  // namespace roadcalib
