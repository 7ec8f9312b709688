#include "report/plots/palette.h"

#include <algorithm>
#include <cmath>

namespace roadcalib::plots::internal {

Eigen::Vector3d PaletteColor(std::size_t i) {
  // Okabe-Ito without its black and yellow (too close to the axes and to white).
  static const Eigen::Vector3d kColors[] = {
      {0.000, 0.447, 0.698},  // blue
      {0.835, 0.369, 0.000},  // vermillion
      {0.000, 0.620, 0.451},  // bluish green
      {0.800, 0.475, 0.655},  // reddish purple
      {0.902, 0.624, 0.000},  // orange
      {0.337, 0.706, 0.914},  // sky blue
  };
  return kColors[i % (sizeof(kColors) / sizeof(kColors[0]))];
}

std::array<unsigned char, 3> Viridis(double t) {
  // Viridis sampled at 9 evenly spaced stops, interpolated linearly.
  static const double kStops[9][3] = {
      {0.267, 0.004, 0.329}, {0.278, 0.176, 0.482}, {0.231, 0.322, 0.545},
      {0.173, 0.447, 0.557}, {0.129, 0.569, 0.549}, {0.157, 0.682, 0.502},
      {0.369, 0.788, 0.384}, {0.678, 0.863, 0.188}, {0.992, 0.906, 0.145}};
  if (!std::isfinite(t)) t = 0.0;
  const double s = std::clamp(t, 0.0, 1.0) * 8.0;
  const int i = std::min(static_cast<int>(s), 7);
  const double f = s - i;
  std::array<unsigned char, 3> rgb{};
  for (int c = 0; c < 3; ++c) {
    const double v = kStops[i][c] * (1.0 - f) + kStops[i + 1][c] * f;
    rgb[c] = static_cast<unsigned char>(std::lround(255.0 * v));
  }
  return rgb;
}

}  // namespace roadcalib::plots::internal
