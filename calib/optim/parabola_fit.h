// The least-squares parabola through samples of a cost along one parameter. The Calibrator's fit
// along the road takes its vertex as the bottom of a flat, bumpy bowl of f_sum, where the
// simplex stops in whichever bump holds it (CalibrationOptions::along_road_fit).
#pragma once

#include <vector>

namespace roadcalib {

// f(s) = a s^2 + b s + c.
struct Parabola {
  double a = 0.0;
  double b = 0.0;
  double c = 0.0;
  bool OpensUpwards() const { return a > 0.0; }
  double Vertex() const { return -b / (2.0 * a); }  // the minimum where OpensUpwards()
};

// Least squares over the samples (s[i], f[i]); throws std::invalid_argument unless there are as
// many of each and at least three distinct s. Conditioning is the caller's: samples of s within
// [-1, 1] keep the three columns of one size.
Parabola FitParabola(const std::vector<double>& s, const std::vector<double>& f);

}  // namespace roadcalib
