// How the command line prints a transform: its 6-vector in metres and degrees.
#pragma once

#include <Eigen/Geometry>
#include <string>

namespace roadcalib::app {

// "xyz_m [x y z]  rpy_deg [roll pitch yaw]"
std::string XyzRpyText(const Eigen::Isometry3d& T);

}  // namespace roadcalib::app
