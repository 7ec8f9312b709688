// The direction of travel, beyond the paper: the camera and the vehicle move together, so the
// direction the camera moved in between two images (its own stereo motion, StereoMotion) must be
// the direction the odometry moved the vehicle in, turned into the camera by the extrinsic. On a
// straight drive this fixes the camera's pitch and yaw on the vehicle (roll, a turn about the
// direction of travel, it cannot), with no map and no overlap: the two axes that a map built
// behind the car gets from the shape of its road alone (docs/real-roads.md).
//   f_travel = mean over the pairs of min(a, a_max)^2,
// a the angle in degrees between the camera's direction and the odometry's seen in the camera,
// a_max the truncation (a pair whose features were mostly a moving car).
#pragma once

#include <Eigen/Geometry>
#include <vector>

#include "calib/stereo/stereo_motion.h"

namespace roadcalib {

struct TravelDirectionOptions {
  double truncation_deg = 1.0;  // a_max
  double min_travel_m = 2.0;    // shorter motions (a stop) have no direction to speak of
  StereoMotionOptions motion;
  bool Check() const { return truncation_deg > 0 && min_travel_m > 0 && motion.Check(); }
};

// One pair of images: the camera's direction of travel and the odometry's motion between them.
struct TravelPair {
  int first_frame = 0;
  int second_frame = 0;
  Eigen::Vector3d camera_direction = Eigen::Vector3d::UnitZ();  // unit, frame `cam` at the first
  Eigen::Isometry3d T_vehicle1_vehicle2 = Eigen::Isometry3d::Identity();
};

// Pairs from the camera's motions and the trajectory (T_world_vehicle at the images' times);
// motions shorter than min_travel_m, by either measure, are left out.
std::vector<TravelPair> MakeTravelPairs(const std::vector<StereoMotion>& motions,
                                        const Trajectory& trajectory,
                                        const TravelDirectionOptions& options);

// The odometry's direction against the camera's, seen in the camera, in degrees: `right` about
// the camera's y axis (> 0: the odometry's lies to the camera's right), `down` about its x axis
// (> 0: below).
struct TravelResidual {
  double right_deg = 0.0;
  double down_deg = 0.0;
  double angle_deg = 0.0;  // between the two directions
};
TravelResidual TravelDirectionResidual(const TravelPair& pair,
                                       const Eigen::Isometry3d& T_cam_vehicle);

// f_travel at a candidate extrinsic; 0 when there are no pairs.
double TravelDirectionCost(const std::vector<TravelPair>& pairs,
                           const Eigen::Isometry3d& T_cam_vehicle,
                           const TravelDirectionOptions& options);

}  // namespace roadcalib
