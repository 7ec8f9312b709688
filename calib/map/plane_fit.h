// The least-squares plane of a point set: through the centroid, normal along the direction of
// least variance. Used for the stereo road plane M (calib/stereo/road_plane.h) and for the
// driven-surface test of the map's road voxels (calib/map/road_points.h).
#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

namespace roadcalib {

struct FittedPlane {  // n . p + d = 0, n unit
  Eigen::Vector3d normal;
  double d = 0.0;
};

// The normal is turned to have n . toward >= 0. None for fewer than 3 points.
std::optional<FittedPlane> FitPlane(const std::vector<Eigen::Vector3d>& points,
                                    const Eigen::Vector3d& toward);

}  // namespace roadcalib
