// Internal: the colours of the plots. A qualitative palette for series and frusta (Okabe-Ito,
// distinguishable with the common colour-vision deficiencies) and a sequential map for values.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstddef>

namespace roadcalib::plots::internal {

// The i-th colour of the qualitative palette (cycles), RGB in [0, 1].
Eigen::Vector3d PaletteColor(std::size_t i);

// Viridis at t in [0, 1] (clamped), as 8-bit RGB.
std::array<unsigned char, 3> Viridis(double t);

}  // namespace roadcalib::plots::internal
