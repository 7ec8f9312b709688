#include "calib/calibration_json.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <limits>
#include <set>
#include <type_traits>

#include "calib/io/input_error.h"
#include "calib/io/plausibility.h"
#include "calib/io/output_folder.h"
#include "calib/optim/extrinsic_perturbation.h"
#include "calib/verdict.h"
#include "render/common/angles.h"

namespace roadcalib {
namespace {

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
  nlohmann::json names = nlohmann::json::array();
  for (const TermValue& term : costs.terms) names.push_back(term.name);
  return {{"total", costs.total}, {"terms", terms}, {"term_order", names}};
}

nlohmann::json VectorJson(const Vector6d& v) { return {v[0], v[1], v[2], v[3], v[4], v[5]}; }

// Every analysed image with what the report's selection section shows; rank 0: not chosen.
nlohmann::json CandidatesJson(const ImageSelection& selection) {
  std::vector<int> rank(selection.images.size(), 0);
  for (std::size_t r = 0; r < selection.selected.size(); ++r) rank[selection.selected[r]] = int(r) + 1;
  nlohmann::json images = nlohmann::json::array();
  for (std::size_t i = 0; i < selection.images.size(); ++i) {
    const ImageAnalysis& a = selection.images[i];
    images.push_back({{"frame", a.frame_index},
                      {"timestamp_s", a.timestamp_s},
                      {"distance_m", a.distance_m},
                      {"rank", rank[i]},
                      {"utility", a.utility},
                      {"u_van", a.vanishing.confidence},
                      {"voting_lines", a.vanishing.voting_lines},
                      {"segments", a.segments.size()},
                      {"road_found", a.road_found},
                      {"vanishing_found", a.vanishing.found},
                      {"road_fraction", a.road_fraction},
                      {"few_markings", a.few_markings},
                      {"plane_found", a.plane.found},
                      {"plane_distance_m", a.plane.distance_m},
                      {"message", a.message}});
  }
  return {{"images", images},
          {"random", selection.random},
          {"spacing_relaxed", selection.spacing_relaxed},
          {"few_markings", selection.few_markings},
          {"message", selection.message},
          {"seconds", selection.seconds}};
}

nlohmann::json TraceJson(const std::vector<TraceEntry>& trace) {
  nlohmann::json entries = nlohmann::json::array();  // [level, evaluation, total, delta...]
  for (const TraceEntry& e : trace) {
    nlohmann::json row = {e.level, e.evaluation, e.total};
    for (int k = 0; k < 6; ++k) row.push_back(e.delta[k]);
    entries.push_back(row);
  }
  return {{"columns", {"level", "evaluation", "total", "dx_m", "dy_m", "dz_m", "droll_rad",
                       "dpitch_rad", "dyaw_rad"}},
          {"rows", entries}};
}

nlohmann::json SweepsJson(const std::vector<CostSweep>& sweeps) {
  nlohmann::json out = nlohmann::json::array();
  for (const CostSweep& sweep : sweeps) {
    out.push_back({{"axis", sweep.axis},
                   {"offsets", sweep.offsets},
                   {"total", sweep.total},
                   {"names", sweep.names},
                   {"terms", sweep.terms}});
  }
  return out;
}

nlohmann::json ConsistencyJson(const ConsistencyCheck& c) {
  return {{"run", c.run},           {"not_run", c.not_run},
          {"first", c.first},       {"second", c.second},
          {"converged", c.converged}, {"message", c.message},
          {"mismatch", VectorJson(c.mismatch)}, {"mismatch_axes", AxesJson(c.mismatch)},
          {"mismatch_m", c.mismatch_m}, {"mismatch_deg", c.mismatch_deg},
          {"seconds", c.seconds}};
}

// The self-checks' measurements; vectors in metres and radians ("delta" as the optimiser's),
// with the same in metres and degrees beside them for reading.
nlohmann::json SelfChecksJson(const SelfCheckResults& checks) {
  const RepeatabilityCheck& r = checks.repeatability;
  nlohmann::json starts = nlohmann::json::array();
  for (const StartOutcome& s : r.starts) {
    starts.push_back({{"start_offset", VectorJson(s.start_offset)},
                      {"delta", VectorJson(s.delta)},
                      {"total", s.total},
                      {"converged", s.converged},
                      {"message", s.message},
                      {"kept", s.kept},
                      {"from_kept", VectorJson(s.from_kept)},
                      {"from_kept_m", s.from_kept_m},
                      {"from_kept_deg", s.from_kept_deg}});
  }
  return {{"repeatability",
           {{"run", r.run},
            {"not_run", r.not_run},
            {"starts", starts},
            {"spread", VectorJson(r.spread)},
            {"spread_axes", AxesJson(r.spread)},
            {"largest_m", r.largest_m},
            {"largest_deg", r.largest_deg},
            {"converged", r.converged}}},
          {"stereo", ConsistencyJson(checks.stereo)},
          {"split", ConsistencyJson(checks.split)},
          {"seconds", checks.seconds}};
}

nlohmann::json VerdictJson(const Verdict& verdict) {
  nlohmann::json checks = nlohmann::json::array();
  for (const VerdictCheck& check : verdict.checks) {
    checks.push_back({{"name", check.name},
                      {"state", ToString(check.state)},
                      {"passed", check.state == VerdictCheck::State::kPassed},
                      {"detail", check.detail},
                      {"next_step", check.next_step}});
  }
  return {{"level", ToString(verdict.level)},
          {"checks", checks},
          {"reasons", verdict.reasons},
          {"notes", verdict.notes},
          {"next_step", verdict.next_step}};
}

nlohmann::json OptionsJson(const CalibrationOptions& o, const std::string& config_file) {
  nlohmann::json schedule = nlohmann::json::array();
  for (const PyramidLevel& level : o.schedule) {
    schedule.push_back({{"scale", level.scale},
                        {"blur_sigma_px", level.blur_sigma_px},
                        {"max_evaluations", level.max_evaluations}});
  }
  return {{"config_file", config_file},
          {"images", o.selection.choice.count},
          {"random_selection", o.selection.choice.random},
          {"road_mask_fill_holes", o.selection.analysis.road.mask_fill_holes_fraction},
          {"min_spacing_s", o.selection.choice.min_spacing_s},
          {"min_spacing_m", o.selection.choice.min_spacing_m},
          {"costs",
           {{"use_edge", o.costs.use_edge},
            {"use_nid", o.costs.use_nid},
            {"use_plane", o.costs.use_plane},
            {"use_geometry", o.costs.use_geometry},
            {"k_geometry", o.costs.k_geometry},
            {"use_travel", o.costs.use_travel},
            {"k_travel", o.costs.k_travel},
            {"travel_truncation_deg", o.costs.travel.truncation_deg},
            {"travel_frame_gap", o.costs.travel.motion.frame_gap},
            {"travel_frame_step", o.costs.travel.motion.frame_step},
            {"geometry_truncation_m", o.costs.geometry.truncation_m},
            {"geometry_max_depth_m", o.costs.geometry.points.max_depth_m},
            {"geometry_max_height_m", o.costs.geometry.points.max_height_m},
            {"k_edge", o.costs.k_edge},
            {"k_nid", o.costs.k_nid},
            {"k_plane", o.costs.k_plane},
            {"edge_border_px", o.costs.edge.border_px},
            {"edge_gap_close_px", o.costs.edge.gap_close_px},
            {"nid_smoothed_render", o.costs.nid.smoothed_render},
            {"edges", ToString(o.costs.edge.edges)},
            {"edge_normalise", o.costs.edge.normalise},
            {"camera_marking_edges", o.costs.edge.camera_marking_edges},
            {"plane_form", ToString(o.costs.plane.form)}}},
          {"render",
           {{"ray_cast", o.ray_cast},
            {"blend", o.splat.blend},
            {"visibility_oversampling", o.visibility_oversampling}}},
          {"optimizer",
           {{"algorithm", o.minimizer.algorithm},
            {"lower", VectorJson(o.minimizer.lower)},
            {"upper", VectorJson(o.minimizer.upper)},
            {"max_restarts", o.max_restarts},
            {"along_road_probe", o.along_road_probe},
            {"along_road_probe_drop", o.along_road_probe_drop},
            {"along_road_fit", o.along_road_fit},
            {"along_road_fit_range_m", o.along_road_fit_range_m},
            {"along_road_fit_steps_per_side", o.along_road_fit_steps_per_side},
            {"along_road_fit_windows", o.along_road_fit_windows}}},
          {"schedule", schedule},
          {"map",
           {{"window_behind_m", o.map.window_behind_m},
            {"window_ahead_m", o.map.window_ahead_m},
            {"min_range_m", o.map.min_range_m},
            {"max_range_m", o.map.max_range_m},
            {"voxel_m", o.map.voxel_m},
            {"disc_radius_factor", o.map.discs.radius_factor},
            {"keep_marking_relief", o.map.discs.keep_marking_relief},
            {"stretch_road_intensity", o.stretch_road_intensity},
            {"remove_moving_objects", o.map.free_space.enabled},
            {"normalise_laser_gains", o.map.laser_gain.enabled},
            {"register_scans", o.map.registration.enabled},
            {"register_scans_heading", o.map.registration.correct_heading},
            {"level_on_road", o.map.levelling.enabled},
            {"intensity_radius_m", o.map.intensity_radius_m}}},
          {"checks",
           {{"starts", o.checks.starts},
            {"start_offset_m", o.checks.start_offset_m},
            {"start_offset_deg", o.checks.start_offset_deg},
            {"stereo", o.checks.stereo},
            {"split", o.checks.split},
            {"time_budget_s", o.checks.time_budget_s}}},
          {"sweep",
           {{"enabled", o.sweep.enabled},
            {"range_m", o.sweep.range_m},
            {"range_rad", o.sweep.range_rad},
            {"steps_per_side", o.sweep.steps_per_side},
            {"rise", o.sweep.rise},
            {"max_reoptimisations", o.sweep.max_reoptimisations}}}};
}

template <typename T>
struct IsVectorOfWholeNumbers : std::false_type {};
template <typename U>
struct IsVectorOfWholeNumbers<std::vector<U>>
    : std::bool_constant<std::is_integral_v<U> && !std::is_same_v<U, bool>> {};

// Reading back: every access names the field in the InputError.
class Reader {
 public:
  explicit Reader(std::filesystem::path file) : file_(std::move(file)) {}

