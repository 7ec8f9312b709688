// Where a ray enters an axis-aligned box (the slab test), for the boxes the simulator intersects
// outside Embree: the vehicle body that blocks the LiDAR's own beams and the cars in traffic.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <optional>
#include <utility>

namespace roadcalib::sim {

struct BoxEntry {
  double distance = 0.0;  // along the ray (in units of the direction's length)
  int axis = 0;           // the face crossed: 0, 1, 2 for x, y, z
  double side = 1.0;      // +1 the face at hi[axis], -1 the one at lo[axis]
};

// The first crossing of the box's boundary within [t_near, t_far], or nothing. A ray that starts
// inside the box meets it at t_near.
inline std::optional<BoxEntry> RayBoxEntry(const Eigen::Vector3d& origin,
                                           const Eigen::Vector3d& direction,
                                           const Eigen::Vector3d& lo, const Eigen::Vector3d& hi,
                                           double t_near, double t_far) {
  BoxEntry entry{t_near, 0, 1.0};
  double t_exit = t_far;
  for (int k = 0; k < 3; ++k) {
    if (std::abs(direction[k]) < 1e-12) {
      if (origin[k] < lo[k] || origin[k] > hi[k]) return std::nullopt;
      continue;
    }
    double a = (lo[k] - origin[k]) / direction[k];
    double b = (hi[k] - origin[k]) / direction[k];
    double side = -1.0;
    if (a > b) {
      std::swap(a, b);
      side = 1.0;
    }
    if (a > entry.distance) entry = {a, k, side};
    t_exit = std::min(t_exit, b);
    if (entry.distance > t_exit) return std::nullopt;
  }
  return entry;
}

}  // namespace roadcalib::sim
