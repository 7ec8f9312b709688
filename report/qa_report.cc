#include "report/qa_report.h"

#include <fstream>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>
#include <stdexcept>

#include "calib/io/input_error.h"
#include "calib/io/kitti_common.h"
#include "calib/map/odometry_refinement.h"
#include "render/disc_raycaster.h"
#include "render/geometry/rigid_transform.h"
#include "report/figure_file.h"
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

QaResult WriteQaReport(const Drive& input_drive, const Eigen::Isometry3d& T_cam_vehicle,
                       const std::string& extrinsic_label, const QaOptions& options,
                       OutputFolder& out, const ProgressCallback& progress) {
  if (!options.Check()) throw std::invalid_argument("WriteQaReport: invalid options");
  const fs::path staging = out.Stage();
  // The odometry refined as the calibration refines it: the same map, the camera posed alike.
  const OdometryRefinement refined = RefineOdometry(input_drive, options.map, progress);
  const Drive& drive = refined.drive;

  const std::vector<std::size_t> chosen = SpreadFrames(drive.frames.size(), options.max_images);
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
  for (std::size_t k = 0; k < chosen.size(); ++k) {
    const StereoFrame& frame = drive.frames[chosen[k]];
    const Eigen::Isometry3d T_cam_world =
        T_cam_vehicle * drive.trajectory.T_world_vehicle(frame.timestamp_s).inverse();
    const RenderedView view = raycaster.Render(camera, T_cam_world, RenderOptions{});
    const cv::Mat image = drive.LoadImage(frame);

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
    QaFrame qa;
    qa.frame_index = frame.frame_index;
    qa.rendered_pixels = view.ValidCount();
    const std::string stem = "frame_" + KittiFrameName(frame.frame_index, 6);
    qa.intensity_overlay = PhotoName(stem + "_intensity");
    qa.depth_overlay = PhotoName(stem + "_depth");
    qa.render_comparison = PhotoName(stem + "_render");
    qa.blend = PhotoName(stem + "_blend");
    OverlayOptions by_intensity;
    SaveFigure(staging / qa.intensity_overlay, DrawPointOverlay(image, camera, points_cam, intensity, by_intensity));
    OverlayOptions by_depth;
    by_depth.value_max = options.max_depth_m;
    SaveFigure(staging / qa.depth_overlay, DrawPointOverlay(image, camera, points_cam, depth, by_depth));
    SaveFigure(staging / qa.render_comparison, RenderComparison(image, view));
    SaveFigure(staging / qa.blend, RenderBlend(image, view));
    result.frames.push_back(qa);
    ReportProgress(progress, "rendering frames", k + 1, chosen.size());
  }

  std::ostringstream html;
  html << HtmlHead("roadcalib QA: " + drive.name) << "<body>\n<h1>Visual QA: "
       << HtmlEscape(drive.name) << "</h1>\n<table>\n"
       << "<tr><th>drive</th><td><code>" << HtmlEscape(drive.source.string()) << "</code> ("
       << ToString(drive.format) << ")</td></tr>\n"
       << "<tr><th>camera</th><td>" << HtmlEscape(drive.camera_name) << "</td></tr>\n"
       << "<tr><th>extrinsic</th><td>" << HtmlEscape(extrinsic_label) << ": T_cam_vehicle "
       << TransformText(T_cam_vehicle) << "; T_vehicle_cam " << TransformText(T_cam_vehicle.inverse())
       << "</td></tr>\n"
       << "<tr><th>LiDAR crop</th><td>"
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
          "markings, curbs, cars and walls fall on the image's.</p>\n";
  for (const QaFrame& qa : result.frames) {
    html << "<h2>Frame " << qa.frame_index << "</h2>\n"
         << "<figure><img src=\"" << qa.intensity_overlay << "\" alt=\"intensity overlay, frame "
         << qa.frame_index << "\"><figcaption>Map points (every " << options.overlay_point_stride
         << "th visible one) coloured by normalised LiDAR intensity, blue low to red high.</figcaption></figure>\n"
         << "<figure><img src=\"" << qa.depth_overlay << "\" alt=\"depth overlay, frame "
         << qa.frame_index << "\"><figcaption>The same points coloured by depth, 0 m blue to "
         << options.max_depth_m << " m red.</figcaption></figure>\n"
         << "<figure><img src=\"" << qa.render_comparison << "\" alt=\"camera and LiDAR render, frame "
         << qa.frame_index << "\"><figcaption>Camera image (top) and the LiDAR-intensity render of the "
            "map by Embree ray casting (bottom; " << qa.rendered_pixels << " pixels covered).</figcaption></figure>\n"
         << "<figure><img src=\"" << qa.blend << "\" alt=\"camera and LiDAR blend, frame "
         << qa.frame_index << "\"><figcaption>Camera in magenta, LiDAR render in green: aligned bright "
            "markings turn white, misaligned ones show a magenta and a green copy.</figcaption></figure>\n";
  }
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