  const nlohmann::json& At(const nlohmann::json& node, const std::string& key,
                           const std::string& where) const {
    if (!node.is_object() || !node.contains(key)) Fail(where + key, "is missing");
    return node.at(key);
  }
  template <typename T>
  T Get(const nlohmann::json& node, const std::string& key, const std::string& where) const {
    return As<T>(At(node, key, where), where + key);
  }
  template <typename T>
  T GetOr(const nlohmann::json& node, const std::string& key, T fallback) const {
    if (!node.is_object() || !node.contains(key) || node.at(key).is_null()) return fallback;
    return As<T>(node.at(key), key);
  }
  // A value as T. A whole number must be one, and fit T: nlohmann's get<int> of 1e30 would be
  // undefined behaviour.
  template <typename T>
  T As(const nlohmann::json& value, const std::string& field) const {
    if constexpr (IsVectorOfWholeNumbers<T>::value) {
      if (!value.is_array()) Fail(field, "is not a list");
      T values;
      for (const nlohmann::json& element : value) {
        values.push_back(As<typename T::value_type>(element, field + "[]"));
      }
      return values;
    }
    if constexpr (std::is_integral_v<T> && !std::is_same_v<T, bool>) {
      if (value.is_number_float()) {
        const double number = value.get<double>();
        if (!(number == std::floor(number) &&
              number >= static_cast<double>(std::numeric_limits<T>::min()) &&
              number <= static_cast<double>(std::numeric_limits<T>::max()))) {
          Fail(field, "is not a whole number within range");
        }
        return static_cast<T>(number);
      }
      if (value.is_number_integer()) {
        const bool fits = value.is_number_unsigned()
                              ? value.get<std::uint64_t>() <=
                                    static_cast<std::uint64_t>(std::numeric_limits<T>::max())
                              : value.get<std::int64_t>() >= static_cast<std::int64_t>(
                                                                 std::numeric_limits<T>::min()) &&
                                    (std::is_unsigned_v<T> ||
                                     value.get<std::int64_t>() <= static_cast<std::int64_t>(
                                                                      std::numeric_limits<T>::max()));
        if (!fits) Fail(field, "is not a whole number within range");
      }
    }
    try {
      return value.get<T>();
    } catch (const nlohmann::json::exception& error) {
      Fail(field, std::string("has the wrong type (") + error.what() + ")");
    }
  }
  Eigen::Isometry3d Transform(const nlohmann::json& node, const std::string& where) const {
    const std::vector<double> m = Get<std::vector<double>>(node, "matrix", where + ".");
    if (m.size() != 16) Fail(where + ".matrix", "must hold 16 numbers");
    Eigen::Matrix4d matrix;
    for (int k = 0; k < 16; ++k) matrix(k / 4, k % 4) = m[static_cast<std::size_t>(k)];
    Eigen::Isometry3d T;
    if (!TryMakeIsometry(matrix, &T)) Fail(where + ".matrix", "is not a rigid transform");
    if (const std::string problem = RigTransformProblem(T); !problem.empty()) {
      Fail(where + ".matrix", "is not a sensor's pose on a vehicle: " + problem);
    }
    return T;
  }
  Vector6d Axes(const nlohmann::json& node, const std::string& where) const {
    const char* keys[6] = {"x_m", "y_m", "z_m", "roll_deg", "pitch_deg", "yaw_deg"};
    Vector6d v;
    for (int k = 0; k < 6; ++k) v[k] = Get<double>(node, keys[k], where + ".") / (k < 3 ? 1.0 : kRadToDeg);
    return v;
  }
  Vector6d Vector(const nlohmann::json& node, const std::string& key, const std::string& where) const {
    const std::vector<double> values = Get<std::vector<double>>(node, key, where);
    if (values.size() != 6) Fail(where + key, "must hold 6 numbers");
    return Eigen::Map<const Vector6d>(values.data());
  }
  CostBreakdown Costs(const nlohmann::json& node, const std::string& where) const {
    CostBreakdown costs;
    costs.total = Get<double>(node, "total", where + ".");
    const nlohmann::json& terms = At(node, "terms", where + ".");
    std::vector<std::string> order = GetOr<std::vector<std::string>>(node, "term_order", {});
    if (order.empty()) {
      for (auto it = terms.begin(); it != terms.end(); ++it) order.push_back(it.key());
    }
    for (const std::string& name : order) {
      const nlohmann::json& term = At(terms, name, where + ".terms.");
      costs.terms.push_back({name, Get<double>(term, "value", where + ".terms." + name + "."),
                             Get<double>(term, "weight", where + ".terms." + name + "."),
                             GetOr<int>(term, "images_without_overlap", 0)});
    }
    return costs;
  }
  [[noreturn]] void Fail(const std::string& field, const std::string& problem) const {
    throw InputError(file_, "field '" + field + "' " + problem);
  }

