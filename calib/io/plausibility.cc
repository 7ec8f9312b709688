#include "calib/io/plausibility.h"

#include <cmath>
#include <sstream>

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
}

}  // namespace roadcalib
