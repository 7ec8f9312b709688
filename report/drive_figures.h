// The report's pictures that need the drive itself (images, scans): for each chosen image the
// stereo diagnostics (road mask, voting lines and vanishing point, v-disparity with its fitted
// line), the LiDAR map projected with the initial and with the final extrinsic, and the camera's
// edges against the LiDAR render's edges, both overlays enlarged where the paint is; and the 3D view of the map with the trajectory and the
// camera frusta. File names depend only on the frame number, so a report rebuilt without the
// drive can find the pictures an earlier run drew.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "calib/calibrator.h"
#include "calib/io/drive.h"
#include "render/common/progress.h"

namespace roadcalib {

struct DriveFigureOptions {
  int overlay_point_stride = 3;    // draw every n-th visible map point, so the image shows through
  double max_depth_m = 40.0;       // map points farther than this are not drawn in overlays
  std::size_t max_map_points = 800'000;  // of the 3D view (subsampled beyond)
  // Scale of the edge pictures (of the camera resolution); 0: the finest pyramid level's, what
  // the edge cost saw.
  double edge_scale = 1.0;
  int map_width_px = 1280;
  int map_height_px = 640;
  bool Check() const {
    return overlay_point_stride > 0 && edge_scale >= 0 && edge_scale <= 1 && max_depth_m > 0 && max_map_points > 0 && map_width_px >= 64 &&
           map_height_px >= 64;
  }
};

// The file names of one chosen image's pictures (inside the report's figure folder).
struct ChosenImageFigures {
  int frame_index = 0;
  std::string vanishing_point;  // segments, voting lines, R_van and p_van over the image
  std::string road_mask;        // road mask tinted over the image, horizon
  std::string v_disparity;      // with the fitted road profile
  std::string overlay_initial;  // map points by LiDAR intensity, initial T_cam_vehicle
  std::string overlay_final;    // ... final T_cam_vehicle
  std::string edges_initial;    // camera edges (magenta) and LiDAR edges (green), initial
  std::string edges_final;      // ... final
  // The overlays' window (a third of the image wide, a quarter high) with the most road paint,
  // which the page shows as wide as a whole overlay: what a few pixels of misalignment look like.
  std::string zoom_initial;
  std::string zoom_final;
  std::vector<std::string> All() const;
};
ChosenImageFigures ChosenImageFigureNames(int frame_index);
inline const char* MapViewFigureName() { return "map_view.jpg"; }

struct DriveFigures {
  std::vector<ChosenImageFigures> images;  // in the order of result.frames
  std::string map_view;                    // empty when there was nothing to draw
  std::size_t map_points = 0;              // in the map the overlays and the view show
  std::size_t scans_used = 0;
  std::vector<int> lidar_edge_pixels_initial;  // per chosen image, for the captions
  std::vector<int> lidar_edge_pixels_final;
};

// Draws the pictures into `folder`. The map is accumulated as the calibration did
// (options.map) around the chosen images, or, for a calibration that chose none, around three
// frames spread over the drive (the overlays are then skipped). Throws InputError for unreadable
// drive files and std::runtime_error when a picture cannot be written.
DriveFigures WriteDriveFigures(const Drive& drive, const CalibrationResult& result,
                               const CalibrationOptions& options,
                               const DriveFigureOptions& figure_options,
                               const std::filesystem::path& folder,
                               const ProgressCallback& progress = nullptr);

}  // namespace roadcalib
