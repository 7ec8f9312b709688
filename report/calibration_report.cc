#include "report/calibration_report.h"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "calib/io/input_digest.h"
#include "calib/io/input_error.h"
#include "render/common/angles.h"
#include "render/common/elapsed.h"
#include "render/geometry/rigid_transform.h"
#include "report/alignment_text.h"
#include "report/html.h"
#include "report/result_plots.h"
#include "report/self_check_section.h"
#include "report/transform_table.h"

namespace roadcalib {
namespace {

namespace fs = std::filesystem;

constexpr const char* kUtilityPlot = "utility.png";
constexpr const char* kCostCurves = "cost_curves.png";
constexpr const char* kConvergence = "convergence.png";

// How far each weighted term and f_sum rise over each sweep, in f_sum's units: the curves are
// each scaled to 0..1, so a term that hardly changes (the plane term along x, y and yaw, whose
// moves keep the road points in the plane) is drawn as steep as one that decides the axis.
void WriteSweepRises(const CalibrationResult& result, std::ostream& html) {
  if (result.sweeps.empty()) return;
  const std::vector<std::string>& names = result.sweeps.front().names;
  html << "<table class=\"numbers\"><tr><th>swept</th>";
  for (const std::string& name : names) html << "<th>" << HtmlEscape(name) << "</th>";
  html << "<th>f_sum</th></tr>\n";
  const auto rise = [](const std::vector<double>& values) {
    const auto [lowest, highest] = std::minmax_element(values.begin(), values.end());
    return values.empty() ? 0.0 : *highest - *lowest;
  };
  // Each term's weight, by its name among the final costs (none found: the cell stays empty).
  std::vector<std::optional<double>> weights;
  for (const std::string& name : names) {
    const auto term = std::find_if(result.final_costs.terms.begin(), result.final_costs.terms.end(),
                                   [&](const TermValue& value) { return value.name == name; });
    weights.push_back(term == result.final_costs.terms.end() ? std::nullopt
                                                             : std::optional<double>(term->weight));
  }
  for (const CostSweep& sweep : result.sweeps) {
    html << "<tr><td>" << kXyzRpyNames[sweep.axis] << "</td>";
    for (std::size_t t = 0; t < sweep.terms.size(); ++t) {
      const bool known = t < weights.size() && weights[t];
      html << "<td>" << (known ? Fixed(*weights[t] * rise(sweep.terms[t]), 3) : "") << "</td>";
    }
    html << "<td>" << Fixed(rise(sweep.total), 3) << "</td></tr>\n";
  }
  html << "</table>\n<p>How far each curve rises over its sweep before the scaling, each term "
          "times its "
          "weight, in f_sum's units: a term that rises little there hardly moves f_sum, however "
          "steep "
          "its scaled curve.</p>\n";
}

// The report's own styles, on top of HtmlHead's: the verdict banner, figure grids, tables.
// The verdicts' backgrounds keep white text at WCAG AA contrast (4.5:1 and more: green 5.1,
// amber 5.4, red 6.5).
constexpr const char* kStyle = R"(<style>
.verdict { padding: 0.8em 1.2em; border-radius: 6px; margin: 1em 0; color: #fff; }
.verdict h2 { margin: 0 0 0.3em 0; border: none; font-size: 1.4em; }
.verdict ul { margin: 0.2em 0; } .verdict p { margin: 0.3em 0; }
.verdict-usable { background: #1b7f3b; } .verdict-doubtful { background: #9a5b00; }
.verdict-failed { background: #b3261e; }
nav { font-size: 0.95em; } nav a { margin-right: 1em; }
.grid3 { display: grid; grid-template-columns: repeat(auto-fit, minmax(300px, 1fr)); gap: 0.8em; }
.grid3 figure { margin: 0; }
table.matrix td { font-family: ui-monospace, monospace; font-size: 0.9em; text-align: right; }
table.numbers td { text-align: right; font-variant-numeric: tabular-nums; }
table.numbers td:first-child { text-align: left; }
.transform h3 { margin: 0.5em 0 0.2em 0; font-size: 1em; }
.note { background: #fff6d6; padding: 0.4em 0.8em; border-left: 4px solid #d9a400; }
details { margin: 0.6em 0; }
.glance { font-size: 1.05em; }
figure img[src*="_zoom_"] { width: 100%; }  /* the paint's window, shown as wide as an overlay */
pre.paste { background: #f4f4f4; padding: 0.5em 0.8em; overflow-x: auto; font-size: 0.85em; }
</style>
)";

struct Page {
  fs::path staging;                  // the figure folder being written
  std::vector<std::string>* shown;   // figures the page links, relative to DIR
  std::ostringstream html;

  void Show(const std::string& src) {
    if (std::find(shown->begin(), shown->end(), src) == shown->end()) shown->push_back(src);
  }

  // A figure when its file exists in the staging folder, else a note saying why it is absent.
  void Figure(const std::string& file, const std::string& alt, const std::string& caption,
              const std::string& why_absent = "not drawn") {
    if (!file.empty() && fs::exists(staging / file)) {
      const std::string src = std::string(ReportFilesFolder()) + "/" + file;
      Show(src);
      html << LinkedFigureHtml(src, alt, caption);
    } else {
      html << "<figure><p class=\"note\">" << HtmlEscape(alt) << ": " << HtmlEscape(why_absent)
           << ".</p></figure>\n";
    }
  }

  // Two pictures of one size in one place, the second shown and hidden in turn (a flicker:
  // what moved between them stands out); held still under the pointer, and without motion for
  // a reader who asked for less. Nothing when either file is missing.
  void Flicker(const std::string& first, const std::string& second, const std::string& alt,
               const std::string& caption) {
    if (first.empty() || second.empty() || !fs::exists(staging / first) || !fs::exists(staging / second)) {
      return;
    }
    const std::string a = std::string(ReportFilesFolder()) + "/" + first;
    const std::string b = std::string(ReportFilesFolder()) + "/" + second;
    Show(a);
    Show(b);
    html << FlickerFigureHtml(a, b, alt, caption);
  }
};

std::string CostRow(const std::string& name, const TermValue* before, const TermValue& after) {
  std::string row = "<tr><td>" + HtmlEscape(name) + "</td><td>" + Fixed(after.weight, 3) + "</td><td>" +
                    (before ? Fixed(before->value, 5) : "") + "</td><td>" + Fixed(after.value, 5) +
                    "</td><td>" + (before ? Fixed(before->weight * before->value, 5) : "") +
                    "</td><td>" + Fixed(after.weight * after.value, 5) + "</td><td>" +
                    std::to_string(after.missing) + "</td></tr>\n";
  return row;
}

// The verdict at the top of the page: its level, every check with what it found, the next step,
// and the error against a known truth beside it (not part of the verdict).
void WriteVerdict(const Verdict& verdict, const CalibrationResult& result,
                  const CalibrationRecord& record, std::ostringstream& html) {
  const std::string level = ToString(verdict.level);
  std::string headline = level;
  for (char& c : headline) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  html << "<div class=\"verdict verdict-" << level << "\" id=\"verdict\" data-verdict=\"" << level
       << "\"><h2>Verdict: " << headline << "</h2>\n<ul class=\"checks\">\n";
  for (const VerdictCheck& check : verdict.checks) {
    const std::string state = ToString(check.state);
    const char* mark = check.state == VerdictCheck::State::kPassed   ? "&#10004;"
                       : check.state == VerdictCheck::State::kFailed ? "&#10008;"
                                                                      : "&#8211;";
    html << "<li data-check=\"" << HtmlEscape(check.name) << "\" data-state=\"" << state << "\">"
         << mark << " <b>" << HtmlEscape(check.name) << "</b> " << state << ": "
         << HtmlEscape(check.detail) << "</li>\n";
  }
  html << "</ul>\n";
  if (!verdict.next_step.empty()) {
    html << "<p id=\"next-step\"><b>Next step:</b> " << HtmlEscape(verdict.next_step) << "</p>\n";
  }
  for (const std::string& note : verdict.notes) html << "<p>Note: " << HtmlEscape(note) << "</p>\n";
  if (record.ground_truth_T_cam_vehicle) {
    const ExtrinsicError error = ErrorAgainst(*record.ground_truth_T_cam_vehicle, result.T_cam_vehicle);
    html << "<p id=\"truth-error\">Against the drive's ground truth (not part of the verdict, which "
            "a user without a truth gets alike): "
         << Fixed(100.0 * error.translation_m, 1) << " cm and " << Fixed(error.rotation_rad * kRadToDeg, 3)
         << " deg.</p>\n";
  }
  html << "<p><a href=\"#verdict-rule\" style=\"color:#fff\">How the verdict is decided</a></p></div>\n";
}

// What the map did with the markings' relief (calib/map/surface_discs.h).
std::string MarkingReliefText(const CalibrationResult& result, const CalibrationOptions& options) {
  if (!options.map.discs.keep_marking_relief) {
    return "markings flattened onto the road (keep_marking_relief off)";
  }
  if (result.marking_relief_m_per_intensity <= 0.0) {
    return "markings flattened onto the road (bright points do not stand higher than dark ones "
           "here, so no relief was kept)";
  }
  return "markings' relief kept: " + Fixed(1000.0 * result.marking_relief_m_per_intensity, 1) +
         " mm per unit of intensity";
}

// What the fit along the road did (CalibrationOptions::along_road_fit).
std::string AlongRoadFitText(const AlongRoadFit& fit, const CalibrationOptions& options) {
  const std::string over = "over &plusmn;" + Fixed(options.along_road_fit_range_m, 2) +
                           " m (significant: " + Fixed(options.sweep.rise, 2) + ")";
  if (fit.moved) {
    return "x moved by " + std::string(fit.shift_m >= 0.0 ? "+" : "") +
           Fixed(100.0 * fit.shift_m, 1) + " cm from where the optimiser stopped (f_sum " +
           Fixed(fit.optimum_total, 5) +
           " there) to the lowest point of a parabola fitted to f_sum along x, "
           "which rises only " +
           Fixed(fit.rise, 2) + " " + over +
           ": the markings fix the position along the road poorly";
  }
  return "x kept where the optimiser stopped: a parabola fitted to f_sum along x rises " +
         Fixed(fit.rise, 2) + " " + over;
}

void WriteResultSection(const CalibrationResult& result, const CalibrationRecord& record,
                        const CalibrationOptions& options, std::ostringstream& html) {
  const bool failed = result.status == CalibrationResult::Status::kFailed;
  double total_s = 0.0;
  for (const StageTiming& timing : result.timings) total_s += timing.seconds;
  html << "<h2 id=\"result\">Result</h2>\n<table>\n"
       << "<tr><th>status</th><td>" << HtmlEscape(ToString(result.status))
       << (result.message.empty() ? "" : ": " + HtmlEscape(result.message)) << "</td></tr>\n"
       << "<tr><th>f_sum</th><td>"
       << (result.final_costs.terms.empty()
               ? std::string("not evaluated")
               : Fixed(result.initial_costs.total, 5) + " at the initial guess &rarr; " +
                     Fixed(result.final_costs.total, 5) +
                     " at the estimate (the total cost: the weighted sum of the cost terms "
                     "below, lower where the map fits the images better)")
       << "</td></tr>\n"
       << "<tr><th>evaluations</th><td>" << result.evaluations << " ("
       << HtmlEscape(result.termination.empty() ? "no optimisation" : result.termination)
       << ")</td></tr>\n";
  if (result.along_road_fit.done) {
    html << "<tr><th>fit along the road</th><td>"
         << AlongRoadFitText(result.along_road_fit, options) << "</td></tr>\n";
  }
  html << "<tr><th>time</th><td>" << Fixed(total_s, 1) << " s</td></tr>\n"
       << "<tr><th>map</th><td>" << result.map_points << " points, " << result.road_points
       << " on the road; " << MarkingReliefText(result, options) << "</td></tr>\n</table>\n";
  if (failed) {
    html << "<p class=\"note\">The calibration failed, so the transforms below are the initial guess.</p>\n";
  }
  html << "<div class=\"grid2\">" << TransformHtml("T_vehicle_cam (estimate; vehicle sensor configuration)",
                                                   result.T_cam_vehicle.inverse())
       << TransformHtml("T_cam_vehicle (estimate)", result.T_cam_vehicle) << "</div>\n";
  html << "<p><b>Initial guess</b> (" << HtmlEscape(record.initial_guess_source) << "): T_vehicle_cam "
       << AxesText(ToXyzRpy(result.initial_T_cam_vehicle.inverse())) << "<br><b>Change from the "
       << "initial guess</b> (vehicle axes): " << AxesText(result.delta) << "</p>\n";
  html << "<details><summary>Initial guess as matrices, and T_cam_lidar</summary><div class=\"grid2\">"
       << TransformHtml("initial T_vehicle_cam", result.initial_T_cam_vehicle.inverse())
       << TransformHtml("initial T_cam_vehicle", result.initial_T_cam_vehicle);
  for (const auto& [name, T_vehicle_lidar] : record.T_vehicle_lidar) {
    html << TransformHtml("T_cam_lidar, " + name, result.T_cam_vehicle * T_vehicle_lidar);
  }
  html << "</div></details>\n";

  // Costs before and after.
  html << "<h3>Costs</h3>\n<table class=\"numbers\"><tr><th>term</th><th>weight</th><th>before</th>"
          "<th>after</th><th>weighted before</th><th>weighted after</th><th>images without overlap</th></tr>\n";
  for (const TermValue& term : result.final_costs.terms) {
    html << CostRow(term.name, result.initial_costs.Find(term.name), term);
  }
  html << "<tr><th>f_sum</th><td></td><td></td><td></td><th>" << Fixed(result.initial_costs.total, 5)
       << "</th><th>" << Fixed(result.final_costs.total, 5) << "</th><td></td></tr>\n</table>\n";
  if (result.final_costs.terms.empty()) html << "<p>No cost was evaluated.</p>\n";

  // Uncertainty and error.
  html << "<h3>Uncertainty and error</h3>\n<table class=\"numbers\"><tr><th>axis</th>"
          "<th>uncertainty</th><th>swept &plusmn;</th>";
  std::optional<ExtrinsicError> error, initial_error;
  if (record.ground_truth_T_cam_vehicle) {
    error = ErrorAgainst(*record.ground_truth_T_cam_vehicle, result.T_cam_vehicle);
    initial_error = ErrorAgainst(*record.ground_truth_T_cam_vehicle, result.initial_T_cam_vehicle);
    html << "<th>error</th><th>initial error</th>";
  }
  html << "</tr>\n";
  for (int axis = 0; axis < 6; ++axis) {
    const bool rotation = axis >= 3;
    const double scale = rotation ? kRadToDeg : 1.0;
    const std::string unit = rotation ? " deg" : " m";
    const int decimals = rotation ? 3 : 4;
    const double range = rotation ? options.sweep.range_rad : options.sweep.range_m;
    html << "<tr><td>" << kXyzRpyNames[axis] << "</td><td>"
         << (result.sweeps.empty() ? "unknown"
                                   : Fixed(result.uncertainty[axis] * scale, decimals) + unit)
         << "</td><td>" << Fixed(range * scale, decimals) << unit << "</td>";
    if (error) {
      html << "<td>" << Fixed(error->per_axis[axis] * scale, decimals) << unit << "</td><td>"
           << Fixed(initial_error->per_axis[axis] * scale, decimals) << unit << "</td>";
    }
    html << "</tr>\n";
  }
  html << "</table>\n<p>Uncertainty: the distance from the optimum at which f_sum has risen by "
       << Fixed(options.sweep.rise, 2) << " (interpolated between the curve's samples, mean of both "
          "sides; the default weights make a typical misalignment worth about 1); when it equals "
          "the swept range the cost never rose that much: the axis is poorly constrained.</p>\n";
  if (error) {
    html << "<p><b>Error against the ground truth</b>: " << Fixed(error->translation_m, 4) << " m and "
         << Fixed(error->rotation_rad * kRadToDeg, 4) << " deg (initial guess: "
         << Fixed(initial_error->translation_m, 4) << " m and "
         << Fixed(initial_error->rotation_rad * kRadToDeg, 4) << " deg).</p>\n";
  } else {
    html << "<p><b>Error against the ground truth</b>: unknown, the drive has no ground truth.</p>\n";
  }
}

// The extrinsic in the forms other stacks read (calib/io/extrinsic_formats.h), as `calibrate`
// writes them beside calibration.json.
void WritePasteSection(const CalibrationResult& result, const CalibrationRecord& record,
                       std::ostringstream& html) {
  html << "<h2 id=\"paste\">Ready to paste</h2>\n<p>The estimate as " << HtmlEscape(record.frames.camera)
       << "'s pose in " << HtmlEscape(record.frames.vehicle)
       << " (the vehicle frame: x forward, y left, z up; the camera's optical frame: x right, y down, "
          "z forward), each form also a file beside calibration.json.</p>\n";
  for (const ExtrinsicFormat& format :
       ExtrinsicFormats(result.T_cam_vehicle.inverse(), record.T_vehicle_lidar, record.frames)) {
    html << "<h3>" << HtmlEscape(format.title) << " <small><a href=\"" << HtmlEscape(format.file)
         << "\">" << HtmlEscape(format.file) << "</a></small></h3>\n<pre class=\"paste\">"
         << HtmlEscape(format.text) << "</pre>\n";
  }
}

void WriteSelectionSection(const CalibrationResult& result, const CalibrationOptions& options,
                           const std::string& drive_note, Page& page) {
  std::ostringstream& html = page.html;
  const ImageSelection& selection = result.selection;
  html << "<h2 id=\"selection\">Image selection</h2>\n";
  if (selection.images.empty()) {
    html << "<p>No image was analysed" << (result.message.empty() ? "" : ": " + HtmlEscape(result.message))
         << ".</p>\n";
    return;
  }
  html << "<p>" << selection.images.size() << " candidate images analysed in "
       << Fixed(selection.seconds, 1) << " s; " << selection.selected.size() << " chosen "
       << (selection.random ? "at random (ablation)" : "by utility U<sub>I</sub> (how well an image constrains the extrinsic: its markings, "
                                   "vanishing lines and road)")
       << (selection.spacing_relaxed ? ", some closer than the minimum spacing" : "") << ".</p>\n";
  if (!selection.message.empty()) html << "<p class=\"note\">" << HtmlEscape(selection.message) << "</p>\n";
  page.Figure(kUtilityPlot, "utility of every candidate image",
              "Utility U<sub>I</sub> of every candidate image against its frame number; the "
              "chosen images in orange. Only images with enough road driven after them are candidates.");
  std::vector<int> rank(selection.images.size(), 0);
  for (std::size_t r = 0; r < selection.selected.size(); ++r) rank[selection.selected[r]] = int(r) + 1;
  html << "<details><summary>Every candidate's utility (table)</summary>\n<table class=\"numbers\"><tr>"
          "<th>frame</th><th>t (s)</th><th>rank</th><th>U_I</th><th>U_van</th><th>voting lines</th>"
          "<th>road %</th><th>note</th></tr>\n";
  for (std::size_t i = 0; i < selection.images.size(); ++i) {
    const ImageAnalysis& a = selection.images[i];
    html << "<tr><td>" << a.frame_index << "</td><td>" << Fixed(a.timestamp_s, 2) << "</td><td>"
         << (rank[i] ? std::to_string(rank[i]) : "") << "</td><td>" << Fixed(a.utility, 1) << "</td><td>"
         << Fixed(a.vanishing.confidence, 1) << "</td><td>" << a.vanishing.voting_lines << "</td><td>"
         << Fixed(100.0 * a.road_fraction, 0) << "</td><td>" << HtmlEscape(a.message) << "</td></tr>\n";
  }
  html << "</table></details>\n";
  for (std::size_t r = 0; r < selection.selected.size(); ++r) {
    const ImageAnalysis& a = selection.images[selection.selected[r]];
    const ChosenImageFigures names = ChosenImageFigureNames(a.frame_index);
    const std::string frame = "frame " + std::to_string(a.frame_index);
    html << "<h3>" << r + 1 << ". " << frame << ": U<sub>I</sub> " << Fixed(a.utility, 1) << ", "
         << a.vanishing.voting_lines << " voting lines, road " << Fixed(100.0 * a.road_fraction, 0)
         << " %" << (a.few_markings ? " (few markings)" : "") << "</h3>\n<div class=\"grid3\">\n";
    page.Figure(names.vanishing_point, "voting lines and vanishing point, " + frame,
                "Road segments (green: voted for the vanishing point within " +
                    Fixed(options.selection.analysis.vanishing.rho1_deg, 1) +
                    " deg; blue: the others), the voting window (white), the horizon (yellow) and "
                    "the vanishing point (red cross).",
                drive_note);
    page.Figure(names.road_mask, "road mask, " + frame,
                "The road mask from the v-disparity road profile, tinted green; the horizon in yellow.",
                drive_note);
    page.Figure(names.v_disparity, "v-disparity, " + frame,
                "The v-disparity (disparity to the right, image rows down) with the RANSAC road "
                "profile (red) and the horizon row (yellow).",
                drive_note);
    html << "</div>\n";
  }
}

const ImageAlignment* AlignmentOf(const CalibrationResult& result, int frame) {
  for (const ImageAlignment& a : result.alignment) {
    if (a.frame == frame) return &a;
  }
  return nullptr;
}

// "; LiDAR edges 3.2 px from the camera's (median)" for one side of an image, or nothing.
std::string AlignmentCaption(const ImageAlignment* a, bool final) {
  if (!a) return "";
  const PaintDistance& d = final ? a->final : a->initial;
  if (!d.Measured()) return " Alignment: " + PaintDistanceText(d) + ".";
  return " The image's paint lies " + PaintDistanceText(d) + " from the map's (median).";
}

// The first screen under the verdict: where the camera is, in words, and one chosen image with
// the initial guess and with the result.
void WriteGlance(const CalibrationResult& result, const std::string& drive_note, Page& page) {
  std::ostringstream& html = page.html;
  html << "<p class=\"glance\" id=\"glance\">" << CameraPoseInWords(result.T_cam_vehicle.inverse())
       << " Vehicle frame: x forward, y left, z up; the matrices and ready-to-paste forms below.</p>\n";
  if (result.frames.empty()) return;
  const int frame = result.frames.front();
  const ChosenImageFigures names = ChosenImageFigureNames(frame);
  const ImageAlignment* a = AlignmentOf(result, frame);
  const std::string label = "frame " + std::to_string(frame);
  html << "<div class=\"grid2\">\n";
  page.Figure(names.overlay_initial, "LiDAR map with the initial extrinsic, " + label,
              "Initial guess, " + label + "." + AlignmentCaption(a, false), drive_note);
  page.Figure(names.overlay_final, "LiDAR map with the calibrated extrinsic, " + label,
              "Calibrated, " + label + "." + AlignmentCaption(a, true), drive_note);
  html << "</div>\n";
}

// Per chosen image: the alignment before and after, in pixels, as a table.
void WriteAlignmentTable(const CalibrationResult& result, std::ostringstream& html) {
  if (result.alignment.empty()) return;
  html << "<table class=\"numbers\" id=\"alignment\"><tr><th>image</th><th>initial guess</th>"
          "<th>calibrated</th><th>the map's paint pixels (initial, calibrated)</th><th>the image's paint pixels</th></tr>\n";
  for (const ImageAlignment& a : result.alignment) {
    html << "<tr><td>frame " << a.frame << "</td><td>" << PaintDistanceText(a.initial) << "</td><td>"
         << PaintDistanceText(a.final) << "</td><td>" << a.initial.lidar_paint_pixels << ", "
         << a.final.lidar_paint_pixels << "</td><td>" << a.final.camera_paint_pixels << "</td></tr>\n";
  }
  html << "</table>\n<p>Alignment: the median distance, in camera pixels, from the road paint the "
          "camera sees to the nearest paint in the render of the LiDAR map (where its intensity "
          "stands above the asphalt around it), at the search's finest scale: 0 on it, at most "
       << Fixed(kMaxPaintDistancePx, 0)
       << " px counted. A calibration that helped brings it down; paint the map lacks (worn, "
          "hidden by a car when it was scanned, beyond the map) keeps it above 0.</p>\n";
}

void WriteOverlaySection(const CalibrationResult& result, const DriveFigures* figures,
                         const std::string& drive_note, Page& page) {
  std::ostringstream& html = page.html;
  html << "<h2 id=\"overlays\">Overlays</h2>\n";
  if (result.frames.empty()) {
    html << "<p>No image was chosen, so there is nothing to overlay.</p>\n";
    return;
  }
  html << "<p>Well calibrated, the map's painted markings (red dots: high LiDAR intensity) fall on "
          "the image's white paint and the green LiDAR edges on the magenta camera edges (white "
          "where they coincide). The last row of each image shows the initial guess and the "
          "result in turn: what the calibration moved moves; point at it to hold it. Click a "
          "picture for its full size.</p>\n";
  WriteAlignmentTable(result, html);
  for (std::size_t k = 0; k < result.frames.size(); ++k) {
    const ChosenImageFigures names = ChosenImageFigureNames(result.frames[k]);
    const std::string frame = "frame " + std::to_string(result.frames[k]);
    const ImageAlignment* a = AlignmentOf(result, result.frames[k]);
    std::string edges_initial, edges_final;
    if (figures && k < figures->lidar_edge_pixels_final.size()) {
      edges_initial = " (" + std::to_string(figures->lidar_edge_pixels_initial[k]) + " LiDAR edge pixels)";
      edges_final = " (" + std::to_string(figures->lidar_edge_pixels_final[k]) + " LiDAR edge pixels)";
    }
    html << "<h3>" << frame << "</h3>\n<div class=\"grid2\">\n";
    page.Figure(names.overlay_initial, "LiDAR map with the initial extrinsic, " + frame,
                "Initial guess: the visible map points projected into the camera, coloured by "
                "LiDAR intensity (blue low, red high)." + AlignmentCaption(a, false),
                drive_note);
    page.Figure(names.overlay_final, "LiDAR map with the final extrinsic, " + frame,
                "Calibrated: the same with the estimated extrinsic." + AlignmentCaption(a, true),
                drive_note);
    page.Figure(names.edges_initial, "edges with the initial extrinsic, " + frame,
                "Initial guess: camera edges on the road (magenta) against the edges of the "
                "LiDAR-intensity render (green)" + edges_initial + ".",
                drive_note);
    page.Figure(names.edges_final, "edges with the final extrinsic, " + frame,
                "Calibrated: camera edges (magenta) against LiDAR edges (green)" + edges_final + ".",
                drive_note);
    page.Figure(names.zoom_initial, "the initial guess enlarged where the paint is, " + frame,
                "Initial guess, enlarged where the image shows the most road paint.", drive_note);
    page.Figure(names.zoom_final, "calibrated, enlarged where the paint is, " + frame,
                "Calibrated, the same window.", drive_note);
    page.Flicker(names.overlay_initial, names.overlay_final,
                 "the map points with the initial guess and calibrated in turn, " + frame,
                 "The map points with the initial guess and calibrated, in turn.");
    page.Flicker(names.edges_initial, names.edges_final,
                 "the edges with the initial guess and calibrated in turn, " + frame,
                 "The edges with the initial guess and calibrated, in turn.");
    html << "</div>\n";
  }
}

void WriteProvenance(const CalibrationResult& result, const CalibrationRecord& record,
                     const CalibrationOptions& options, const VerdictOptions& verdict_options,
                     double report_s, const std::string& drive_note, std::ostringstream& html) {
  const RunProvenance& run = record.provenance;
  html << "<h2 id=\"provenance\">Provenance</h2>\n<table>\n"
       << "<tr><th>drive</th><td>" << HtmlEscape(record.drive_name) << ": <code>"
       << HtmlEscape(record.drive_source.string()) << "</code> (" << HtmlEscape(record.format) << ")</td></tr>\n"
       << "<tr><th>camera</th><td>" << HtmlEscape(record.camera_name) << "</td></tr>\n"
       << "<tr><th>loader options</th><td>format " << HtmlEscape(record.loader.format) << ", camera "
       << record.loader.camera << ", frames "
       << HtmlEscape(record.loader.frames.empty() ? "all" : record.loader.frames) << ", LiDAR azimuth "
       << HtmlEscape(record.loader.lidar_azimuth.empty() ? "no crop" : record.loader.lidar_azimuth)
       << (record.loader.poses.empty() ? "" : ", poses " + HtmlEscape(record.loader.poses)) << "</td></tr>\n"
       << "<tr><th>chosen frames</th><td>";
  for (const int f : result.frames) html << f << " ";
  html << "</td></tr>\n<tr><th>initial guess</th><td>" << HtmlEscape(record.initial_guess_source)
       << "</td></tr>\n<tr><th>ground truth</th><td>"
       << (record.ground_truth_T_cam_vehicle ? "known" : "not known") << "</td></tr>\n"
       << "<tr><th>configuration</th><td>"
       << (record.config_file.empty() ? "defaults" : "<code>" + HtmlEscape(record.config_file) + "</code>")
       << "; " << options.selection.choice.count << " images; costs";
  // The forms too: the paper's raw edge sum and signed plane sum (eq. 8, 10) are options.
  if (options.costs.use_edge) {
    html << " edge &times;" << options.costs.k_edge << " ("
         << (options.costs.edge.normalise ? "mean distance" : "raw sum") << ", "
         << ToString(options.costs.edge.edges) << " edges)";
  }
  if (options.costs.use_nid) html << " NID &times;" << options.costs.k_nid;
  if (options.costs.use_plane) {
    std::string form = ToString(options.costs.plane.form);
    std::replace(form.begin(), form.end(), '_', ' ');
    html << " plane &times;" << options.costs.k_plane << " (" << form << ")";
  }
  html << "; optimiser " << HtmlEscape(options.minimizer.algorithm) << ", levels";
  for (const PyramidLevel& level : options.schedule) {
    html << " (scale " << level.scale << ", blur " << level.blur_sigma_px << " px, "
         << level.max_evaluations << " evaluations)";
  }
  html << "; map " << options.map.window_behind_m << " m behind to " << options.map.window_ahead_m
       << " m ahead; sweep &plusmn;" << options.sweep.range_m << " m, &plusmn;"
       << Fixed(options.sweep.range_rad * kRadToDeg, 2) << " deg in " << options.sweep.steps_per_side
       << " steps per side" << (record.options ? "" : " (not recorded: the defaults)") << "</td></tr>\n"
       << "<tr><th>version</th><td>roadcalib " << HtmlEscape(record.version)
       << (run.commit.empty() ? "" : ", commit " + HtmlEscape(run.commit)) << "</td></tr>\n"
       << "<tr><th>command</th><td><code>"
       << HtmlEscape(run.command_line.empty() ? "not recorded" : run.command_line) << "</code></td></tr>\n"
       << "<tr><th>libraries</th><td>" << HtmlEscape(run.dependencies.empty() ? "not recorded" : run.dependencies)
       << "</td></tr>\n<tr><th>run</th><td>"
       << HtmlEscape(run.date_utc.empty() ? "not recorded" : run.date_utc + " on " + run.machine)
       << "</td></tr>\n"
       << "<tr><th>inputs</th><td>" << HtmlEscape(Describe(run.inputs)) << "</td></tr>\n"
       << "<tr><th>files</th><td><a href=\"calibration.json\">calibration.json</a>; rebuild this page "
          "with <code>roadcalib report DIR</code></td></tr>\n";
  if (!drive_note.empty()) html << "<tr><th>figures</th><td>" << HtmlEscape(drive_note) << "</td></tr>\n";
  html << "</table>\n<h3>Timings</h3>\n<table class=\"numbers\">\n";
  double total = 0.0;
  for (const StageTiming& timing : result.timings) {
    html << "<tr><td>" << HtmlEscape(timing.stage) << "</td><td>" << Fixed(timing.seconds, 2) << " s</td></tr>\n";
    total += timing.seconds;
  }
  html << "<tr><th>calibration</th><th>" << Fixed(total, 2) << " s</th></tr>\n<tr><td>writing this "
       << "report</td><td>" << Fixed(report_s, 2) << " s</td></tr>\n</table>\n";
  html << "<h3 id=\"verdict-rule\">How the verdict is decided</h3>\n<p>Every check needs no ground "
          "truth (docs/verdict.md):</p>\n<ul>\n"
       << "<li><b>search</b>: the optimiser converged inside its bounds and f_sum fell;</li>\n"
       << "<li><b>markings</b>: most chosen images show road markings;</li>\n"
       << "<li><b>optimum</b>: f_sum at the optimum is the lowest point of every cost curve (within "
       << Fixed(verdict_options.max_optimum_drop, 2) << ");</li>\n"
       << "<li><b>observability</b>: f_sum rises by " << Fixed(options.sweep.rise, 2)
       << " within every cost curve;</li>\n"
       << "<li><b>uncertainty</b>: every axis' uncertainty (the offset at which f_sum has risen by "
       << Fixed(options.sweep.rise, 2) << ") within " << Fixed(100.0 * verdict_options.max_uncertainty_m, 1)
       << " cm and " << Fixed(verdict_options.max_uncertainty_deg, 2) << " deg;</li>\n"
       << "<li><b>terms agree</b>: along no cost curve is one term alone (weighted as in f_sum) lower "
          "away from the optimum by more than " << Fixed(verdict_options.max_term_drop, 2) << ";</li>\n"
       << "<li><b>repeatability</b>: the starts around the initial guess (within "
       << Fixed(100.0 * options.checks.start_offset_m, 0) << " cm and " << Fixed(options.checks.start_offset_deg, 1)
       << " deg per axis) converged within " << Fixed(100.0 * verdict_options.max_start_spread_m, 1) << " cm and "
       << Fixed(verdict_options.max_start_spread_deg, 2) << " deg of the result;</li>\n"
       << "<li><b>stereo</b>: the partner camera, calibrated on its own, lies at the baseline within "
       << Fixed(100.0 * verdict_options.max_stereo_mismatch_m, 1) << " cm and "
       << Fixed(verdict_options.max_stereo_mismatch_deg, 2) << " deg;</li>\n"
       << "<li><b>split</b>: the earlier and the later half of the images agree within "
       << Fixed(100.0 * verdict_options.max_split_mismatch_m, 1) << " cm and "
       << Fixed(verdict_options.max_split_mismatch_deg, 2) << " deg.</li>\n</ul>\n"
       << "<p><b>failed</b>: the search failed or did not converge. <b>usable</b>: every check passed. "
          "<b>doubtful</b>: otherwise; a check that did not run (no cost curves, turned off, beyond "
          "the time budget) is not a pass.</p>\n";
}

// Draws the report into out.Stage(); the caller commits it.
CalibrationReportSummary StageReport(const Drive* drive, const CalibrationResult& result,
                                     const CalibrationRecord& record,
                                     const CalibrationReportOptions& report_options, OutputFolder& out,
                                     const std::string& why_no_drive, const ProgressCallback& progress) {
  if (!report_options.Check()) throw std::invalid_argument("WriteCalibrationReport: invalid options");
  const auto start = SteadyClock::now();
  const CalibrationOptions options =
      report_options.calibration ? *report_options.calibration
                                 : (record.options ? *record.options : CalibrationOptions{});
  const fs::path html_file = out.dir() / ReportHtmlName();
  const fs::path files = out.dir() / ReportFilesFolder();  // the earlier report's figures
  const fs::path staging = out.Stage() / ReportFilesFolder();
  fs::create_directories(staging);

  CalibrationReportSummary summary;
  VerdictOptions verdict_options = report_options.verdict;
  verdict_options.significant_rise = options.sweep.rise;
  summary.verdict = JudgeCalibration(result, verdict_options);
  // The charts from the result alone.
  ReportProgress(progress, "drawing the report's charts", 0, 3);
  WriteUtilityPlot(result.selection, staging / kUtilityPlot);
  ReportProgress(progress, "drawing the report's charts", 1, 3);
  WriteCostCurves(result.sweeps, staging / kCostCurves);
  ReportProgress(progress, "drawing the report's charts", 2, 3);
  WriteConvergencePlot(result.trace, staging / kConvergence);
  ReportProgress(progress, "drawing the report's charts", 3, 3);

  // The pictures that need the drive: drawn again, or kept from the earlier report.
  std::optional<DriveFigures> figures;
  std::string drive_note;
  if (drive) {
    figures = WriteDriveFigures(*drive, result, options, report_options.figures, staging, progress);
    summary.drive_figures_rendered = true;
  } else {
    std::vector<std::string> needed = {MapViewFigureName()};
    for (const int f : result.frames) {
      for (const std::string& name : ChosenImageFigureNames(f).All()) needed.push_back(name);
    }
    int kept = 0;
    for (const std::string& name : needed) {
      if (fs::exists(files / name)) {
        fs::copy_file(files / name, staging / name, fs::copy_options::overwrite_existing);
        ++kept;
      } else {
        summary.missing_figures.push_back(name);
      }
    }
    drive_note = "the drive could not be read (" + why_no_drive + "): the figures that need it are " +
                 (kept > 0 ? "kept from the earlier report" : "missing") +
                 (summary.missing_figures.empty() || kept == 0 ? std::string()
                                                              : std::string(", some missing"));
  }
  const std::string absent_note = drive ? std::string("not drawn") : drive_note;

  Page page;
  page.staging = staging;
  page.shown = &summary.figures;
  std::ostringstream& html = page.html;
  std::string head = HtmlHead("roadcalib calibration: " + record.drive_name);
  head.insert(head.rfind("</head>"), std::string(kStyle) + "<style>\n" + PairAndFlickerCss() + "</style>\n");
  html << head << "<body>\n<h1>Calibration report: " << HtmlEscape(record.drive_name) << "</h1>\n"
       << "<nav><a href=\"#result\">Result</a><a href=\"#overlays\">Overlays</a>"
          "<a href=\"#paste\">Ready to paste</a><a href=\"#curves\">Cost curves</a>"
          "<a href=\"#checks\">Self-checks</a><a href=\"#convergence\">Convergence</a>"
          "<a href=\"#map\">3D map</a><a href=\"#selection\">Image selection</a>"
          "<a href=\"#provenance\">Provenance</a></nav>\n";
  WriteVerdict(summary.verdict, result, record, html);
  if (!drive_note.empty()) html << "<p class=\"note\">" << HtmlEscape(drive_note) << ".</p>\n";
  WriteGlance(result, absent_note, page);
  // The result first, then the pictures that show whether it is right; the diagnostics of how it
  // was found last.
  WriteResultSection(result, record, options, html);
  WriteOverlaySection(result, figures ? &*figures : nullptr, absent_note, page);
  WritePasteSection(result, record, html);

  html << "<h2 id=\"curves\">Cost curves around the optimum</h2>\n";
  page.Figure(kCostCurves, "cost curves of the six parameters",
              "Each parameter swept around the optimum with the others fixed: "
              "every cost term and f_sum, each scaled to 0 at its lowest and 1 at its highest value "
              "over the sweep (their units differ; the table below gives how far each rose before the "
              "scaling). A clear minimum at 0 means the axis is constrained; a flat or still-falling "
              "curve, that it is not.",
              result.sweeps.empty() ? "no cost curves were computed" : "not drawn");
  WriteSweepRises(result, html);
  WriteSelfCheckSection(result, html);
  html << "<h2 id=\"convergence\">Convergence</h2>\n";
  page.Figure(kConvergence, "convergence of the optimiser",
              "f_sum at every cost evaluation of the optimiser, one colour per pyramid level (levels "
              "render at different scales, so their values differ), and the best value so far.",
              result.trace.empty() ? "no optimisation ran" : "not drawn");
  html << "<h2 id=\"map\">3D view of the map</h2>\n";
  page.Figure(MapViewFigureName(), "3D view of the local map",
              "The local map accumulated from the LiDAR scans (" +
                  (figures ? std::to_string(figures->map_points) + " points from " +
                                 std::to_string(figures->scans_used) + " scans, "
                           : std::string()) +
                  "coloured by intensity), the vehicle's path (red line) and the camera at each chosen "
                  "image: the estimate in orange, the initial guess in grey.",
              absent_note);
  WriteSelectionSection(result, options, absent_note, page);

  summary.seconds = SecondsSince(start);
  WriteProvenance(result, record, options, report_options.verdict, summary.seconds, drive_note, html);
  html << "</body>\n</html>\n";

  const fs::path staged_html = out.Stage() / ReportHtmlName();
  {
    std::ofstream page_file(staged_html, std::ios::trunc);
    page_file << html.str();
    page_file.close();
    if (!page_file) throw InputError(html_file, "could not write the report");
  }
  summary.html = html_file;
  return summary;
}

// The figures move into place, then the page (its old version removed first); figures of the
// earlier report that this one does not draw are removed.
CalibrationReportSummary WriteReport(const Drive* drive, const CalibrationResult& result,
                                     const CalibrationRecord& record,
                                     const CalibrationReportOptions& report_options, OutputFolder& out,
                                     const std::string& why_no_drive, const ProgressCallback& progress) {
  CalibrationReportSummary summary =
      StageReport(drive, result, record, report_options, out, why_no_drive, progress);
  out.Commit(kReportGroup, {ReportHtmlName()});
  return summary;
}

OutputFolderOptions ReportFolderOptions(const Drive* drive) {
  OutputFolderOptions rule;
  rule.command = "report";
  if (drive) rule.inputs = {drive->source};
  return rule;
}

}  // namespace

CalibrationReportSummary WriteCalibrationReport(const Drive& drive, const CalibrationResult& result,
                                                const CalibrationRecord& record,
                                                const CalibrationReportOptions& options,
                                                OutputFolder& out, const ProgressCallback& progress) {
  return WriteReport(&drive, result, record, options, out, "", progress);
}

CalibrationReportSummary StageCalibrationReport(const Drive& drive, const CalibrationResult& result,
                                                const CalibrationRecord& record,
                                                const CalibrationReportOptions& options,
                                                OutputFolder& out, const ProgressCallback& progress) {
  return StageReport(&drive, result, record, options, out, "", progress);
}

void UnstageCalibrationReport(OutputFolder& out) {
  const fs::path staging = out.Stage();
  std::error_code ignored;
  fs::remove(staging / ReportHtmlName(), ignored);
  fs::remove_all(staging / ReportFilesFolder(), ignored);
}

std::map<std::string, std::string> ReportGroupsByTop() {
  return {{ReportHtmlName(), kReportGroup}, {ReportFilesFolder(), kReportGroup}};
}

CalibrationReportSummary WriteCalibrationReportWithoutDrive(const CalibrationResult& result,
                                                            const CalibrationRecord& record,
                                                            const CalibrationReportOptions& options,
                                                            OutputFolder& out,
                                                            const std::string& why_no_drive,
                                                            const ProgressCallback& progress) {
  return WriteReport(nullptr, result, record, options, out, why_no_drive, progress);
}

CalibrationReportSummary WriteCalibrationReport(const Drive& drive, const CalibrationResult& result,
                                                const CalibrationRecord& record,
                                                const CalibrationReportOptions& options,
                                                const fs::path& dir, const ProgressCallback& progress) {
  OutputFolder out(dir, ReportFolderOptions(&drive));
  return WriteCalibrationReport(drive, result, record, options, out, progress);
}

CalibrationReportSummary WriteCalibrationReportWithoutDrive(const CalibrationResult& result,
                                                            const CalibrationRecord& record,
                                                            const CalibrationReportOptions& options,
                                                            const fs::path& dir,
                                                            const std::string& why_no_drive,
                                                            const ProgressCallback& progress) {
  OutputFolder out(dir, ReportFolderOptions(nullptr));
  return WriteCalibrationReportWithoutDrive(result, record, options, out, why_no_drive, progress);
}

}  // namespace roadcalib
