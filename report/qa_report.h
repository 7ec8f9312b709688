// Visual QA of an extrinsic, the tool's second use: the local map rendered into chosen frames
// with any T_cam_vehicle, as overlays a person checks at a glance, with an index.html.
#pragma once

#include <Eigen/Geometry>
#include <filesystem>
#include <string>
#include <vector>

#include "calib/cost/edge_alignment_cost.h"
#include "calib/io/drive.h"
#include "calib/io/output_folder.h"
#include "calib/map/local_map.h"
#include "render/common/progress.h"

namespace roadcalib {

struct QaOptions {
  int max_images = 6;             // frames rendered, spread evenly over the drive's frames
  // These frames (frame numbers) instead, for example the ones a calibration chose; those the
  // drive does not hold are skipped.
  std::vector<int> frames;
  LocalMapOptions map;
  int overlay_point_stride = 8;   // draw every n-th visible map point, so the image stays visible
  double max_depth_m = 60.0;      // depth colour scale: 0 (blue) .. max (red)
  bool Check() const { return max_images > 0 && overlay_point_stride > 0 && max_depth_m > 0 && map.Check(); }
};

// An extrinsic to look at, and what the page calls it.
struct QaExtrinsic {
  Eigen::Isometry3d T_cam_vehicle = Eigen::Isometry3d::Identity();
  std::string label;
};

// One frame under one extrinsic.
struct QaView {
  std::string intensity_overlay;  // file names inside the output folder
  std::string depth_overlay;
  std::string render_comparison;  // camera image above the LiDAR-intensity render
  std::string blend;              // camera in magenta, LiDAR render in green
  int rendered_pixels = 0;        // pixels the map covers
  // How far the render's paint lies from the image's (MeasurePaintDistance at full scale, the
  // image's road from stereo); not measured where the drive has no partner image or no paint.
  PaintDistance alignment;
};

struct QaFrame {
  int frame_index = 0;
  std::vector<QaView> views;  // one per extrinsic, in the order given
  bool covered = true;        // the map covers at least kMinCoveredFraction of the image (first extrinsic)
};
constexpr double kMinCoveredFraction = 0.01;

struct QaResult {
  std::vector<QaFrame> frames;
  std::filesystem::path index_html;
  std::size_t map_points = 0;
  std::size_t scans_used = 0;
  FreeSpaceStats moving_removed;  // what the static-map filter took out
  LaserGainStats laser_gain;
};

// The frames QA renders: at most `count`, evenly spread, always the first and the last.
std::vector<std::size_t> SpreadFrames(std::size_t frame_count, int count);

// Renders the frames under each extrinsic (one, or two side by side with a flicker between them)
// and writes DIR/index.html with the overlays beside it, under the output
// rule (calib/io/output_folder.h): staged, then moved into place with the page last, replacing
// an earlier QA output there (its files that this one does not write are removed). The first
// form opens DIR itself and so refuses (InputError) a DIR that is the drive, holds a drive or
// holds files roadcalib did not write.
QaResult WriteQaReport(const Drive& drive, const Eigen::Isometry3d& T_cam_vehicle,
                       const std::string& extrinsic_label, const QaOptions& options,
                       const std::filesystem::path& out_dir, const ProgressCallback& progress = nullptr);
QaResult WriteQaReport(const Drive& drive, const Eigen::Isometry3d& T_cam_vehicle,
                       const std::string& extrinsic_label, const QaOptions& options,
                       OutputFolder& out, const ProgressCallback& progress = nullptr);
QaResult WriteQaReport(const Drive& drive, const std::vector<QaExtrinsic>& extrinsics,
                       const QaOptions& options, OutputFolder& out,
                       const ProgressCallback& progress = nullptr);

}  // namespace roadcalib
