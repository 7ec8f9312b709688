#include "report/drive_figures.h"

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <algorithm>
#include <stdexcept>

#include "calib/cost/cost_image.h"
#include "calib/cost/edge_alignment_cost.h"
#include "calib/map/local_map.h"
#include "calib/map/odometry_refinement.h"
#include "calib/stereo/stereo_drawing.h"
#include "render/disc_raycaster.h"
#include "render/embree/embree_device.h"
#include "report/figure_file.h"
#include "report/overlay.h"
#include "report/plots/map_view.h"
#include "report/qa_report.h"

namespace roadcalib {
namespace {

namespace fs = std::filesystem;

const StereoFrame* FindFrame(const Drive& drive, int frame_index) {
  for (const StereoFrame& frame : drive.frames) {
    if (frame.frame_index == frame_index) return &frame;
  }
  return nullptr;
}

// The visible map points (every stride-th, nearer than max_depth) over the image, coloured by
// normalised LiDAR intensity: painted markings red over white paint when aligned.
cv::Mat DrawProjection(const cv::Mat& image, const PinholeCamera& camera, const LocalMap& map,
                       const DiscRaycaster& raycaster, const Eigen::Isometry3d& T_cam_world,
                       const DriveFigureOptions& options) {
  const RenderedView view = raycaster.Render(camera, T_cam_world, RenderOptions{});
  const std::vector<std::uint32_t> visible = view.VisiblePoints();
  std::vector<Eigen::Vector3f> points_cam;
  std::vector<float> intensity;
  const Eigen::Isometry3f T = T_cam_world.cast<float>();
  for (std::size_t i = 0; i < visible.size(); i += static_cast<std::size_t>(options.overlay_point_stride)) {
    const Eigen::Vector3f p = T * map.points.points_world[visible[i]];
    if (p.z() > options.max_depth_m) continue;
    points_cam.push_back(p);
    intensity.push_back(map.points.intensity[visible[i]]);
  }
  OverlayOptions overlay;
  overlay.legend = "LiDAR intensity";
  return DrawPointOverlay(image, camera, points_cam, intensity, overlay);
}

// The finest level's camera edges (magenta) and the LiDAR edges of the map rendered with
// T_cam_vehicle (green), where both coincide white, over the dimmed level image; scaled back to
// the camera's size. `edge_pixels` receives the number of LiDAR edge pixels.
cv::Mat DrawEdges(const CostLevelImage& level, const DiscRaycaster& raycaster,
                  const Eigen::Isometry3d& T_cam_world, const EdgeAlignmentOptions& edge_options,
                  const cv::Size& size, int* edge_pixels) {
  const RenderedView view = raycaster.Render(level.camera, T_cam_world, RenderOptions{});
  cv::Mat lidar_edges = LidarEdges(view, level, edge_options);
  *edge_pixels = cv::countNonZero(lidar_edges);
  cv::Mat dim = level.grey * 0.45;
  std::vector<cv::Mat> channels = {dim.clone(), dim.clone(), dim.clone()};  // B, G, R
  channels[0].setTo(255, level.camera_edges);
  channels[2].setTo(255, level.camera_edges);
  channels[1].setTo(255, lidar_edges);
  cv::Mat picture;
  cv::merge(channels, picture);
  cv::Mat scaled;
  cv::resize(picture, scaled, size, 0, 0, cv::INTER_NEAREST);
  return scaled;
}

// The window, a third of the image wide and a quarter high, holding the most of the image's road
// paint (MarkingMask inside the road mask); the lower middle of the image when it shows none.
cv::Rect PaintWindow(const cv::Mat& grey, const cv::Mat& road_mask, double cy) {
  const cv::Size size(std::max(1, grey.cols / 3), std::max(1, grey.rows / 4));
  cv::Mat paint = cv::Mat::zeros(grey.size(), CV_8U);
  MarkingMask(grey, cy, CostLevelOptions{}).copyTo(paint, road_mask);
  cv::Mat sums;
  cv::integral(paint / 255, sums, CV_32S);
  cv::Rect best((grey.cols - size.width) / 2, grey.rows - size.height, size.width, size.height);
  int most = 0;
  const int step = 8;
  for (int y = 0; y + size.height <= grey.rows; y += step) {
    for (int x = 0; x + size.width <= grey.cols; x += step) {
      const int n = sums.at<int>(y + size.height, x + size.width) - sums.at<int>(y, x + size.width) -
                    sums.at<int>(y + size.height, x) + sums.at<int>(y, x);
      if (n > most) {
        most = n;
        best = cv::Rect(x, y, size.width, size.height);
      }
    }
  }
  return best;
}


}  // namespace

std::vector<std::string> ChosenImageFigures::All() const {
  return {vanishing_point, road_mask, v_disparity, overlay_initial, overlay_final, edges_initial,
          edges_final, zoom_initial, zoom_final};
}

ChosenImageFigures ChosenImageFigureNames(int frame_index) {
  char stem[32];
  std::snprintf(stem, sizeof(stem), "frame_%06d_", frame_index);
  const std::string s = stem;
  ChosenImageFigures names;
  names.frame_index = frame_index;
  names.vanishing_point = PhotoName(s + "vanishing_point");
  names.road_mask = PhotoName(s + "road_mask");
  names.v_disparity = s + "v_disparity.png";
  names.overlay_initial = PhotoName(s + "overlay_initial");
  names.overlay_final = PhotoName(s + "overlay_final");
  names.edges_initial = PhotoName(s + "edges_initial");
  names.edges_final = PhotoName(s + "edges_final");
  names.zoom_initial = PhotoName(s + "zoom_initial");
  names.zoom_final = PhotoName(s + "zoom_final");
  return names;
}

DriveFigures WriteDriveFigures(const Drive& input_drive, const CalibrationResult& result,
                               const CalibrationOptions& options,
                               const DriveFigureOptions& figure_options, const fs::path& folder,
                               const ProgressCallback& progress) {
  if (!figure_options.Check()) throw std::invalid_argument("WriteDriveFigures: invalid options");
  DriveFigures figures;
  // The odometry refined as the calibration refined it, so that the figures show its map.
  const OdometryRefinement refined = RefineOdometry(input_drive, options.map, progress);
  const Drive& drive = refined.drive;
  std::vector<const StereoFrame*> chosen;
  for (const int f : result.frames) {
    if (const StereoFrame* frame = FindFrame(drive, f)) chosen.push_back(frame);
  }
  std::vector<double> times;
  for (const StereoFrame* frame : chosen) times.push_back(frame->timestamp_s);
  if (times.empty()) {
    for (const std::size_t f : SpreadFrames(drive.frames.size(), 3)) times.push_back(drive.frames[f].timestamp_s);
  }
  if (times.empty()) return figures;
  const LocalMap map = BuildLocalMap(drive, times, options.map, progress);
  figures.map_points = map.points.size();
  figures.scans_used = map.scans_used;
  const PinholeCamera& camera = drive.stereo.camera;
  const cv::Size size(camera.width, camera.height);

  if (!map.points.empty()) {
    const EmbreeDevice device;
    const DiscRaycaster raycaster(device, map.points);
    const PyramidLevel& finest = options.schedule.back();
    CostLevelOptions level_options;
    level_options.scale = figure_options.edge_scale > 0 ? figure_options.edge_scale : finest.scale;
    level_options.blur_sigma_px = finest.blur_sigma_px;
    level_options.marking_edges = options.costs.edge.camera_marking_edges;  // as the cost's
    level_options.marking_regions = options.costs.edge.edges == EdgeAlignmentOptions::Edges::kPaint;
    for (std::size_t k = 0; k < chosen.size(); ++k) {
      const StereoFrame& frame = *chosen[k];
      const ChosenImageFigures names = ChosenImageFigureNames(frame.frame_index);
      StereoImages stereo;
      const ImageAnalysis analysis = AnalyseImage(drive, frame, options.selection.analysis, &stereo);
      SaveFigure(folder / names.vanishing_point,
           DrawVanishingPoint(stereo.image, analysis, options.selection.analysis.vanishing.rho1_deg));
      SaveFigure(folder / names.road_mask, DrawRoadMask(stereo.image, stereo.road_mask, analysis.profile));
      SaveFigure(folder / names.v_disparity, DrawVDisparity(stereo.v_disparity, analysis.profile));

      const Eigen::Isometry3d T_vehicle_world =
          drive.trajectory.T_world_vehicle(frame.timestamp_s).inverse();
      const Eigen::Isometry3d initial = result.initial_T_cam_vehicle * T_vehicle_world;
      const Eigen::Isometry3d final = result.T_cam_vehicle * T_vehicle_world;
      const cv::Mat overlay_initial = DrawProjection(stereo.image, camera, map, raycaster, initial, figure_options);
      const cv::Mat overlay_final = DrawProjection(stereo.image, camera, map, raycaster, final, figure_options);
      SaveFigure(folder / names.overlay_initial, overlay_initial);
      SaveFigure(folder / names.overlay_final, overlay_final);
      const cv::Rect window = PaintWindow(stereo.image, stereo.road_mask, camera.cy);
      // At the camera's resolution: the page shows a third of the image as wide as the whole.
      SaveFigure(folder / names.zoom_initial, overlay_initial(window).clone());
      SaveFigure(folder / names.zoom_final, overlay_final(window).clone());

      CostImage cost_image;
      cost_image.frame_index = frame.frame_index;
      cost_image.T_vehicle_world = T_vehicle_world;
      cost_image.grey = stereo.image;
      cost_image.road_mask = stereo.road_mask;
      const CostLevelImage level = PrepareCostLevel(cost_image, camera, level_options);
      int before = 0, after = 0;
      SaveFigure(folder / names.edges_initial,
           DrawEdges(level, raycaster, initial, options.costs.edge, size, &before));
      SaveFigure(folder / names.edges_final, DrawEdges(level, raycaster, final, options.costs.edge, size, &after));
      figures.lidar_edge_pixels_initial.push_back(before);
      figures.lidar_edge_pixels_final.push_back(after);
      figures.images.push_back(names);
      ReportProgress(progress, "drawing the chosen images", k + 1, chosen.size());
    }
  }

  // The 3D view: the map by intensity, the driven path, the camera at each chosen image (final
  // extrinsic orange, initial grey).
  plots::MapView view;
  view.points_world.resize(3, static_cast<Eigen::Index>(map.points.size()));
  for (std::size_t i = 0; i < map.points.size(); ++i) {
    view.points_world.col(static_cast<Eigen::Index>(i)) = map.points.points_world[i].cast<double>();
  }
  view.point_values.assign(map.points.intensity.begin(), map.points.intensity.end());
  view.max_points = figure_options.max_map_points;
  view.point_size_px = 1.5;
  std::vector<Eigen::Vector3d> path;
  const double t0 = drive.frames.front().timestamp_s, t1 = drive.frames.back().timestamp_s;
  const int samples = 200;
  for (int k = 0; k <= samples; ++k) {
    const double t = t0 + (t1 - t0) * k / samples;
    if (drive.trajectory.Covers(t)) path.push_back(drive.trajectory.T_world_vehicle(t).translation());
  }
  view.trajectory_world.resize(3, static_cast<Eigen::Index>(path.size()));
  for (std::size_t i = 0; i < path.size(); ++i) view.trajectory_world.col(static_cast<Eigen::Index>(i)) = path[i];
  for (const StereoFrame* frame : chosen) {
    const Eigen::Isometry3d T_world_vehicle = drive.trajectory.T_world_vehicle(frame->timestamp_s);
    for (const bool final : {false, true}) {
      plots::Frustum frustum;
      const Eigen::Isometry3d& T_cam_vehicle = final ? result.T_cam_vehicle : result.initial_T_cam_vehicle;
      frustum.T_world_cam = (T_world_vehicle * T_cam_vehicle.inverse()).matrix();
      frustum.fx = camera.fx;
      frustum.fy = camera.fy;
      frustum.cx = camera.cx;
      frustum.cy = camera.cy;
      frustum.width_px = camera.width;
      frustum.height_px = camera.height;
      frustum.depth_m = 3.0;
      frustum.color_rgb = final ? Eigen::Vector3d(0.90, 0.60, 0.0) : Eigen::Vector3d(0.6, 0.6, 0.6);
      view.frusta.push_back(frustum);
    }
  }
  view.width_px = figure_options.map_width_px;
  view.height_px = figure_options.map_height_px;
  view.jpeg_quality = kPhotoJpegQuality;  // a rendered point cloud is a photograph
  if (map.points.size() > 0 || !path.empty()) {
    ReportProgress(progress, "drawing the map", 0, 1);
    plots::WriteMapView(view, folder / MapViewFigureName());
    figures.map_view = MapViewFigureName();
    ReportProgress(progress, "drawing the map", 1, 1);
  }
  return figures;
}

}  // namespace roadcalib
