// An extrinsic given in a file: YAML or JSON with a T_cam_vehicle transform
// ({matrix: [16 numbers]} or {xyz_m: [3], rpy_deg: [3]}), as calibration.json holds it.
#pragma once

#include <Eigen/Geometry>
#include <filesystem>

namespace roadcalib {

// Throws InputError naming the file and field when it is missing or malformed.
Eigen::Isometry3d ReadExtrinsicFile(const std::filesystem::path& file);

}  // namespace roadcalib
