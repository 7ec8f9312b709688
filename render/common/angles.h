// Degrees and radians: configurations, reports and the command line speak degrees, the maths
// radians. One definition for every module.
#pragma once

#include <cmath>

namespace roadcalib {

constexpr double kRadToDeg = 180.0 / M_PI;
constexpr double kDegToRad = M_PI / 180.0;

}  // namespace roadcalib
