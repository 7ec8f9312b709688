#include "calib/io/trajectory.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "render/geometry/rigid_transform.h"

namespace roadcalib {

Trajectory::Trajectory(std::vector<double> times_s, std::vector<Eigen::Isometry3d> T_world_vehicle)
    : times_s_(std::move(times_s)), T_world_vehicle_(std::move(T_world_vehicle)) {
  if (times_s_.size() != T_world_vehicle_.size()) {
    throw std::invalid_argument("trajectory has " + std::to_string(times_s_.size()) +
                                " times but " + std::to_string(T_world_vehicle_.size()) +
                                " poses");
  }
  for (std::size_t i = 0; i < times_s_.size(); ++i) {
    if (!std::isfinite(times_s_[i])) {
      throw std::invalid_argument("pose " + std::to_string(i) + " has a non-finite time");
    }
    if (i > 0 && !(times_s_[i] > times_s_[i - 1])) {
      std::ostringstream message;
      message.precision(15);
      message << "timestamps out of order: pose " << i << " at " << times_s_[i]
              << " s does not come after pose " << i - 1 << " at " << times_s_[i - 1] << " s";
      throw std::invalid_argument(message.str());
    }
  }
  distance_m_.resize(times_s_.size(), 0.0);
  for (std::size_t i = 1; i < times_s_.size(); ++i) {
    distance_m_[i] = distance_m_[i - 1] +
                     (T_world_vehicle_[i].translation() - T_world_vehicle_[i - 1].translation()).norm();
  }
}

bool Trajectory::Covers(double t_s) const {
  return !empty() && t_s >= times_s_.front() - end_tolerance_s_ &&
         t_s <= times_s_.back() + end_tolerance_s_;
}

void Trajectory::set_end_tolerance_s(double seconds) {
  if (!(seconds >= 0.0 && std::isfinite(seconds))) {
    throw std::invalid_argument("trajectory end tolerance must be finite and >= 0");
  }
  end_tolerance_s_ = seconds;
}

Eigen::Isometry3d Trajectory::T_world_vehicle(double t_s) const {
  if (!Covers(t_s)) {
    std::ostringstream message;
    message.precision(15);
    if (empty()) {
      message << "no poses to interpolate at " << t_s << " s";
    } else {
      message << "time " << t_s << " s lies outside the poses (" << StartTime() << " to "
              << EndTime() << " s)";
    }
    throw std::out_of_range(message.str());
  }
  if (size() == 1) return T_world_vehicle_.front();
  // Inside: the segment around t_s; within the tolerance beyond an end: the end segment, whose
  // interpolation parameter then lies outside [0, 1].
  const auto upper = std::upper_bound(times_s_.begin(), times_s_.end(), t_s);
  const std::size_t i1 = std::clamp<std::size_t>(static_cast<std::size_t>(upper - times_s_.begin()),
                                                 1, size() - 1);
  const std::size_t i0 = i1 - 1;
  const double s = (t_s - times_s_[i0]) / (times_s_[i1] - times_s_[i0]);
  return Interpolate(T_world_vehicle_[i0], T_world_vehicle_[i1], s);
}

double Trajectory::DistanceAtM(double t_s) const {
  if (empty() || t_s <= times_s_.front()) return 0.0;
  if (t_s >= times_s_.back()) return distance_m_.back();
  const auto upper = std::upper_bound(times_s_.begin(), times_s_.end(), t_s);
  const std::size_t i1 = static_cast<std::size_t>(upper - times_s_.begin());
  const std::size_t i0 = i1 - 1;
  const double s = (t_s - times_s_[i0]) / (times_s_[i1] - times_s_[i0]);
  return distance_m_[i0] + s * (distance_m_[i1] - distance_m_[i0]);
}

double Trajectory::PathLengthM(double t0_s, double t1_s) const {
  if (t1_s <= t0_s) return 0.0;
  return DistanceAtM(t1_s) - DistanceAtM(t0_s);
}

Trajectory Trajectory::WithPoses(std::vector<Eigen::Isometry3d> T_world_vehicle) const {
  Trajectory changed(times_s_, std::move(T_world_vehicle));
  changed.set_end_tolerance_s(end_tolerance_s_);
  return changed;
}

}  // namespace roadcalib
