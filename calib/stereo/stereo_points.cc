#include "calib/stereo/stereo_points.h"

#include <algorithm>
#include <stdexcept>

#include "calib/map/voxel_grid.h"
#include "calib/stereo/disparity.h"

namespace roadcalib {

std::vector<Eigen::Vector3f> TriangulateStereoPoints(const cv::Mat& disparity,
                                                     const StereoRig& rig, const RoadPlane& plane,
                                                     const StereoPointOptions& options) {
  if (!options.Check()) throw std::invalid_argument("TriangulateStereoPoints: invalid options");
  if (disparity.type() != CV_32F) {
    throw std::invalid_argument("TriangulateStereoPoints: the disparity must be CV_32F");
  }
  const PinholeCamera& camera = rig.camera;
  const double min_disparity = rig.DisparityFromDepth(options.max_depth_m);
  const double max_disparity = rig.DisparityFromDepth(options.min_depth_m);
  const int step = options.grid_step_px;
  std::vector<Eigen::Vector3f> points;
  for (int v = step / 2; v < disparity.rows; v += step) {
    const float* row = disparity.ptr<float>(v);
    for (int u = step / 2; u < disparity.cols; u += step) {
      const double d = row[u];
      if (d == kInvalidDisparity || d < min_disparity || d > max_disparity) continue;
      const double z = rig.DepthFromDisparity(d);
      const Eigen::Vector3d p((u - camera.cx) * z / camera.fx, (v - camera.cy) * z / camera.fy, z);
      if (plane.found && plane.SignedDistance(p) > options.max_height_m) continue;
      points.push_back(p.cast<float>());
    }
  }
  if (options.voxel_m > 0.0) points = VoxelMeans(points, AssignVoxels(points, options.voxel_m));
  if (static_cast<int>(points.size()) < options.min_points) points.clear();
  return points;
}

}  // namespace roadcalib
