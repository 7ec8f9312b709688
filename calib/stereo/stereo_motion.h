// The camera's own motion between two images of a drive, from the stereo pair alone (beyond the
// paper): corners of the first image, placed in 3D by the first pair's disparity, are followed
// into the second image (pyramidal Lucas-Kanade, kept only where the flow back lands where it
// started) and the second camera's pose is fitted to them (PnP in RANSAC, then refined on the
// inliers). Moving cars and the flow's failures fall out as outliers. What it is for: the
// direction the camera moved in, seen in the camera, against the direction the odometry moved
// in, seen in the vehicle, fixes the camera's pitch and yaw on the vehicle without any map
// (calib/cost/travel_direction_cost.h).
#pragma once

#include <Eigen/Geometry>
#include <optional>
#include <vector>

#include "calib/io/drive.h"
#include "calib/stereo/disparity.h"
#include "render/camera/stereo_rig.h"
#include "render/common/progress.h"

namespace roadcalib {

struct StereoMotionOptions {
  int frame_gap = 5;       // frames between the two images of a pair
  int frame_step = 2;      // a pair starts at every n-th frame of the drive
  int max_corners = 3000;  // Shi-Tomasi corners of the first image
  double corner_quality = 0.01;
  double min_corner_distance_px = 7.0;
  int flow_window_px = 21;
  int flow_levels = 4;
  double max_round_trip_px = 0.5;  // forward then backward flow must land this near its start
  double min_disparity_px = 2.0;   // farther points (about 200 m on KITTI) say nothing of depth
  double ransac_reprojection_px = 1.0;
  int ransac_iterations = 500;
  int min_inliers = 50;  // fewer: the pair gives no motion
  DisparityOptions disparity;
  bool Check() const;
};

struct StereoMotion {
  int first_frame = 0;  // the drive's frame numbers
  int second_frame = 0;
  double first_time_s = 0.0;
  double second_time_s = 0.0;
  Eigen::Isometry3d T_cam1_cam2 = Eigen::Isometry3d::Identity();  // the second camera's pose
  int inliers = 0;
};

// The second camera's pose in the first's frame, or nothing when too few points agree.
// first_disparity: ComputeDisparity of the first pair. Throws std::invalid_argument for options
// that fail Check() or images that are not 8-bit grey of one size.
std::optional<StereoMotion> EstimateStereoMotion(const cv::Mat& first,
                                                 const cv::Mat& first_disparity,
                                                 const cv::Mat& second, const StereoRig& rig,
                                                 const StereoMotionOptions& options);

// The motions of the drive's pairs (frame k and frame k + frame_gap, every frame_step frames),
// two pairs at a time; pairs without a motion are left out. Progress stage: "following the
// camera". Throws InputError where an image cannot be read.
std::vector<StereoMotion> EstimateDriveMotions(const Drive& drive,
                                               const StereoMotionOptions& options,
                                               const ProgressCallback& progress = {});

}  // namespace roadcalib
