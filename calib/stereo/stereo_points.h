// The scene as the stereo pair triangulates it: pixels of the disparity image back into frame
// `cam`, on a regular grid, within a depth window. The camera's side of the geometry cost
// (calib/cost/geometry_alignment_cost.h).
#pragma once

#include <Eigen/Core>
#include <opencv2/core/mat.hpp>
#include <vector>

#include "calib/stereo/road_plane.h"
#include "render/camera/stereo_rig.h"

namespace roadcalib {

struct StereoPointOptions {
  int grid_step_px = 3;       // one pixel in grid_step x grid_step is triangulated
  double min_depth_m = 4.0;   // nearer: the bonnet and the image's lower border
  double max_depth_m = 25.0;  // farther: depth errors (growing as z^2) pass 10 cm
  // Higher above the road plane (when the image has one): canopies, bridges and the tops of
  // walls, which a LiDAR near a car's roof sees from close by only, if at all (its highest beam
  // rises a degree or two above the horizon): the map lacks them.
  double max_height_m = 2.0;
  // One point (the mean) per voxel of this size in frame `cam`: the near road, a few pixels a
  // centimetre, would otherwise outnumber everything beyond it, and each point costs a search
  // of the map at every evaluation.
  double voxel_m = 0.1;
  int min_points = 200;       // fewer: the image has too little in range to say anything
  bool Check() const {
    return grid_step_px > 0 && min_depth_m > 0 && max_depth_m > min_depth_m && voxel_m >= 0 &&
           min_points > 0;
  }
};

// The points of one image, frame `cam` (voxel means, in a fixed order: the voxels' first points'); empty when fewer than
// min_points remain. No selection by
// what a point is (road or not): a threshold on height above the road would keep only the upper
// tail of the noise on every ground near it, and that tail would pull the camera down onto it.
std::vector<Eigen::Vector3f> TriangulateStereoPoints(const cv::Mat& disparity,
                                                     const StereoRig& rig, const RoadPlane& plane,
                                                     const StereoPointOptions& options);

}  // namespace roadcalib
