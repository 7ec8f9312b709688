// Ray-traced camera images of the simulated world at one instant: sun with shadows cast by the
// 3D structure and the traffic, ambient sky light, lens vignetting, exposure with a gamma curve,
// slight optical blur and sensor noise; plus the truth masks of where the image sees road and
// paint.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <opencv2/core/mat.hpp>

#include "render/camera/pinhole_camera.h"
#include "render/sim/sim_scene.h"

namespace roadcalib::sim {

struct CameraLookOptions {
  double sun_irradiance = 1.0;  // relative to the ambient term's unit
  double ambient = 0.3;         // sky light reaching every surface, shadowed or not
  double exposure = 0.9;        // radiance scale before the tone curve
  // Auto-exposure: each frame's exposure is `exposure` times a factor drawn within 1 +- this,
  // and each camera of the pair differs from the frame's by a tenth of that again.
  double exposure_variation = 0.15;
  double vignetting = 0.3;  // relative loss of light in the image corners (cos^4-like falloff)
  double gamma = 2.2;
  double sky_top = 0.95;  // sky grey (0..1) straight up and at the horizon
  double sky_horizon = 0.8;
  double blur_sigma_px = 0.6;  // Gaussian optical blur (at the rendered resolution)
  double noise_sigma = 2.0;    // sensor noise, grey levels (0..255)
  double max_distance_m = 400.0;

  bool Check() const;
};

struct CameraImages {
  cv::Mat image;       // CV_8U grey
  cv::Mat road_mask;   // CV_8U, 255 where the pixel's centre ray meets asphalt or paint
  cv::Mat paint_mask;  // CV_8U, 255 where it meets paint
};

// Renders the view of `camera` posed at T_world_cam (frame cam: x right, y down, z forward) at
// time_s (where the traffic is), with the exposure scaled by exposure_factor (the frame's and
// the camera's auto-exposure: ExposureFactor). Noise is drawn from `noise_key` and the pixel
// index only, so renders are deterministic whatever the threading. Rows are traced in parallel
// (TBB).
CameraImages RenderCamera(const SimScene& scene, const PinholeCamera& camera,
                          const Eigen::Isometry3d& T_world_cam, double time_s,
                          const CameraLookOptions& options, double exposure_factor,
                          std::uint64_t noise_key);

// The auto-exposure factor of frame `frame` for camera `camera` (0 left, 1 right) of the pair.
double ExposureFactor(const CameraLookOptions& options, std::uint64_t seed, int frame, int camera);

}  // namespace roadcalib::sim
