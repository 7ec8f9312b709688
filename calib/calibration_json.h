// DIR/calibration.json: the machine-readable result of a calibration (ARCHITECTURE "Outputs"):
// every transform as a 4x4 matrix and xyz-rpy, the initial guess, costs before and after, the
// selected images, timings, the uncertainty, and the error against the ground truth when known.
#pragma once

#include <nlohmann/json.hpp>

#include <filesystem>
#include <optional>
#include <string>

#include "calib/calibrator.h"

namespace roadcalib {

struct CalibrationRecord {  // what calibration.json holds beyond the result itself
  std::string drive_name;
  std::filesystem::path drive_source;
  std::string format;
  std::string camera_name;
  std::string initial_guess_source;
  std::optional<Eigen::Isometry3d> ground_truth_T_cam_vehicle;
  std::vector<std::pair<std::string, Eigen::Isometry3d>> T_vehicle_lidar;  // name, transform
  std::string version;
};

// Translation (m) and rotation (rad) errors of an estimate, in total and per vehicle axis.
struct ExtrinsicError {
  double translation_m = 0.0;
  double rotation_rad = 0.0;
  Vector6d per_axis = Vector6d::Zero();  // the perturbation from the truth to the estimate
};
ExtrinsicError ErrorAgainst(const Eigen::Isometry3d& truth_T_cam_vehicle,
                            const Eigen::Isometry3d& estimate_T_cam_vehicle);

nlohmann::json CalibrationToJson(const CalibrationResult& result, const CalibrationRecord& record);

// Writes the JSON to FILE atomically (a temporary name, then a rename).
void WriteJsonFile(const nlohmann::json& json, const std::filesystem::path& file);

}  // namespace roadcalib
