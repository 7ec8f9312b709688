// Puts the odometry into the LiDAR's own frame by registering the scans to each other.
//
// The map is built with T_world_vehicle(t) T_vehicle_lidar, the odometry (a GNSS/INS on KITTI)
// moved into the LiDAR by the data set's IMU-to-LiDAR calibration. An error E in that calibration
// (T_vehicle_lidar = T_true E) turns every motion the map is built from: in the frame the map
// assumes, the LiDAR moves R_E^-1 times the way it really moved. Over the 10-60 m between the
// sweep that scans a piece of road and the image that sees it, a tenth of a degree is 2-10 cm, up
// or across the road, and the camera's optimum follows it. The relative motions GICP measures
// between scans are the LiDAR's own; the rotation that takes the odometry's motions (in the
// assumed LiDAR frame) onto them is R_E.
//
// Why one rotation and not every scan's pose: a GNSS/INS is locally better than a scan matcher
// (about a centimetre and 0.02 degree over the map's window), while a scan matcher on a straight
// road slides along it (the road is a plane, the verge a pair of lines) and drifts by about half a
// per cent. What the registration has to fix is the same for every scan, so every pair of scans
// votes for it, and the odometry keeps its own scale and smoothness.
//
// On a straight drive the motions are all along the road, which fixes the heading and pitch of the
// LiDAR's direction of travel but not the roll about it; the estimate is the smallest rotation
// that explains the motions (the roll stays the data set's), and a roll about the direction of
// travel does not move the map relative to the sweeps anyway.
#pragma once

#include <Eigen/Geometry>
#include <cstddef>
#include <string>

#include "calib/io/drive.h"
#include "render/common/progress.h"

namespace roadcalib {

struct ScanRegistrationOptions {
  bool enabled = false;
  // The heading of the direction of travel rests on what fixes a scan across the road (verges,
  // kerbs, walls), its pitch on the road itself; false applies only the pitch part of the
  // correction (the heading found is still reported).
  bool correct_heading = true;
  double voxel_m = 0.3;        // scans are down-sampled to one point per voxel before GICP
  double min_range_m = 3.0;    // the vehicle itself
  double max_range_m = 40.0;
  int gap_scans = 5;           // each scan is registered to the one this many sweeps later
  double min_motion_m = 2.0;   // pairs that moved less than this say little about a direction
  double max_correspondence_m = 1.0;
  int max_iterations = 40;
  // Pairs whose direction of motion GICP puts further than this from the odometry's are dropped
  // (a slide along the road, a wrong minimum).
  double max_disagreement_deg = 2.0;
  int min_pairs = 5;            // fewer usable pairs: the odometry is left as it is
  // The map's sharpness is measured between scans this many sweeps apart.
  int sharpness_gap_scans = 20;
  bool Check() const {
    return voxel_m > 0 && min_range_m >= 0 && max_range_m > min_range_m && gap_scans >= 1 &&
           min_motion_m > 0 && max_correspondence_m > 0 && max_iterations >= 1 &&
           max_disagreement_deg > 0 && min_pairs >= 1 && sharpness_gap_scans >= 1;
  }
};

struct ScanRegistrationReport {
  std::size_t lidar_index = 0;
  std::size_t pairs = 0;       // pairs registered
  std::size_t pairs_used = 0;  // ... whose motion went into the estimate
  // false: too few pairs, or the correction would not sharpen the map; the odometry is unchanged
  bool applied = false;
  // R_E, the rotation that takes the odometry's motions onto the LiDAR's (in the LiDAR frame),
  // found whether or not it is applied:
  Eigen::Matrix3d R_lidar_correction = Eigen::Matrix3d::Identity();
  double correction_deg = 0.0;       // its angle
  double heading_deg = 0.0;          // its part about the LiDAR's z axis (+: to the left)
  bool heading_applied = true;       // false: the correction keeps only its pitch
  double pitch_deg = 0.0;            // ... about its y axis
  double median_residual_deg = 0.0;  // the pairs' directions about the estimate
  // The map's spread: the median distance of a scan's points to the surface of a scan
  // sharpness_gap_scans later, with the odometry as it was and as corrected.
  double spread_before_m = 0.0;
  double spread_after_m = 0.0;
  std::string message;               // why it was not applied, when it was not
};

// The registration of the drive's scans of LiDAR `lidar_index` (all of them, in time order) and
// the correction it finds. Throws std::invalid_argument on invalid options.
ScanRegistrationReport RegisterScans(const Drive& drive, std::size_t lidar_index,
                                     const ScanRegistrationOptions& options,
                                     const ProgressCallback& progress = {});

// The drive with its trajectory moved so that T_world_vehicle(t) T_vehicle_lidar is the LiDAR's
// pose with the correction: every pose is right-multiplied by T_vehicle_lidar R_E^-1
// T_vehicle_lidar^-1. Unchanged when the report was not applied.
Drive WithCorrectedTrajectory(const Drive& drive, const ScanRegistrationReport& report);

}  // namespace roadcalib
