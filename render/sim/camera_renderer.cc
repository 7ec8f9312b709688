#include "render/sim/camera_renderer.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "render/sim/sim_random.h"

namespace roadcalib::sim {

bool CameraLookOptions::Check() const {
  return sun_irradiance >= 0 && ambient >= 0 && exposure > 0 && exposure_variation >= 0 &&
         exposure_variation < 0.5 && vignetting >= 0 && vignetting < 1 && gamma > 0 &&
         blur_sigma_px >= 0 && noise_sigma >= 0 && max_distance_m > 0;
}

namespace {

// Linear radiance seen along one ray (before exposure), and what it met.
struct Sample {
  double radiance = 0.0;
  bool road = false;
  bool paint = false;
};

Sample Shade(const SimScene& scene, double time_s, const Eigen::Vector3d& origin,
             const Eigen::Vector3d& ray, const Eigen::Vector3d& sun,
             const CameraLookOptions& options) {
  Sample sample;
  const auto traced = scene.TraceAt(time_s, origin, ray, 0.05, options.max_distance_m);
  if (!traced) {
    const double up = std::clamp(ray.z(), 0.0, 1.0);
    sample.radiance = options.sky_horizon + (options.sky_top - options.sky_horizon) * up;
    return sample;
  }
  const SurfacePoint& surface = traced->surface;
  sample.road = IsRoad(surface.material);
  sample.paint = IsPaint(surface.material);
  const double albedo = CameraAlbedo(surface);
  const double cos_sun = traced->normal.dot(sun);
  double direct = 0.0;
  if (cos_sun > 0.0) {
    const Eigen::Vector3d lifted = surface.p_world + 0.01 * traced->normal;
    if (!scene.OccludedAt(time_s, lifted, sun, 0.0, 1000.0)) direct = options.sun_irradiance * cos_sun;
  }
  // Ambient sky light, a little less on vertical faces (they see half the sky).
  const double sky_view = 0.5 + 0.5 * std::max(0.0, traced->normal.z());
  sample.radiance = albedo * (options.ambient * sky_view + direct);
  // Haze: distant surfaces fade towards the horizon's grey.
  const double haze = 1.0 - std::exp(-traced->distance_m / 600.0);
  sample.radiance += haze * (options.sky_horizon - sample.radiance);
  return sample;
}

// cos^4 of the angle off the optical axis at pixel (x, y).
double Cos4OffAxis(const PinholeCamera& camera, double x, double y) {
  const double tan2 =
      std::pow((x - camera.cx) / camera.fx, 2) + std::pow((y - camera.cy) / camera.fy, 2);
  return 1.0 / std::pow(1.0 + tan2, 2);
}

// The share of light a lens passes at each pixel: 1 at the principal point, 1 - vignetting in the
// farthest corner, falling as cos^4 of the angle off the axis would, scaled to that corner.
class Vignette {
 public:
  Vignette(const PinholeCamera& camera, double vignetting) : camera_(camera), vignetting_(vignetting) {
    for (const double x : {0.0, static_cast<double>(camera.width)}) {
      for (const double y : {0.0, static_cast<double>(camera.height)}) {
        corner_ = std::min(corner_, Cos4OffAxis(camera, x, y));
      }
    }
  }
  double At(int u, int v) const {
    if (vignetting_ <= 0.0 || corner_ >= 1.0) return 1.0;
    return 1.0 - vignetting_ * (1.0 - Cos4OffAxis(camera_, u, v)) / (1.0 - corner_);
  }

 private:
  const PinholeCamera& camera_;
  double vignetting_;
  double corner_ = 1.0;
};

}  // namespace

double ExposureFactor(const CameraLookOptions& options, std::uint64_t seed, int frame, int camera) {
  const auto f = static_cast<std::uint64_t>(frame);
  const double frame_factor = 1.0 + options.exposure_variation * UniformIn(HashKey(seed, 0xE4, f), -1.0, 1.0);
  const double camera_factor =
      1.0 + 0.1 * options.exposure_variation *
                UniformIn(HashKey(seed, 0xE5, f, static_cast<std::uint64_t>(camera)), -1.0, 1.0);
  return frame_factor * camera_factor;
}

CameraImages RenderCamera(const SimScene& scene, const PinholeCamera& camera,
                          const Eigen::Isometry3d& T_world_cam, double time_s,
                          const CameraLookOptions& options, double exposure_factor,
                          std::uint64_t noise_key) {
  const int width = camera.width;
  const int height = camera.height;
  cv::Mat radiance(height, width, CV_32F);
  CameraImages out;
  out.road_mask = cv::Mat::zeros(height, width, CV_8U);
  out.paint_mask = cv::Mat::zeros(height, width, CV_8U);
  const Eigen::Vector3d origin = T_world_cam.translation();
  const Eigen::Matrix3d R_world_cam = T_world_cam.rotation();
  const Eigen::Vector3d sun = scene.SunDirection();
  tbb::parallel_for(tbb::blocked_range<int>(0, height), [&](const tbb::blocked_range<int>& rows) {
    EnableEmbreeFloatMode();
    for (int v = rows.begin(); v < rows.end(); ++v) {
      auto* out_radiance = radiance.ptr<float>(v);
      auto* road = out.road_mask.ptr<std::uint8_t>(v);
      auto* paint = out.paint_mask.ptr<std::uint8_t>(v);
      for (int u = 0; u < width; ++u) {
        const Eigen::Vector3d ray = R_world_cam * camera.Ray(Eigen::Vector2d(u, v));
        const Sample sample = Shade(scene, time_s, origin, ray, sun, options);
        out_radiance[u] = static_cast<float>(sample.radiance);
        road[u] = sample.road ? 255 : 0;
        paint[u] = sample.paint ? 255 : 0;
      }
    }
  });
  if (options.blur_sigma_px > 0.0) {
    cv::GaussianBlur(radiance, radiance, cv::Size(0, 0), options.blur_sigma_px);
  }
  // Exposure, tone curve, then sensor noise and 8-bit quantisation.
  out.image.create(height, width, CV_8U);
  const Vignette vignette(camera, options.vignetting);
  for (int v = 0; v < height; ++v) {
    const float* in = radiance.ptr<float>(v);
    auto* grey = out.image.ptr<std::uint8_t>(v);
    for (int u = 0; u < width; ++u) {
      const double light = exposure_factor * vignette.At(u, v);
      const double exposed = std::clamp(options.exposure * light * in[u], 0.0, 1.0);
      const double toned = 255.0 * std::pow(exposed, 1.0 / options.gamma);
      const std::uint64_t pixel =
          static_cast<std::uint64_t>(v) * static_cast<std::uint64_t>(width) +
          static_cast<std::uint64_t>(u);
      const double noisy = toned + options.noise_sigma * Gaussian(HashKey(noise_key, pixel));
      grey[u] = static_cast<std::uint8_t>(std::clamp(std::lround(noisy), 0L, 255L));
    }
  }
  return out;
}

}  // namespace roadcalib::sim
