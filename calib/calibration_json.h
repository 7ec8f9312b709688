// DIR/calibration.json: the machine-readable result of a calibration (ARCHITECTURE "Outputs"):
// every transform as a 4x4 matrix and xyz-rpy, the initial guess, costs before and after, the
// selected images, timings, the uncertainty, and the error against the ground truth when known.
#pragma once

#include <nlohmann/json.hpp>

#include <filesystem>
#include <optional>
#include <string>

#include "calib/calibrator.h"
#include "calib/io/drive_load_options.h"
#include "calib/io/extrinsic_formats.h"
#include "calib/io/input_digest.h"

namespace roadcalib {

// The loader options a drive was read with (the `roadcalib` arguments), so that `roadcalib
// report DIR` can read the same drive again.
struct DriveLoaderRecord {
  std::string format = "auto";  // auto | native | kitti-raw | kitti-odometry
  int camera = 0;
  std::string frames;         // "A:B", empty for all
  std::string lidar_azimuth;  // "MIN:MAX", empty for no crop
  std::string poses;          // KITTI odometry poses file, empty for the default
  double kitti_elevation_correction_deg = 0.0;
  std::string kitti_oxts_positions = OxtsPositionsName(DriveLoadOptions{}.oxts_positions);
};

// Where a result comes from, for the report's provenance.
struct RunProvenance {
  std::string command_line;  // as typed, each argument quoted where it needs it
  std::string commit;        // `git describe` of roadcalib's sources when the build was configured
  std::string dependencies;  // the libraries' versions the build found
  std::string date_utc;      // when the run ended, ISO 8601
  std::string machine;       // host name and cores
  InputDigest inputs;        // the drive's files the run read
};

struct CalibrationRecord {  // what calibration.json holds beyond the result itself
  std::string drive_name;
  std::filesystem::path drive_source;
  std::string format;
  std::string camera_name;
  std::string initial_guess_source;
  std::optional<Eigen::Isometry3d> ground_truth_T_cam_vehicle;
  std::vector<std::pair<std::string, Eigen::Isometry3d>> T_vehicle_lidar;  // name, transform
  std::string version;
  DriveLoaderRecord loader;
  std::string config_file;  // --config, empty when none
  ExtrinsicFrames frames;   // the frames' names in the ready-to-paste outputs
  RunProvenance provenance;
  // The options the calibration ran with (the report's configuration section); when unset the
  // JSON has no "configuration" and a reader gets the defaults.
  std::optional<CalibrationOptions> options;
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

// calibration.json read back: the result and the record as far as the file holds them (the
// report's input for `roadcalib report DIR`). Per candidate image only what the JSON keeps is
// filled (utility, U_van, voting lines, road fraction, flags, message); segments and the profile
// are not stored. Throws InputError naming the file and the field when it is missing or malformed.
struct CalibrationFile {
  CalibrationResult result;
  CalibrationRecord record;
  CalibrationOptions options;  // the recorded configuration over the defaults
};
CalibrationFile ReadCalibrationJson(const std::filesystem::path& file);

// Writes the JSON to FILE atomically (a temporary name, then a rename).
void WriteJsonFile(const nlohmann::json& json, const std::filesystem::path& file);

}  // namespace roadcalib
