// A 3D view of the accumulated map written as PNG or JPEG (VTK, rendered off-screen): the point cloud
// coloured by a scalar (e.g. LiDAR intensity), the vehicle trajectory and the cameras' frusta, seen
// from above at an angle, with a camera placed to frame the data.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace roadcalib::plots {

class OffscreenContext;

// A pinhole camera drawn as a pyramid from its centre to the image corners at depth_m.
struct Frustum {
  Eigen::Matrix4d T_world_cam = Eigen::Matrix4d::Identity();  // cam: x right, y down, z forward
  double fx = 0, fy = 0, cx = 0, cy = 0;                      // pixels
  int width_px = 0, height_px = 0;
  double depth_m = 2.0;
  std::optional<Eigen::Vector3d> color_rgb;  // [0, 1]; default: white
};

struct MapView {
  Eigen::Matrix3Xd points_world;       // one column per point; may be empty
  std::vector<double> point_values;    // one per point (colour scale), or empty: grey points
  std::optional<double> value_min;     // colour scale range; default: 2nd and 98th
  std::optional<double> value_max;     //   percentiles of the values
  std::size_t max_points = 2'000'000;  // more points are subsampled with a uniform stride
  double point_size_px = 2.0;
  Eigen::Matrix3Xd trajectory_world;  // polyline through the columns; may be empty
  std::vector<Frustum> frusta;
  std::string title;  // drawn top left; may be empty
  Eigen::Vector3d up_world = Eigen::Vector3d::UnitZ();
  double elevation_deg = 50.0;  // view direction's angle above the horizontal plane
  // Horizontal direction of the viewer around the data, degrees from the world x axis; default:
  // perpendicular to the data's longest horizontal extent, so a drive runs across the
  // image, from left to right.
  std::optional<double> azimuth_deg;
  int width_px = 1280;  // image size, 64 to 8192
  int height_px = 720;
  int jpeg_quality = 90;  // 1-100, when the file's name ends in .jpg

  std::string Problem() const;  // first problem found, empty when valid
  bool Check() const { return Problem().empty(); }
};

// Throws std::invalid_argument for a view that fails Check() or has nothing to draw,
// std::runtime_error when rendering or writing `file` fails. The file is JPEG when its name ends
// in .jpg, else PNG.
void WriteMapView(const MapView& view, const std::filesystem::path& file);
void WriteMapView(const MapView& view, const std::filesystem::path& file, OffscreenContext& context);

}  // namespace roadcalib::plots