 private:
  std::filesystem::path file_;
};

ConsistencyCheck ReadConsistency(const nlohmann::json& c, const std::string& where,
                                 const Reader& r) {
  ConsistencyCheck check;
  check.run = r.GetOr<bool>(c, "run", false);
  check.not_run = r.GetOr<std::string>(c, "not_run", "");
  check.first = r.GetOr<std::string>(c, "first", "");
  check.second = r.GetOr<std::string>(c, "second", "");
  check.converged = r.GetOr<bool>(c, "converged", false);
  check.message = r.GetOr<std::string>(c, "message", "");
  if (c.contains("mismatch")) check.mismatch = r.Vector(c, "mismatch", where);
  check.mismatch_m = r.GetOr<double>(c, "mismatch_m", 0.0);
  check.mismatch_deg = r.GetOr<double>(c, "mismatch_deg", 0.0);
  check.seconds = r.GetOr<double>(c, "seconds", 0.0);
  return check;
}

SelfCheckResults ReadSelfChecks(const nlohmann::json& j, const Reader& r) {
  SelfCheckResults checks;
  if (j.contains("repeatability")) {
    const nlohmann::json& k = j["repeatability"];
    RepeatabilityCheck& rep = checks.repeatability;
    rep.run = r.GetOr<bool>(k, "run", false);
    rep.not_run = r.GetOr<std::string>(k, "not_run", "");
    const std::string where = "self_checks.repeatability.starts[].";
    for (const nlohmann::json& s : k.value("starts", nlohmann::json::array())) {
      StartOutcome o;
      o.start_offset = r.Vector(s, "start_offset", where);
      o.delta = r.Vector(s, "delta", where);
      o.total = r.Get<double>(s, "total", where);
      o.converged = r.GetOr<bool>(s, "converged", false);
      o.message = r.GetOr<std::string>(s, "message", "");
      o.kept = r.GetOr<bool>(s, "kept", false);
      o.from_kept = r.Vector(s, "from_kept", where);
      o.from_kept_m = r.GetOr<double>(s, "from_kept_m", 0.0);
      o.from_kept_deg = r.GetOr<double>(s, "from_kept_deg", 0.0);
      rep.starts.push_back(o);
    }
    if (k.contains("spread")) rep.spread = r.Vector(k, "spread", "self_checks.repeatability.");
    rep.largest_m = r.GetOr<double>(k, "largest_m", 0.0);
    rep.largest_deg = r.GetOr<double>(k, "largest_deg", 0.0);
    rep.converged = r.GetOr<int>(k, "converged", 0);
  }
  if (j.contains("stereo")) checks.stereo = ReadConsistency(j["stereo"], "self_checks.stereo.", r);
  if (j.contains("split")) checks.split = ReadConsistency(j["split"], "self_checks.split.", r);
  checks.seconds = r.GetOr<double>(j, "seconds", 0.0);
  return checks;
}

CalibrationResult::Status StatusFromString(const std::string& text, const Reader& reader) {
  for (const auto status : {CalibrationResult::Status::kConverged, CalibrationResult::Status::kNotConverged,
                            CalibrationResult::Status::kFailed}) {
    if (ToString(status) == text) return status;
  }
  reader.Fail("status", "is '" + text + "', not a status roadcalib writes");
}

CalibrationOptions ReadOptions(const nlohmann::json& c, const Reader& r) {
  CalibrationOptions o;
  o.selection.choice.count = r.GetOr<int>(c, "images", o.selection.choice.count);
  o.selection.choice.random = r.GetOr<bool>(c, "random_selection", o.selection.choice.random);
  o.selection.analysis.road.mask_fill_holes_fraction = r.GetOr<double>(
      c, "road_mask_fill_holes", o.selection.analysis.road.mask_fill_holes_fraction);
  o.selection.choice.min_spacing_s = r.GetOr<double>(c, "min_spacing_s", o.selection.choice.min_spacing_s);
  o.selection.choice.min_spacing_m = r.GetOr<double>(c, "min_spacing_m", o.selection.choice.min_spacing_m);
  if (c.contains("costs")) {
    const nlohmann::json& k = c["costs"];
    o.costs.use_edge = r.GetOr<bool>(k, "use_edge", o.costs.use_edge);
    o.costs.use_nid = r.GetOr<bool>(k, "use_nid", o.costs.use_nid);
    o.costs.use_plane = r.GetOr<bool>(k, "use_plane", o.costs.use_plane);
    o.costs.k_edge = r.GetOr<double>(k, "k_edge", o.costs.k_edge);
    o.costs.k_nid = r.GetOr<double>(k, "k_nid", o.costs.k_nid);
    o.costs.k_plane = r.GetOr<double>(k, "k_plane", o.costs.k_plane);
    o.costs.use_geometry = r.GetOr<bool>(k, "use_geometry", o.costs.use_geometry);
    o.costs.k_geometry = r.GetOr<double>(k, "k_geometry", o.costs.k_geometry);
    o.costs.use_travel = r.GetOr<bool>(k, "use_travel", o.costs.use_travel);
    o.costs.k_travel = r.GetOr<double>(k, "k_travel", o.costs.k_travel);
    o.costs.travel.truncation_deg =
        r.GetOr<double>(k, "travel_truncation_deg", o.costs.travel.truncation_deg);
    o.costs.travel.motion.frame_gap =
        r.GetOr<int>(k, "travel_frame_gap", o.costs.travel.motion.frame_gap);
    o.costs.travel.motion.frame_step =
        r.GetOr<int>(k, "travel_frame_step", o.costs.travel.motion.frame_step);
    o.costs.geometry.truncation_m =
        r.GetOr<double>(k, "geometry_truncation_m", o.costs.geometry.truncation_m);
    o.costs.geometry.points.max_depth_m =
        r.GetOr<double>(k, "geometry_max_depth_m", o.costs.geometry.points.max_depth_m);
    o.costs.geometry.points.max_height_m =
        r.GetOr<double>(k, "geometry_max_height_m", o.costs.geometry.points.max_height_m);
    o.costs.edge.border_px = r.GetOr<int>(k, "edge_border_px", o.costs.edge.border_px);
    o.costs.edge.gap_close_px = r.GetOr<int>(k, "edge_gap_close_px", o.costs.edge.gap_close_px);
    o.costs.nid.smoothed_render =
        r.GetOr<bool>(k, "nid_smoothed_render", o.costs.nid.smoothed_render);
    o.costs.edge.normalise = r.GetOr<bool>(k, "edge_normalise", o.costs.edge.normalise);
    o.costs.edge.camera_marking_edges =
        r.GetOr<bool>(k, "camera_marking_edges", o.costs.edge.camera_marking_edges);
    if (k.contains("edges")) {
      const std::string name = r.Get<std::string>(k, "edges", "configuration.costs.");
      const auto edges = EdgesFromString(name);
      if (!edges) r.Fail("configuration.costs.edges", "is '" + name + "', not gradient, canny or paint");
      o.costs.edge.edges = *edges;
    }
    if (k.contains("plane_form")) {
      const std::string name = r.Get<std::string>(k, "plane_form", "configuration.costs.");
      const auto form = PlaneFormFromString(name);
      if (!form) {
        r.Fail("configuration.costs.plane_form",
               "is '" + name + "', not huber, absolute or signed_sum");
      }
      o.costs.plane.form = *form;
    }
  }
  if (c.contains("render")) {
    const nlohmann::json& k = c["render"];
    o.ray_cast = r.GetOr<bool>(k, "ray_cast", o.ray_cast);
    o.splat.blend = r.GetOr<bool>(k, "blend", o.splat.blend);
    o.visibility_oversampling =
        r.GetOr<double>(k, "visibility_oversampling", o.visibility_oversampling);
  }
  if (c.contains("optimizer")) {
    const nlohmann::json& k = c["optimizer"];
    o.minimizer.algorithm = r.GetOr<std::string>(k, "algorithm", o.minimizer.algorithm);
    if (k.contains("lower")) o.minimizer.lower = r.Vector(k, "lower", "configuration.optimizer.");
    if (k.contains("upper")) o.minimizer.upper = r.Vector(k, "upper", "configuration.optimizer.");
    o.max_restarts = r.GetOr<int>(k, "max_restarts", o.max_restarts);
    o.along_road_probe = r.GetOr<bool>(k, "along_road_probe", o.along_road_probe);
    o.along_road_probe_drop = r.GetOr<double>(k, "along_road_probe_drop", o.along_road_probe_drop);
    o.along_road_fit = r.GetOr<bool>(k, "along_road_fit", o.along_road_fit);
    o.along_road_fit_range_m =
        r.GetOr<double>(k, "along_road_fit_range_m", o.along_road_fit_range_m);
    o.along_road_fit_steps_per_side =
        r.GetOr<int>(k, "along_road_fit_steps_per_side", o.along_road_fit_steps_per_side);
    o.along_road_fit_windows = r.GetOr<int>(k, "along_road_fit_windows", o.along_road_fit_windows);
  }
  if (c.contains("schedule")) {
    o.schedule.clear();
    for (const nlohmann::json& level : c["schedule"]) {
      o.schedule.push_back({r.Get<double>(level, "scale", "configuration.schedule[]."),
                            r.Get<double>(level, "blur_sigma_px", "configuration.schedule[]."),
                            r.Get<int>(level, "max_evaluations", "configuration.schedule[].")});
    }
  }
  if (c.contains("map")) {
    const nlohmann::json& k = c["map"];
    o.map.window_behind_m = r.GetOr<double>(k, "window_behind_m", o.map.window_behind_m);
    o.map.window_ahead_m = r.GetOr<double>(k, "window_ahead_m", o.map.window_ahead_m);
    o.map.min_range_m = r.GetOr<double>(k, "min_range_m", o.map.min_range_m);
    o.map.max_range_m = r.GetOr<double>(k, "max_range_m", o.map.max_range_m);
    o.map.voxel_m = r.GetOr<double>(k, "voxel_m", o.map.voxel_m);
    o.map.discs.radius_factor = r.GetOr<double>(k, "disc_radius_factor", o.map.discs.radius_factor);
    o.map.discs.keep_marking_relief =
        r.GetOr<bool>(k, "keep_marking_relief", o.map.discs.keep_marking_relief);
    o.stretch_road_intensity = r.GetOr<bool>(k, "stretch_road_intensity", o.stretch_road_intensity);
    o.map.free_space.enabled = r.GetOr<bool>(k, "remove_moving_objects", o.map.free_space.enabled);
    o.map.laser_gain.enabled = r.GetOr<bool>(k, "normalise_laser_gains", o.map.laser_gain.enabled);
    o.map.registration.enabled = r.GetOr<bool>(k, "register_scans", o.map.registration.enabled);
    o.map.levelling.enabled = r.GetOr<bool>(k, "level_on_road", o.map.levelling.enabled);
    o.map.registration.correct_heading =
        r.GetOr<bool>(k, "register_scans_heading", o.map.registration.correct_heading);
    o.map.intensity_radius_m = r.GetOr<double>(k, "intensity_radius_m", o.map.intensity_radius_m);
  }
  if (c.contains("sweep")) {
    const nlohmann::json& k = c["sweep"];
    o.sweep.enabled = r.GetOr<bool>(k, "enabled", o.sweep.enabled);
    o.sweep.range_m = r.GetOr<double>(k, "range_m", o.sweep.range_m);
    o.sweep.range_rad = r.GetOr<double>(k, "range_rad", o.sweep.range_rad);
    o.sweep.steps_per_side = r.GetOr<int>(k, "steps_per_side", o.sweep.steps_per_side);
    o.sweep.rise = r.GetOr<double>(k, "rise", o.sweep.rise);
    o.sweep.max_reoptimisations =
        r.GetOr<int>(k, "max_reoptimisations", o.sweep.max_reoptimisations);
  }
  if (c.contains("checks")) {
    const nlohmann::json& k = c["checks"];
    o.checks.starts = r.GetOr<int>(k, "starts", o.checks.starts);
    o.checks.start_offset_m = r.GetOr<double>(k, "start_offset_m", o.checks.start_offset_m);
    o.checks.start_offset_deg = r.GetOr<double>(k, "start_offset_deg", o.checks.start_offset_deg);
    o.checks.stereo = r.GetOr<bool>(k, "stereo", o.checks.stereo);
    o.checks.split = r.GetOr<bool>(k, "split", o.checks.split);
    o.checks.time_budget_s = r.GetOr<double>(k, "time_budget_s", o.checks.time_budget_s);
  }
  return o;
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
  // The verdict the report shows at its top (calib/verdict.h), with its default thresholds and
  // the calibration's significant rise; it never reads the ground truth ("error" below is
  // reported beside it).
  json["verdict"] = VerdictJson(JudgeCalibration(
      result, record.options ? VerdictOptionsFor(*record.options) : VerdictOptions{}));
  json["self_checks"] = SelfChecksJson(result.checks);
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
  json["frame_names"] = {{"vehicle", record.frames.vehicle}, {"camera", record.frames.camera}};
  const RunProvenance& run = record.provenance;
  json["provenance"] = {{"command_line", run.command_line}, {"commit", run.commit},
                        {"dependencies", run.dependencies}, {"date_utc", run.date_utc},
                        {"machine", run.machine}};
  if (!run.inputs.sha256.empty()) {
    json["provenance"]["inputs"] = {{"sha256", run.inputs.sha256}, {"files", run.inputs.files},
                                    {"bytes", run.inputs.bytes}};
  }
  json["initial_guess"] = {{"source", record.initial_guess_source},
                           {"T_cam_vehicle", TransformJson(result.initial_T_cam_vehicle)},
                           {"T_vehicle_cam", TransformJson(result.initial_T_cam_vehicle.inverse())}};
  json["change_from_initial"] = AxesJson(result.delta);
  json["costs"] = {{"initial", CostsJson(result.initial_costs)}, {"final", CostsJson(result.final_costs)}};
  json["optimisation"] = {{"evaluations", result.evaluations}, {"termination", result.termination}};
  if (result.along_road_fit.done) {
    const AlongRoadFit& fit = result.along_road_fit;
    json["optimisation"]["along_road_fit"] = {
        {"moved", fit.moved}, {"windows", fit.windows}, {"curvature_per_m2", fit.curvature},
        {"rise", fit.rise},   {"shift_m", fit.shift_m}, {"optimum_total", fit.optimum_total}};
  }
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
  nlohmann::json alignment = nlohmann::json::array();
  for (const ImageAlignment& image : result.alignment) {
    alignment.push_back({{"frame", image.frame},
                         {"initial_px", image.initial.median_px},
                         {"initial_clipped", image.initial.clipped},
                         {"initial_lidar_paint_pixels", image.initial.lidar_paint_pixels},
                         {"initial_camera_paint_pixels", image.initial.camera_paint_pixels},
                         {"final_px", image.final.median_px},
                         {"final_clipped", image.final.clipped},
                         {"final_lidar_paint_pixels", image.final.lidar_paint_pixels},
                         {"final_camera_paint_pixels", image.final.camera_paint_pixels}});
  }
  json["image_alignment"] = alignment;
  json["map"] = {{"points", result.map_points},
                 {"road_points", result.road_points},
                 {"marking_relief_m_per_intensity", result.marking_relief_m_per_intensity}};
  if (result.scan_registration) {
    const ScanRegistrationReport& r = *result.scan_registration;
    json["map"]["scan_registration"] = {{"applied", r.applied},
                                        {"pairs", r.pairs},
                                        {"pairs_used", r.pairs_used},
                                        {"correction_deg", r.correction_deg},
                                        {"heading_deg", r.heading_deg},
                                        {"heading_applied", r.heading_applied},
                                        {"pitch_deg", r.pitch_deg},
                                        {"median_residual_deg", r.median_residual_deg},
                                        {"spread_before_m", r.spread_before_m},
                                        {"spread_after_m", r.spread_after_m},
                                        {"message", r.message}};
  }
  if (result.road_levelling) {
    const RoadLevellingReport& r = *result.road_levelling;
    json["map"]["road_levelling"] = {{"applied", r.applied},
                                     {"scans", r.scans},
                                     {"pairs", r.pairs},
                                     {"pairs_used", r.pairs_used},
                                     {"rms_height_m", r.rms_height_m},
                                     {"max_height_m", r.max_height_m},
                                     {"max_tilt_deg", r.max_tilt_deg},
                                     {"cone_deg", r.cone_deg},
                                     {"spread_before_m", r.spread_before_m},
                                     {"spread_after_m", r.spread_after_m},
                                     {"message", r.message}};
  }
  nlohmann::json timings = nlohmann::json::object();
  double total = 0.0;
  for (const StageTiming& timing : result.timings) {
    timings[timing.stage] = timing.seconds;
    total += timing.seconds;
  }
  timings["total"] = total;
  json["timings_s"] = timings;
  // What `roadcalib report DIR` needs to rebuild the report from this file alone.
  json["drive"]["loader"] = {{"format", record.loader.format},
                             {"camera", record.loader.camera},
                             {"frames", record.loader.frames},
                             {"lidar_azimuth", record.loader.lidar_azimuth},
                             {"poses", record.loader.poses},
                             {"kitti_elevation_correction_deg",
                              record.loader.kitti_elevation_correction_deg},
                             {"kitti_oxts_positions", record.loader.kitti_oxts_positions}};
  nlohmann::json lidar_mounts = nlohmann::json::array();
  for (const auto& [name, T_vehicle_lidar] : record.T_vehicle_lidar) {
    lidar_mounts.push_back({{"name", name}, {"T_vehicle_lidar", TransformJson(T_vehicle_lidar)}});
  }
  json["drive"]["lidars"] = lidar_mounts;
  json["frames"] = result.frames;
  json["optimisation"]["delta"] = VectorJson(result.delta);
  json["image_selection"] = CandidatesJson(result.selection);
  json["trace"] = TraceJson(result.trace);
  json["sweeps"] = SweepsJson(result.sweeps);
  nlohmann::json stages = nlohmann::json::array();
  for (const StageTiming& timing : result.timings) {
    stages.push_back({{"stage", timing.stage}, {"seconds", timing.seconds}});
  }
  json["timing_stages"] = stages;
  if (record.options) json["configuration"] = OptionsJson(*record.options, record.config_file);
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

CalibrationFile ReadCalibrationJson(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw InputError(file, "cannot be read (no calibration here?)");
  nlohmann::json json;
  // JSON leaves a key given twice to the reader, which keeps the last: an error instead.
  std::vector<std::set<std::string>> keys;  // of each object being parsed
  const auto reject_repeated = [&](int, nlohmann::json::parse_event_t event, nlohmann::json& parsed) {
    if (event == nlohmann::json::parse_event_t::object_start) keys.emplace_back();
    if (event == nlohmann::json::parse_event_t::object_end && !keys.empty()) keys.pop_back();
    if (event == nlohmann::json::parse_event_t::key && !keys.empty() &&
        !keys.back().insert(parsed.get<std::string>()).second) {
      throw InputError(file, "key '" + parsed.get<std::string>() + "' is given twice in one object");
    }
    return true;
  };
  try {
    json = nlohmann::json::parse(in, reject_repeated);
  } catch (const nlohmann::json::exception& error) {
    throw InputError(file, std::string("is not valid JSON: ") + error.what());
  }
  const Reader r(file);
  CalibrationFile out;
  CalibrationResult& result = out.result;
  CalibrationRecord& record = out.record;
  record.version = r.GetOr<std::string>(json, "roadcalib_version", "");
  result.status = StatusFromString(r.Get<std::string>(json, "status", ""), r);
  result.message = r.GetOr<std::string>(json, "message", "");
  const nlohmann::json& drive = r.At(json, "drive", "");
  record.drive_name = r.GetOr<std::string>(drive, "name", "");
  record.drive_source = r.Get<std::string>(drive, "source", "drive.");
  record.format = r.GetOr<std::string>(drive, "format", "");
  record.camera_name = r.GetOr<std::string>(drive, "camera", "");
  if (drive.contains("loader")) {
    const nlohmann::json& loader = drive["loader"];
    record.loader.format = r.GetOr<std::string>(loader, "format", "auto");
    record.loader.camera = r.GetOr<int>(loader, "camera", 0);
    record.loader.frames = r.GetOr<std::string>(loader, "frames", "");
    record.loader.lidar_azimuth = r.GetOr<std::string>(loader, "lidar_azimuth", "");
    record.loader.poses = r.GetOr<std::string>(loader, "poses", "");
    record.loader.kitti_elevation_correction_deg =
        r.GetOr<double>(loader, "kitti_elevation_correction_deg", 0.0);
    // Files written before the option existed were made with the GPS positions.
    record.loader.kitti_oxts_positions =
        r.GetOr<std::string>(loader, "kitti_oxts_positions", "gps");
  }
  if (drive.contains("lidars")) {
    for (const nlohmann::json& lidar : drive["lidars"]) {
      record.T_vehicle_lidar.emplace_back(r.Get<std::string>(lidar, "name", "drive.lidars[]."),
                                          r.Transform(r.At(lidar, "T_vehicle_lidar", "drive.lidars[]."),
                                                      "drive.lidars[].T_vehicle_lidar"));
    }
  }
  result.T_cam_vehicle = r.Transform(r.At(json, "T_cam_vehicle", ""), "T_cam_vehicle");
  if (json.contains("provenance")) {
    const nlohmann::json& run = json["provenance"];
    RunProvenance& p = record.provenance;
    p.command_line = r.GetOr<std::string>(run, "command_line", "");
    p.commit = r.GetOr<std::string>(run, "commit", "");
    p.dependencies = r.GetOr<std::string>(run, "dependencies", "");
    p.date_utc = r.GetOr<std::string>(run, "date_utc", "");
    p.machine = r.GetOr<std::string>(run, "machine", "");
    if (run.contains("inputs")) {  // files written before the inputs were hashed have none
      const nlohmann::json& inputs = run["inputs"];
      p.inputs.sha256 = r.GetOr<std::string>(inputs, "sha256", "");
      p.inputs.files = r.GetOr<std::size_t>(inputs, "files", 0);
      p.inputs.bytes = r.GetOr<std::uintmax_t>(inputs, "bytes", 0);
    }
  }
  if (json.contains("frame_names")) {  // files written before the frames were named: the defaults
    const nlohmann::json& names = json["frame_names"];
    record.frames.vehicle = r.GetOr<std::string>(names, "vehicle", record.frames.vehicle);
    record.frames.camera = r.GetOr<std::string>(names, "camera", record.frames.camera);
  }
  const nlohmann::json& initial = r.At(json, "initial_guess", "");
  record.initial_guess_source = r.GetOr<std::string>(initial, "source", "");
  result.initial_T_cam_vehicle =
      r.Transform(r.At(initial, "T_cam_vehicle", "initial_guess."), "initial_guess.T_cam_vehicle");
  const nlohmann::json& costs = r.At(json, "costs", "");
  result.initial_costs = r.Costs(r.At(costs, "initial", "costs."), "costs.initial");
  result.final_costs = r.Costs(r.At(costs, "final", "costs."), "costs.final");
  const nlohmann::json& optimisation = r.At(json, "optimisation", "");
  result.evaluations = r.Get<int>(optimisation, "evaluations", "optimisation.");
  result.termination = r.GetOr<std::string>(optimisation, "termination", "");
  if (optimisation.contains("along_road_fit")) {
    const nlohmann::json& f = optimisation["along_road_fit"];
    const std::string where = "optimisation.along_road_fit.";
    AlongRoadFit& fit = result.along_road_fit;
    fit.done = true;
    fit.moved = r.Get<bool>(f, "moved", where);
    fit.windows = r.Get<int>(f, "windows", where);
    fit.curvature = r.Get<double>(f, "curvature_per_m2", where);
    fit.rise = r.Get<double>(f, "rise", where);
    fit.shift_m = r.Get<double>(f, "shift_m", where);
    fit.optimum_total = r.Get<double>(f, "optimum_total", where);
  }
  result.delta = optimisation.contains("delta") ? r.Vector(optimisation, "delta", "optimisation.")
                                                : r.Axes(r.At(json, "change_from_initial", ""),
                                                         "change_from_initial");
  result.uncertainty = r.Axes(r.At(json, "uncertainty", ""), "uncertainty");
  if (json.contains("map")) {
    result.map_points = r.GetOr<std::size_t>(json["map"], "points", 0);
    result.road_points = r.GetOr<std::size_t>(json["map"], "road_points", 0);
    result.marking_relief_m_per_intensity =
        r.GetOr<double>(json["map"], "marking_relief_m_per_intensity", 0.0);
    if (json["map"].contains("scan_registration")) {
      const nlohmann::json& k = json["map"]["scan_registration"];
      ScanRegistrationReport registration;
      registration.applied = r.GetOr<bool>(k, "applied", false);
      registration.pairs = r.GetOr<std::size_t>(k, "pairs", 0);
      registration.pairs_used = r.GetOr<std::size_t>(k, "pairs_used", 0);
      registration.correction_deg = r.GetOr<double>(k, "correction_deg", 0.0);
      registration.heading_deg = r.GetOr<double>(k, "heading_deg", 0.0);
      registration.heading_applied = r.GetOr<bool>(k, "heading_applied", true);
      registration.pitch_deg = r.GetOr<double>(k, "pitch_deg", 0.0);
      registration.median_residual_deg = r.GetOr<double>(k, "median_residual_deg", 0.0);
      registration.spread_before_m = r.GetOr<double>(k, "spread_before_m", 0.0);
      registration.spread_after_m = r.GetOr<double>(k, "spread_after_m", 0.0);
      registration.message = r.GetOr<std::string>(k, "message", "");
      result.scan_registration = registration;
    }
  }
  result.frames = r.GetOr<std::vector<int>>(json, "frames", {});
  if (json.contains("image_alignment")) {
    const std::string where = "image_alignment[].";
    for (const nlohmann::json& a : r.At(json, "image_alignment", "")) {
      ImageAlignment image;
      image.frame = r.Get<int>(a, "frame", where);
      image.initial.median_px = r.Get<double>(a, "initial_px", where);
      image.initial.clipped = r.GetOr<bool>(a, "initial_clipped", false);
      image.initial.lidar_paint_pixels = r.GetOr<std::size_t>(a, "initial_lidar_paint_pixels", 0);
      image.initial.camera_paint_pixels = r.GetOr<std::size_t>(a, "initial_camera_paint_pixels", 0);
      image.final.median_px = r.Get<double>(a, "final_px", where);
      image.final.clipped = r.GetOr<bool>(a, "final_clipped", false);
      image.final.lidar_paint_pixels = r.GetOr<std::size_t>(a, "final_lidar_paint_pixels", 0);
      image.final.camera_paint_pixels = r.GetOr<std::size_t>(a, "final_camera_paint_pixels", 0);
      result.alignment.push_back(image);
    }
  }
  if (json.contains("image_selection")) {
    const nlohmann::json& s = json["image_selection"];
    ImageSelection& selection = result.selection;
    std::vector<std::pair<int, std::size_t>> ranked;
    for (const nlohmann::json& c : r.At(s, "images", "image_selection.")) {
      const std::string where = "image_selection.images[].";
      ImageAnalysis a;
      a.frame_index = r.Get<int>(c, "frame", where);
      a.timestamp_s = r.GetOr<double>(c, "timestamp_s", 0.0);
      a.distance_m = r.GetOr<double>(c, "distance_m", -1.0);
      a.utility = r.Get<double>(c, "utility", where);
      a.vanishing.confidence = r.GetOr<double>(c, "u_van", 0.0);
      a.vanishing.voting_lines = r.GetOr<int>(c, "voting_lines", 0);
      a.road_found = r.GetOr<bool>(c, "road_found", false);
      a.vanishing.found = r.GetOr<bool>(c, "vanishing_found", false);
      a.road_fraction = r.GetOr<double>(c, "road_fraction", 0.0);
      a.few_markings = r.GetOr<bool>(c, "few_markings", true);
      a.plane.found = r.GetOr<bool>(c, "plane_found", false);
      a.plane.distance_m = r.GetOr<double>(c, "plane_distance_m", 0.0);
      a.message = r.GetOr<std::string>(c, "message", "");
      const int rank = r.GetOr<int>(c, "rank", 0);
      if (rank > 0) ranked.emplace_back(rank, selection.images.size());
      selection.images.push_back(std::move(a));
    }
    std::sort(ranked.begin(), ranked.end());
    for (const auto& [rank, index] : ranked) selection.selected.push_back(index);
    selection.random = r.GetOr<bool>(s, "random", false);
    selection.spacing_relaxed = r.GetOr<bool>(s, "spacing_relaxed", false);
    selection.few_markings = r.GetOr<bool>(s, "few_markings", false);
    selection.message = r.GetOr<std::string>(s, "message", "");
    selection.seconds = r.GetOr<double>(s, "seconds", 0.0);
  }
  if (json.contains("trace")) {
    for (const nlohmann::json& row : r.At(json["trace"], "rows", "trace.")) {
      if (!row.is_array() || row.size() != 9) r.Fail("trace.rows[]", "must hold 9 numbers");
      TraceEntry e;
      e.level = r.As<int>(row[0], "trace.rows[]");
      e.evaluation = r.As<int>(row[1], "trace.rows[]");
      e.total = r.As<double>(row[2], "trace.rows[]");
      for (int k = 0; k < 6; ++k) {
        e.delta[k] = r.As<double>(row[static_cast<std::size_t>(3 + k)], "trace.rows[]");
      }
      result.trace.push_back(e);
    }
  }
  if (json.contains("sweeps")) {
    for (const nlohmann::json& s : json["sweeps"]) {
      CostSweep sweep;
      sweep.axis = r.Get<int>(s, "axis", "sweeps[].");
      sweep.offsets = r.Get<std::vector<double>>(s, "offsets", "sweeps[].");
      sweep.total = r.Get<std::vector<double>>(s, "total", "sweeps[].");
      sweep.names = r.GetOr<std::vector<std::string>>(s, "names", {});
      sweep.terms = r.GetOr<std::vector<std::vector<double>>>(s, "terms", {});
      if (sweep.axis < 0 || sweep.axis > 5 || sweep.total.size() != sweep.offsets.size() ||
          sweep.terms.size() != sweep.names.size()) {
        r.Fail("sweeps[]", "has an axis outside 0..5 or arrays of unequal lengths");
      }
      result.sweeps.push_back(std::move(sweep));
    }
  }
  if (json.contains("self_checks")) result.checks = ReadSelfChecks(json["self_checks"], r);
  if (json.contains("timing_stages")) {
    for (const nlohmann::json& t : json["timing_stages"]) {
      result.timings.push_back({r.Get<std::string>(t, "stage", "timing_stages[]."),
                                r.Get<double>(t, "seconds", "timing_stages[].")});
    }
  }
  if (json.contains("ground_truth")) {
    record.ground_truth_T_cam_vehicle =
        r.Transform(r.At(json["ground_truth"], "T_cam_vehicle", "ground_truth."), "ground_truth.T_cam_vehicle");
  }
  if (json.contains("configuration")) {
    out.options = ReadOptions(json["configuration"], r);
    record.config_file = r.GetOr<std::string>(json["configuration"], "config_file", "");
    record.options = out.options;
  }
  return out;
}

void WriteJsonFile(const nlohmann::json& json, const std::filesystem::path& file) {
  const std::filesystem::path partial = TemporaryName(file);  // unique per run
  {
    std::ofstream out(partial, std::ios::trunc);
    out << json.dump(2) << "\n";
    out.close();
    if (!out) {
      std::error_code ignored;
      std::filesystem::remove(partial, ignored);
      throw InputError(file, "could not write");
    }
  }
  std::filesystem::rename(partial, file);
}

}  // namespace roadcalib
