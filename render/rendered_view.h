// What a renderer of the map produces for one camera, and the options every renderer takes.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <opencv2/core/mat.hpp>
#include <vector>

#include "render/camera/pinhole_camera.h"

namespace roadcalib {

// Images of equal size (the camera scaled by RenderOptions::scale); invalid pixels hold 0
// (intensity, depth) or -1 (point_index).
struct RenderedView {
  cv::Mat intensity;    // CV_32F, normalised LiDAR intensity of the disc the pixel shows
  cv::Mat depth_m;      // CV_32F, z of that disc in the camera frame, metres
  cv::Mat valid;        // CV_8U, 255 where a disc covers the pixel
  cv::Mat point_index;  // CV_32S, index of that disc in the PointMap

  int ValidCount() const;
  // The distinct map points the view shows, ascending: the visible set the splat draws.
  std::vector<std::uint32_t> VisiblePoints() const;
};

struct RenderOptions {
  double scale = 1.0;        // render the camera at this scale (pyramid levels: 0.5, 0.25;
                             // above 1 supersamples)
  cv::Mat region;            // optional CV_8U mask at full camera size: render where it is != 0
  double min_depth_m = 0.5;  // discs nearer than this are ignored
  double max_depth_m = 150.0;

  bool Check() const { return scale > 0.0 && scale <= 2.0 && min_depth_m > 0.0 &&
                              max_depth_m > min_depth_m && (region.empty() || region.type() == CV_8U); }
};

// The renderers' common interface: camera model and pose in, view out (ARCHITECTURE "Rendering").
class MapRenderer {
 public:
  virtual ~MapRenderer() = default;
  virtual RenderedView Render(const PinholeCamera& camera, const Eigen::Isometry3d& T_cam_world,
                              const RenderOptions& options) const = 0;
};

// Allocates an all-invalid view of the given size.
RenderedView MakeEmptyView(int width, int height);
// The region mask resized to the scaled camera (nearest neighbour); empty when there is none.
cv::Mat ScaledRegion(const RenderOptions& options, const PinholeCamera& scaled_camera);

}  // namespace roadcalib
