#include "calib/calibration_json.h"

#include <fstream>

#include "calib/io/input_error.h"
#include "calib/optim/extrinsic_perturbation.h"

namespace roadcalib {
namespace {

constexpr double kRadToDeg = 180.0 / M_PI;

nlohmann::json TransformJson(const Eigen::Isometry3d& T) {
  nlohmann::json matrix = nlohmann::json::array();
  for (int k = 0; k < 16; ++k) matrix.push_back(T.matrix()(k / 4, k % 4));
  const Vector6d v = ToXyzRpy(T);
  const Eigen::Quaterniond q(T.rotation());
  return {{"matrix", matrix},
          {"xyz_m", {v[0], v[1], v[2]}},
          {"rpy_deg", {v[3] * kRadToDeg, v[4] * kRadToDeg, v[5] * kRadToDeg}},
          {"quaternion_xyzw", {q.x(), q.y(), q.z(), q.w()}}};
}

nlohmann::json AxesJson(const Vector6d& v) {
  return {{"x_m", v[0]},          {"y_m", v[1]},           {"z_m", v[2]},
          {"roll_deg", v[3] * kRadToDeg}, {"pitch_deg", v[4] * kRadToDeg}, {"yaw_deg", v[5] * kRadToDeg}};
}

nlohmann::json CostsJson(const CostBreakdown& costs) {
  nlohmann::json terms = nlohmann::json::object();
  for (const TermValue& term : costs.terms) {
    terms[term.name] = {{"value", term.value}, {"weight", term.weight}, {"images_without_overlap", term.missing}};
  }
  return {{"total", costs.total}, {"terms", terms}};
}

}  // namespace

ExtrinsicError ErrorAgainst(const Eigen::Isometry3d& truth_T_cam_vehicle,
                            const Eigen::Isometry3d& estimate_T_cam_vehicle) {
  ExtrinsicError error;
  error.per_axis = ExtrinsicDelta(truth_T_cam_vehicle, estimate_T_cam_vehicle);
  error.translation_m = error.per_axis.head<3>().norm();
  error.rotation_rad = RotationAngle(truth_T_cam_vehicle * estimate_T_cam_vehicle.inverse());
  return error;
}

nlohmann::json CalibrationToJson(const CalibrationResult& result, const CalibrationRecord& record) {
  nlohmann::json json;
  json["roadcalib_version"] = record.version;
  json["status"] = ToString(result.status);
  json["message"] = result.message;
  json["drive"] = {{"name", record.drive_name},
                   {"source", record.drive_source.string()},
                   {"format", record.format},
                   {"camera", record.camera_name}};
  json["T_cam_vehicle"] = TransformJson(result.T_cam_vehicle);
  json["T_vehicle_cam"] = TransformJson(result.T_cam_vehicle.inverse());
  nlohmann::json lidars = nlohmann::json::object();
  for (const auto& [name, T_vehicle_lidar] : record.T_vehicle_lidar) {
    lidars[name] = TransformJson(result.T_cam_vehicle * T_vehicle_lidar);
  }
  json["T_cam_lidar"] = lidars;
  json["initial_guess"] = {{"source", record.initial_guess_source},
                           {"T_cam_vehicle", TransformJson(result.initial_T_cam_vehicle)},
                           {"T_vehicle_cam", TransformJson(result.initial_T_cam_vehicle.inverse())}};
  json["change_from_initial"] = AxesJson(result.delta);
  json["costs"] = {{"initial", CostsJson(result.initial_costs)}, {"final", CostsJson(result.final_costs)}};
  json["optimisation"] = {{"evaluations", result.evaluations}, {"termination", result.termination}};
  json["uncertainty"] = AxesJson(result.uncertainty);
  nlohmann::json images = nlohmann::json::array();
  for (std::size_t k : result.selection.selected) {
    const ImageAnalysis& image = result.selection.images[k];
    images.push_back({{"frame", image.frame_index},
                      {"timestamp_s", image.timestamp_s},
                      {"utility", image.utility},
                      {"voting_lines", image.vanishing.voting_lines},
                      {"road_fraction", image.road_fraction},
                      {"plane_found", image.plane.found}});
  }
  json["selected_images"] = images;
  json["map"] = {{"points", result.map_points}, {"road_points", result.road_points}};
  nlohmann::json timings = nlohmann::json::object();
  double total = 0.0;
  for (const StageTiming& timing : result.timings) {
    timings[timing.stage] = timing.seconds;
    total += timing.seconds;
  }
  timings["total"] = total;
  json["timings_s"] = timings;
  if (record.ground_truth_T_cam_vehicle) {
    const ExtrinsicError error = ErrorAgainst(*record.ground_truth_T_cam_vehicle, result.T_cam_vehicle);
    const ExtrinsicError initial =
        ErrorAgainst(*record.ground_truth_T_cam_vehicle, result.initial_T_cam_vehicle);
    json["ground_truth"] = {{"T_cam_vehicle", TransformJson(*record.ground_truth_T_cam_vehicle)}};
    json["error"] = {{"translation_m", error.translation_m},
                     {"rotation_deg", error.rotation_rad * kRadToDeg},
                     {"per_axis", AxesJson(error.per_axis)},
                     {"initial_translation_m", initial.translation_m},
                     {"initial_rotation_deg", initial.rotation_rad * kRadToDeg}};
  }
  return json;
}

void WriteJsonFile(const nlohmann::json& json, const std::filesystem::path& file) {
  std::filesystem::path partial = file;
  partial += ".partial";
  {
    std::ofstream out(partial, std::ios::trunc);
    out << json.dump(2) << "\n";
    if (!out) throw InputError(file, "could not write");
  }
  std::filesystem::rename(partial, file);
}

}  // namespace roadcalib
