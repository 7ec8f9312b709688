#include "render/map/point_map.h"

#include <cmath>

namespace roadcalib {

void PointMap::reserve(std::size_t count) {
  points_world.reserve(count);
  normals_world.reserve(count);
  radius_m.reserve(count);
  intensity.reserve(count);
  lidar_index.reserve(count);
}

void PointMap::Add(const Eigen::Vector3f& point_world, const Eigen::Vector3f& normal_world,
                   float radius, float intensity_value, std::uint8_t lidar) {
  points_world.push_back(point_world);
  normals_world.push_back(normal_world);
  radius_m.push_back(radius);
  intensity.push_back(intensity_value);
  lidar_index.push_back(lidar);
}

std::string PointMap::Problem() const {
  const std::size_t n = size();
  if (normals_world.size() != n || radius_m.size() != n || intensity.size() != n ||
      lidar_index.size() != n || (!relief_m.empty() && relief_m.size() != n)) {
    return "point map arrays differ in length";
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (!(radius_m[i] > 0.0F) || std::abs(normals_world[i].norm() - 1.0F) > 1e-3F ||
        !points_world[i].allFinite()) {
      return "point " + std::to_string(i) + " has a non-positive radius, a non-unit normal or " +
             "a non-finite position";
    }
  }
  return {};
}

}  // namespace roadcalib
