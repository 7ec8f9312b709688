#include "report/qa_report.h"

#include <algorithm>
#include <fstream>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>
#include <stdexcept>

#include "calib/cost/cost_image.h"
#include "calib/io/input_error.h"
#include "calib/io/kitti_common.h"
#include "calib/map/odometry_refinement.h"
#include "calib/stereo/stereo_analysis.h"
#include "render/disc_raycaster.h"
#include "render/geometry/rigid_transform.h"
#include "report/figure_file.h"
#include "report/alignment_text.h"
#include "report/html.h"
#include "report/overlay.h"

namespace roadcalib {
namespace {

namespace fs = std::filesystem;
constexpr const char* kIndexName = "index.html";

// The camera image above the LiDAR-intensity render (grey, black where the map is empty).
cv::Mat RenderComparison(const cv::Mat& image, const RenderedView& view) {
  cv::Mat render;
  view.intensity.convertTo(render, CV_8U, 255.0);
  cv::Mat top, bottom, stacked;
  cv::cvtColor(image, top, cv::COLOR_GRAY2BGR);
  cv::cvtColor(render, bottom, cv::COLOR_GRAY2BGR);
  cv::vconcat(top, bottom, stacked);
  return stacked;
}

// Camera grey in magenta, LiDAR-intensity render in green: where bright paint of both coincides
// it turns white; a misaligned marking shows as a magenta and a green copy side by side.
cv::Mat RenderBlend(const cv::Mat& image, const RenderedView& view) {
  cv::Mat render;
  view.intensity.convertTo(render, CV_8U, 255.0);
  cv::Mat blend;
  cv::merge(std::vector<cv::Mat>{image, render, image}, blend);
  return blend;
}

std::string TransformText(const Eigen::Isometry3d& T) {
  const Vector6d v = ToXyzRpy(T);
  std::ostringstream text;
  text.setf(std::ios::fixed);
  text.precision(4);
  text << "xyz_m [" << v[0] << " " << v[1] << " " << v[2] << "], rpy_deg [" << v[3] * 180 / M_PI
       << " " << v[4] * 180 / M_PI << " " << v[5] * 180 / M_PI << "]";
  return text.str();
}

// How the odometry was refined before the map was built, in words.
std::string OdometryText(const OdometryRefinement& refined) {
  std::ostringstream text;
  text.setf(std::ios::fixed);
  text.precision(3);
  if (refined.registration && refined.registration->applied) {
    text << "turned into the LiDAR's frame by the scan registration ("
         << refined.registration->correction_deg << " deg)";
  } else {
    text << "as the drive gives it";
  }
  if (refined.levelling) {
    const RoadLevellingReport& l = *refined.levelling;
    if (l.applied) {
      text << "; levelled on the road: raised or lowered by " << l.rms_height_m << " m rms (at most "
           << l.max_height_m << " m)";
    } else {
      text << "; not levelled (" << l.message << ")";
    }
  }
  return text.str();
}

// The QA page's own style, on top of HtmlHead's and PairAndFlickerCss().
constexpr const char* kWarningCss =
    ".warning { background: #fff6d6; padding: 0.4em 0.8em; border-left: 4px solid #d9a400; }\n";

// The stereo road mask of a frame, or, where the drive has no partner image or stereo finds no
// road, the image below its principal point (where a forward camera sees the road).
cv::Mat RoadMask(const Drive& drive, const StereoFrame& frame, const StereoAnalysisOptions& analysis) {
  const PinholeCamera& camera = drive.stereo.camera;
  if (!frame.partner_image.empty()) {
    StereoImages stereo;
    const ImageAnalysis result = AnalyseImage(drive, frame, analysis, &stereo);
    if (result.road_found && !stereo.road_mask.empty()) return stereo.road_mask;
  }
  cv::Mat below = cv::Mat::zeros(camera.height, camera.width, CV_8U);
  const int top = std::clamp(static_cast<int>(camera.cy), 0, camera.height);
  below.rowRange(top, camera.height).setTo(255);
  return below;
}

// One frame under one extrinsic: the overlays and renders into `staging`, the paint distance.
QaView DrawView(const cv::Mat& image, const cv::Mat& road, const PinholeCamera& camera,
                const LocalMap& map, const DiscRaycaster& raycaster,
                const Eigen::Isometry3d& T_cam_world, const QaOptions& options,
                const std::string& stem, const fs::path& staging) {
  const RenderedView view = raycaster.Render(camera, T_cam_world, RenderOptions{});
  // The visible map points, thinned so the image shows through.
  const std::vector<std::uint32_t> visible = view.VisiblePoints();
  std::vector<Eigen::Vector3f> points_cam;
  std::vector<float> intensity, depth;
  const Eigen::Isometry3f T = T_cam_world.cast<float>();
  for (std::size_t i = 0; i < visible.size(); i += static_cast<std::size_t>(options.overlay_point_stride)) {
    const Eigen::Vector3f p = T * map.points.points_world[visible[i]];
    points_cam.push_back(p);
    intensity.push_back(map.points.intensity[visible[i]]);
    depth.push_back(p.z());
  }
  QaView qa;
  qa.rendered_pixels = view.ValidCount();
  qa.intensity_overlay = PhotoName(stem + "_intensity");
  qa.depth_overlay = PhotoName(stem + "_depth");
  qa.render_comparison = PhotoName(stem + "_render");
  qa.blend = PhotoName(stem + "_blend");
  OverlayOptions by_intensity;
  by_intensity.legend = "LiDAR intensity";
  SaveFigure(staging / qa.intensity_overlay, DrawPointOverlay(image, camera, points_cam, intensity, by_intensity));
  OverlayOptions by_depth;
  by_depth.value_max = options.max_depth_m;
  by_depth.legend = "depth";
  by_depth.low_label = "0 m";
  by_depth.high_label = Fixed(options.max_depth_m, 0) + " m";
  SaveFigure(staging / qa.depth_overlay, DrawPointOverlay(image, camera, points_cam, depth, by_depth));
  SaveFigure(staging / qa.render_comparison, RenderComparison(image, view));
  SaveFigure(staging / qa.blend, RenderBlend(image, view));
  CostImage cost_image;
  cost_image.grey = image;
  cost_image.road_mask = road;
  CostLevelOptions full_scale;
  full_scale.scale = 1.0;
  qa.alignment = MeasurePaintDistance(view, PrepareCostLevel(cost_image, camera, full_scale),
                                      EdgeAlignmentOptions{});
  return qa;
}

// The frames to render: options.frames where the drive has them, else spread over the drive.
std::vector<std::size_t> QaFrameIndices(const Drive& drive, const QaOptions& options) {
  if (options.frames.empty()) return SpreadFrames(drive.frames.size(), options.max_images);
  std::vector<std::size_t> chosen;
  for (const int f : options.frames) {
    for (std::size_t i = 0; i < drive.frames.size(); ++i) {
      if (drive.frames[i].frame_index == f) chosen.push_back(i);
    }
  }
  return chosen;
}

void WriteUncoveredWarning(const QaResult& result, std::ostringstream& html) {
  std::string frames;
  for (const QaFrame& qa : result.frames) {
    if (!qa.covered) frames += " " + std::to_string(qa.frame_index);
  }
  if (frames.empty()) return;
  html << "<p class=\"warning\" id=\"uncovered\">The map covers less than "
       << Fixed(100 * kMinCoveredFraction, 0) << " % of frame(s)" << frames
       << ": nothing of the LiDAR lands there with this extrinsic (an extrinsic far off, a map "
          "window that misses the road the camera sees, or scans that end before it).</p>\n";
}

void WriteAlignmentTable(const QaResult& result, const std::vector<QaExtrinsic>& extrinsics,
                         std::ostringstream& html) {
  html << "<table class=\"numbers\" id=\"alignment\"><tr><th>frame</th>";
  for (const QaExtrinsic& e : extrinsics) {
    html << "<th>alignment, " << HtmlEscape(e.label) << "</th><th>pixels covered</th>";
  }
  html << "</tr>\n";
  for (const QaFrame& qa : result.frames) {
    html << "<tr><td>" << qa.frame_index << "</td>";
    for (const QaView& view : qa.views) {
      html << "<td>" << PaintDistanceText(view.alignment) << "</td><td>" << view.rendered_pixels << "</td>";
    }
    html << "</tr>\n";
  }
  html << "</table>\n";
}

void WriteFrame(const QaFrame& qa, const std::vector<QaExtrinsic>& extrinsics, const QaOptions& options,
                std::ostringstream& html) {
  const std::string frame = std::to_string(qa.frame_index);
  html << "<h2>Frame " << frame << "</h2>\n";
  if (!qa.covered) html << "<p class=\"warning\">The map covers almost nothing of this frame.</p>\n";
  if (qa.views.size() == 2) {
    // A and B side by side, then in turn.
    const std::string& a = extrinsics[0].label;
    const std::string& b = extrinsics[1].label;
    html << "<div class=\"grid2\">\n";
    for (std::size_t e = 0; e < 2; ++e) {
      const QaView& view = qa.views[e];
      html << LinkedFigureHtml(view.intensity_overlay, "intensity overlay, frame " + frame + ", " + extrinsics[e].label,
                         (e == 0 ? "A: " : "B: ") + HtmlEscape(extrinsics[e].label) +
                             "; map points by LiDAR intensity; alignment " + PaintDistanceText(view.alignment) + ".");
    }
    for (std::size_t e = 0; e < 2; ++e) {
      const QaView& view = qa.views[e];
      html << LinkedFigureHtml(view.blend, "camera and LiDAR blend, frame " + frame + ", " + extrinsics[e].label,
                         (e == 0 ? "A: " : "B: ") + std::string("camera in magenta, LiDAR render in green (") +
                             std::to_string(view.rendered_pixels) + " pixels covered).");
    }
    html << FlickerFigureHtml(qa.views[0].intensity_overlay, qa.views[1].intensity_overlay,
                        "A and B in turn, frame " + frame,
                        "A (" + HtmlEscape(a) + ") and B (" + HtmlEscape(b) + ") in turn: what differs moves; "
                        "point at it to hold it.")
         << FlickerFigureHtml(qa.views[0].blend, qa.views[1].blend, "A and B blends in turn, frame " + frame,
                        "The blends of A and B in turn.")
         << "</div>\n";
    return;
  }
  const QaView& view = qa.views.front();
  html << LinkedFigureHtml(view.intensity_overlay, "intensity overlay, frame " + frame,
                     "Map points (every " + std::to_string(options.overlay_point_stride) +
                         "th visible one) coloured by normalised LiDAR intensity, blue low to red high; "
                         "alignment " + PaintDistanceText(view.alignment) + ".")
       << LinkedFigureHtml(view.depth_overlay, "depth overlay, frame " + frame,
                     "The same points coloured by depth, 0 m blue to " + Fixed(options.max_depth_m, 0) +
                         " m red.")
       << LinkedFigureHtml(view.render_comparison, "camera and LiDAR render, frame " + frame,
                     "Camera image (top) and the LiDAR-intensity render of the map by Embree ray casting "
                     "(bottom; " + std::to_string(view.rendered_pixels) + " pixels covered).")
       << LinkedFigureHtml(view.blend, "camera and LiDAR blend, frame " + frame,
                     "Camera in magenta, LiDAR render in green: aligned bright markings turn white, "
                     "misaligned ones show a magenta and a green copy.");
}

}  // namespace

std::vector<std::size_t> SpreadFrames(std::size_t frame_count, int count) {
  std::vector<std::size_t> chosen;
  if (frame_count == 0 || count <= 0) return chosen;
  const std::size_t n = std::min(frame_count, static_cast<std::size_t>(count));
  for (std::size_t k = 0; k < n; ++k) {
    chosen.push_back(n == 1 ? 0 : k * (frame_count - 1) / (n - 1));
  }
  return chosen;
}

QaResult WriteQaReport(const Drive& drive, const Eigen::Isometry3d& T_cam_vehicle,
                       const std::string& extrinsic_label, const QaOptions& options,
                       const fs::path& out_dir, const ProgressCallback& progress) {
  if (!options.Check()) throw std::invalid_argument("WriteQaReport: invalid options");
  OutputFolderOptions rule;
  rule.command = "qa";
  rule.inputs = {drive.source};
  OutputFolder out(out_dir, rule);
  return WriteQaReport(drive, T_cam_vehicle, extrinsic_label, options, out, progress);
}

QaResult WriteQaReport(const Drive& drive, const Eigen::Isometry3d& T_cam_vehicle,
                       const std::string& extrinsic_label, const QaOptions& options,
                       OutputFolder& out, const ProgressCallback& progress) {
  return WriteQaReport(drive, {QaExtrinsic{T_cam_vehicle, extrinsic_label}}, options, out, progress);
}

QaResult WriteQaReport(const Drive& input_drive, const std::vector<QaExtrinsic>& extrinsics,
                       const QaOptions& options, OutputFolder& out, const ProgressCallback& progress) {
  if (!options.Check() || extrinsics.empty() || extrinsics.size() > 2) {
    throw std::invalid_argument("WriteQaReport: invalid options");
  }
  const fs::path staging = out.Stage();
  // The odometry refined as the calibration refines it: the same map, the camera posed alike.
  const OdometryRefinement refined = RefineOdometry(input_drive, options.map, progress);
  const Drive& drive = refined.drive;
  const std::vector<std::size_t> chosen = QaFrameIndices(drive, options);
  std::vector<double> times;
  for (const std::size_t f : chosen) times.push_back(drive.frames[f].timestamp_s);
  const LocalMap map = BuildLocalMap(drive, times, options.map, progress);
  ReportProgress(progress, "building the BVH", 0, 1);
  const EmbreeDevice device;
  const DiscRaycaster raycaster(device, map.points);
  ReportProgress(progress, "building the BVH", 1, 1);

  QaResult result;
  result.map_points = map.points.size();
  result.scans_used = map.scans_used;
  result.moving_removed = map.free_space;
  result.laser_gain = map.laser_gain;
  const PinholeCamera& camera = drive.stereo.camera;
  const StereoAnalysisOptions analysis;
  for (std::size_t k = 0; k < chosen.size(); ++k) {
    const StereoFrame& frame = drive.frames[chosen[k]];
    const cv::Mat image = drive.LoadImage(frame);
    const cv::Mat road = RoadMask(drive, frame, analysis);
    QaFrame qa;
    qa.frame_index = frame.frame_index;
    for (std::size_t e = 0; e < extrinsics.size(); ++e) {
      const Eigen::Isometry3d T_cam_world =
          extrinsics[e].T_cam_vehicle * drive.trajectory.T_world_vehicle(frame.timestamp_s).inverse();
      const std::string stem = "frame_" + KittiFrameName(frame.frame_index, 6) + (e == 0 ? "" : "_compare");
      qa.views.push_back(DrawView(image, road, camera, map, raycaster, T_cam_world, options, stem, staging));
    }
    qa.covered = qa.views.front().rendered_pixels >=
                 kMinCoveredFraction * static_cast<double>(camera.width) * camera.height;
    result.frames.push_back(qa);
    ReportProgress(progress, "rendering frames", k + 1, chosen.size());
  }

  std::ostringstream html;
  std::string head = HtmlHead("roadcalib QA: " + drive.name);
  head.insert(head.rfind("</head>"), std::string("<style>\n") + PairAndFlickerCss() + kWarningCss + "</style>\n");
  html << head << "<body>\n<h1>Visual QA: "
       << HtmlEscape(drive.name) << "</h1>\n<table>\n"
       << "<tr><th>drive</th><td><code>" << HtmlEscape(drive.source.string()) << "</code> ("
       << ToString(drive.format) << ")</td></tr>\n"
       << "<tr><th>camera</th><td>" << HtmlEscape(drive.camera_name) << "</td></tr>\n";
  for (std::size_t e = 0; e < extrinsics.size(); ++e) {
    const Eigen::Isometry3d& T = extrinsics[e].T_cam_vehicle;
    html << "<tr><th>" << (extrinsics.size() == 1 ? "extrinsic" : e == 0 ? "extrinsic A" : "extrinsic B")
         << "</th><td>" << HtmlEscape(extrinsics[e].label) << ": T_cam_vehicle " << TransformText(T)
         << "; T_vehicle_cam " << TransformText(T.inverse()) << "</td></tr>\n";
  }
  html << "<tr><th>LiDAR crop</th><td>"
       << (drive.lidar_azimuth_deg ? "azimuth " + drive.lidar_azimuth_deg->ToString() + " deg" : "none")
       << "</td></tr>\n"
       << "<tr><th>local map</th><td>" << result.map_points << " points from " << result.scans_used
       << " scans, " << options.map.window_behind_m << " m behind to " << options.map.window_ahead_m
       << " m ahead of each frame; " << result.moving_removed.points_removed
       << " points of moving objects removed (seen through by other sweeps); "
       << result.laser_gain.normalised << " of " << result.laser_gain.lasers
       << " lasers' intensities normalised</td></tr>\n"
       << "<tr><th>odometry</th><td>" << OdometryText(refined) << "</td></tr>\n</table>\n"
       << "<p>The map is accumulated from every scan in the window with the odometry, so what lands "
          "on an image comes from scans taken before and after it. Well calibrated, the map's lane "
          "markings, curbs, cars and walls fall on the image's. Alignment: the median distance from "
          "the road paint the camera sees to the nearest paint in the map's render, in pixels (0 "
          "on it; stereo finds the road). Click a picture for its full size.</p>\n";
  WriteUncoveredWarning(result, html);
  WriteAlignmentTable(result, extrinsics, html);
  for (const QaFrame& qa : result.frames) WriteFrame(qa, extrinsics, options, html);
  html << "</body>\n</html>\n";
  {
    std::ofstream index(staging / kIndexName);
    index << html.str();
    if (!index) throw InputError(staging / kIndexName, "could not write");
  }
  out.Commit("qa", {kIndexName});  // the page last; an earlier QA's other files removed
  result.index_html = out.dir() / kIndexName;
  return result;
}

}  // namespace roadcalib
