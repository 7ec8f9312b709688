#include "calib/stereo/stereo_points.h"

#include <algorithm>
#include <map>
#include <stdexcept>

#include "calib/map/voxel_key.h"
#include "calib/stereo/disparity.h"

namespace roadcalib {
namespace {

// The mean of each occupied voxel's points, in the order of their voxels' keys.
std::vector<Eigen::Vector3f> VoxelMeans(const std::vector<Eigen::Vector3f>& points,
                                        double voxel_m) {
  const float inverse = static_cast<float>(1.0 / voxel_m);
  std::map<std::uint64_t, std::pair<Eigen::Vector3d, int>> voxels;
  for (const Eigen::Vector3f& p : points) {
    auto [it, inserted] = voxels.try_emplace(VoxelKey(VoxelCell(p, inverse)),
                                             Eigen::Vector3d::Zero(), 0);
    it->second.first += p.cast<double>();
    ++it->second.second;
  }
  std::vector<Eigen::Vector3f> means;
  means.reserve(voxels.size());
  for (const auto& [key, value] : voxels) {
    means.push_back((value.first / value.second).cast<float>());
  }
  return means;
}

}  // namespace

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
  if (options.voxel_m > 0.0) points = VoxelMeans(points, options.voxel_m);
  if (static_cast<int>(points.size()) < options.min_points) points.clear();
  return points;
}

}  // namespace roadcalib
