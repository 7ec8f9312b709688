// The vehicle trajectory T_world_vehicle(t): time-stamped poses from odometry, interpolated on
// SE(3) (slerp + lerp) at any time inside them. Asking outside them is an error, not an
// extrapolation: the local map (paper eq. 2) must not be built from invented poses. The one
// exception is a loader's end tolerance, for sensors on their own clocks (KITTI: the first
// image and scan are stamped a few milliseconds before the first OXTS sample): within it, the
// end segments' motion is continued.
#pragma once

#include <Eigen/Geometry>
#include <vector>

namespace roadcalib {

class Trajectory {
 public:
  Trajectory() = default;
  // times_s must be finite and strictly increasing; throws std::invalid_argument (with the index
  // of the first offending sample) otherwise, or when the sizes differ.
  Trajectory(std::vector<double> times_s, std::vector<Eigen::Isometry3d> T_world_vehicle);

  bool empty() const { return times_s_.empty(); }
  std::size_t size() const { return times_s_.size(); }
  double StartTime() const { return times_s_.front(); }
  double EndTime() const { return times_s_.back(); }
  bool Covers(double t_s) const;
  // Queries up to this far beyond the first and last pose are answered by continuing the end
  // segment's motion (0 by default: none are).
  void set_end_tolerance_s(double seconds);
  double end_tolerance_s() const { return end_tolerance_s_; }

  // The pose at time t_s; throws std::out_of_range when t_s lies outside [StartTime, EndTime]
  // widened by the end tolerance.
  Eigen::Isometry3d T_world_vehicle(double t_s) const;

  // Length of the path driven between t0_s and t1_s (clamped to the trajectory), metres.
  double PathLengthM(double t0_s, double t1_s) const;
  // Distance driven from the first pose to time t_s (clamped to the trajectory), metres; the
  // path between samples is the straight segment, as interpolation makes it.
  double DistanceAtM(double t_s) const;

  // The same times and end tolerance with other poses (a refined odometry); throws
  // std::invalid_argument when there are not as many poses as times.
  Trajectory WithPoses(std::vector<Eigen::Isometry3d> T_world_vehicle) const;

  const std::vector<double>& times_s() const { return times_s_; }
  const std::vector<Eigen::Isometry3d>& poses() const { return T_world_vehicle_; }

 private:
  std::vector<double> times_s_;
  std::vector<Eigen::Isometry3d> T_world_vehicle_;
  std::vector<double> distance_m_;  // DistanceAtM at each sample
  double end_tolerance_s_ = 0.0;
};

}  // namespace roadcalib
