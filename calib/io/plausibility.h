// Physical bounds that input must lie within, so that a typo or a corrupt file is an error naming
// it, not a calibration of nonsense or a crash deep in the ray caster (Embree asserts on
// coordinates near 1e18 m).
#pragma once

#include <Eigen/Geometry>
#include <filesystem>
#include <string>

#include "calib/io/trajectory.h"

namespace roadcalib {

// A sensor on a vehicle lies within this distance of the vehicle's origin.
inline constexpr double kMaxRigOffsetM = 100.0;
// No vehicle drives faster (360 km/h): two poses that far apart in time are a jump in the data.
inline constexpr double kFastestVehicleMps = 100.0;
// No vehicle speeds up, brakes or turns harder (1.5 g; an emergency stop is about 1 g), measured
// between mean velocities over kAccelerationWindowS: over a window that long an INS's centimetre of
// noise is a few hundredths of a m/s, where the differences of single 100 Hz samples would make it
// hundreds of m/s^2. A jump of a few metres between two samples shows as such an acceleration.
inline constexpr double kHardestAccelerationMps2 = 15.0;
inline constexpr double kAccelerationWindowS = 0.5;
// A drive's trajectory stays within this distance of its first pose.
inline constexpr double kMaxDriveExtentM = 1.0e6;

// What is wrong with a sensor's pose on its vehicle (T_vehicle_lidar, T_cam_vehicle, a KITTI
// calibration file's R|T), or empty when it is plausible: finite, rigid, within kMaxRigOffsetM.
std::string RigTransformProblem(const Eigen::Isometry3d& T);

// Throws InputError naming `file` and the first implausible pose: not finite, farther than
// kMaxDriveExtentM from the first pose, moving faster than kFastestVehicleMps from the one
// before it, or accelerating harder than kHardestAccelerationMps2 (a drive shorter than two
// windows is not checked for that).
void CheckTrajectoryPlausible(const Trajectory& trajectory, const std::filesystem::path& file);

}  // namespace roadcalib
