#include "calib/io/plausibility.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

#include "calib/io/input_error.h"

namespace roadcalib {

namespace {

std::string Metres(double value) {
  std::ostringstream text;
  text.precision(4);
  text << value << " m";
  return text.str();
}

}  // namespace

std::string RigTransformProblem(const Eigen::Isometry3d& T) {
  if (!T.matrix().allFinite()) return "the transform holds a number that is not finite";
  const Eigen::Matrix3d R = T.linear();
  if ((R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() > 1e-3 ||
      R.determinant() < 0.0) {
    return "the rotation is not a rotation matrix";
  }
  const double offset = T.translation().norm();
  if (offset > kMaxRigOffsetM) {
    return "a translation of " + Metres(offset) + " is not a sensor on a vehicle (at most " +
           Metres(kMaxRigOffsetM) + ")";
  }
  return "";
}

namespace {

// The mean velocity over [times[first], times[last]], the first window of at least
// kAccelerationWindowS that starts at `first`.
struct WindowVelocity {
  double mid_s = 0.0;
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  std::size_t first = 0;
};

std::vector<WindowVelocity> WindowVelocities(const Trajectory& trajectory) {
  const auto& times = trajectory.times_s();
  const auto& poses = trajectory.poses();
  std::vector<WindowVelocity> windows;
  std::size_t last = 0;
  for (std::size_t first = 0; first < poses.size(); ++first) {
    last = std::max(last, first + 1);
    while (last < poses.size() && times[last] - times[first] < kAccelerationWindowS) ++last;
    if (last >= poses.size()) break;
    const double span = times[last] - times[first];
    windows.push_back({0.5 * (times[first] + times[last]),
                       (poses[last].translation() - poses[first].translation()) / span, first});
  }
  return windows;
}

// Throws when two mean velocities at least a window apart differ by more than a vehicle can.
void CheckAccelerationPlausible(const Trajectory& trajectory, const std::filesystem::path& file) {
  const std::vector<WindowVelocity> windows = WindowVelocities(trajectory);
  std::size_t later = 0;
  for (std::size_t k = 0; k < windows.size(); ++k) {
    later = std::max(later, k + 1);
    while (later < windows.size() && windows[later].mid_s - windows[k].mid_s < kAccelerationWindowS) {
      ++later;
    }
    if (later >= windows.size()) return;
    const double dt = windows[later].mid_s - windows[k].mid_s;
    const double acceleration = (windows[later].velocity - windows[k].velocity).norm() / dt;
    if (acceleration > kHardestAccelerationMps2) {
      const std::size_t i = windows[k].first;
      std::ostringstream problem;
      problem.precision(4);
      problem << "the poses after pose " << i << " (t = " << trajectory.times_s()[i]
              << " s) accelerate by " << acceleration << " m/s^2 (mean velocities over "
              << kAccelerationWindowS << " s, " << dt << " s apart), harder than any vehicle ("
              << kHardestAccelerationMps2 << " m/s^2); a jump in the positions";
      throw InputError(file, problem.str());
    }
  }
}

}  // namespace

void CheckTrajectoryPlausible(const Trajectory& trajectory, const std::filesystem::path& file) {
  const auto& times = trajectory.times_s();
  const auto& poses = trajectory.poses();
  for (std::size_t i = 0; i < poses.size(); ++i) {
    std::ostringstream where;
    where.precision(15);
    where << "pose " << i << " (t = " << times[i] << " s)";
    if (!poses[i].matrix().allFinite()) {
      throw InputError(file, where.str() + " holds a number that is not finite");
    }
    const double extent = (poses[i].translation() - poses.front().translation()).norm();
    if (extent > kMaxDriveExtentM) {
      throw InputError(file, where.str() + " lies " + Metres(extent) +
                                 " from the first pose: not one drive (at most " +
                                 Metres(kMaxDriveExtentM) + ")");
    }
    if (i == 0) continue;
    const double step = (poses[i].translation() - poses[i - 1].translation()).norm();
    const double speed = step / (times[i] - times[i - 1]);
    if (speed > kFastestVehicleMps) {
      std::ostringstream problem;
      problem.precision(4);
      problem << where.str() << " lies " << step << " m from pose " << i - 1 << ", "
              << times[i] - times[i - 1] << " s before it: " << speed
              << " m/s, faster than any vehicle (" << kFastestVehicleMps
              << " m/s); a jump in the positions";
      throw InputError(file, problem.str());
    }
  }
  CheckAccelerationPlausible(trajectory, file);
}

}  // namespace roadcalib
