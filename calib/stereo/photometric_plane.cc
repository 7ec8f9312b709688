#include "calib/stereo/photometric_plane.h"

#include <Eigen/Dense>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <stdexcept>
#include <vector>

namespace roadcalib {

bool PhotometricPlaneOptions::Check() const {
  return min_depth_m > 0.0 && max_depth_m > min_depth_m && step_px >= 1 && window_px >= 3 &&
         window_px % 2 == 1 && min_gradient >= 0.0 && huber > 0.0 && iterations >= 1 &&
         min_pixels >= 3 && max_height_change_m > 0.0;
}

namespace {

// Coordinates of the pixel grid are centred on the principal point and divided by this, so
// that the three coefficients have comparable scales in the normal equations.
constexpr double kPixelScale = 100.0;

// The image less its local mean, over its local spread (plus two grey levels, so that flat
// asphalt's noise is not blown up): insensitive to the two cameras' gain and offset.
cv::Mat LocallyNormalised(const cv::Mat& grey, int window_px, double blur_sigma) {
  cv::Mat value;
  grey.convertTo(value, CV_32F);
  if (blur_sigma > 0.0) cv::GaussianBlur(value, value, cv::Size(), blur_sigma);
  const cv::Size window(window_px, window_px);
  cv::Mat mean, mean_sq;
  cv::boxFilter(value, mean, CV_32F, window);
  cv::boxFilter(value.mul(value), mean_sq, CV_32F, window);
  cv::Mat spread;
  cv::sqrt(cv::max(mean_sq - mean.mul(mean), 0.0), spread);
  cv::Mat normalised = (value - mean) / (spread + 2.0);
  return normalised;
}

float Bilinear(const cv::Mat& image, double u, double v) {
  const int u0 = static_cast<int>(std::floor(u));
  const int v0 = static_cast<int>(std::floor(v));
  const float a = static_cast<float>(u - u0);
  const float b = static_cast<float>(v - v0);
  const float* r0 = image.ptr<float>(v0);
  const float* r1 = image.ptr<float>(v0 + 1);
  return (1 - b) * ((1 - a) * r0[u0] + a * r0[u0 + 1]) + b * ((1 - a) * r1[u0] + a * r1[u0 + 1]);
}

struct Sample {
  int u, v;
  double x, y;  // centred, scaled pixel coordinates
};

// The plane n . p + h = 0 (frame `cam`) as the disparity coefficients (alpha, beta, gamma) of
// d = alpha x + beta y + gamma over the scaled, centred pixel coordinates, and back.
Eigen::Vector3d DisparityCoefficients(const RoadPlane& plane, const StereoRig& rig) {
  const PinholeCamera& c = rig.camera;
  const double fb_over_h = c.fx * rig.BaselineM() / plane.distance_m;
  return {-fb_over_h * plane.normal.x() / c.fx * kPixelScale,
          -fb_over_h * plane.normal.y() / c.fy * kPixelScale, -fb_over_h * plane.normal.z()};
}

RoadPlane PlaneFromCoefficients(const Eigen::Vector3d& theta, const StereoRig& rig,
                                RoadPlane plane) {
  const PinholeCamera& c = rig.camera;
  const Eigen::Vector3d n(theta(0) * c.fx / kPixelScale, theta(1) * c.fy / kPixelScale, theta(2));
  plane.normal = -n / n.norm();
  plane.distance_m = c.fx * rig.BaselineM() / n.norm();
  return plane;
}

class PlaneWarp {
 public:
  PlaneWarp(const cv::Mat& image, const cv::Mat& partner, const cv::Mat& road_mask,
            const StereoRig& rig, const PhotometricPlaneOptions& options, double blur_sigma)
      : rig_(rig), options_(options), sign_(rig.PartnerIsRight() ? 1.0 : -1.0) {
    reference_ = LocallyNormalised(image, options.window_px, blur_sigma);
    partner_ = LocallyNormalised(partner, options.window_px, blur_sigma);
    cv::Sobel(partner_, partner_du_, CV_32F, 1, 0, 3, 1.0 / 8.0);
    cv::Mat reference_du;
    cv::Sobel(reference_, reference_du, CV_32F, 1, 0, 3, 1.0 / 8.0);
    const PinholeCamera& c = rig.camera;
    const int border = options.window_px;
    for (int v = border; v < image.rows - border; v += options.step_px) {
      const std::uint8_t* mask = road_mask.ptr<std::uint8_t>(v);
      const float* du = reference_du.ptr<float>(v);
      for (int u = border; u < image.cols - border; u += options.step_px) {
        if (!mask[u] || std::abs(du[u]) < options.min_gradient) continue;
        samples_.push_back({u, v, (u - c.cx) / kPixelScale, (v - c.cy) / kPixelScale});
      }
    }
  }

  // One Gauss-Newton step's normal equations at theta; returns the pixels used.
  int Accumulate(const Eigen::Vector3d& theta, Eigen::Matrix3d* H, Eigen::Vector3d* g,
                 double* sum_sq) const {
    H->setZero();
    g->setZero();
    *sum_sq = 0.0;
    const double min_d = rig_.DisparityFromDepth(options_.max_depth_m);
    const double max_d = rig_.DisparityFromDepth(options_.min_depth_m);
    int used = 0;
    for (const Sample& s : samples_) {
      const double d = theta(0) * s.x + theta(1) * s.y + theta(2);
      if (d < min_d || d > max_d) continue;
      const double u_partner = s.u - sign_ * d;
      if (u_partner < 1.0 || u_partner > partner_.cols - 2.0) continue;
      const double r = reference_.at<float>(s.v, s.u) - Bilinear(partner_, u_partner, s.v);
      const double dr_dd = sign_ * Bilinear(partner_du_, u_partner, s.v);
      const Eigen::Vector3d J = dr_dd * Eigen::Vector3d(s.x, s.y, 1.0);
      const double w = std::abs(r) <= options_.huber ? 1.0 : options_.huber / std::abs(r);
      *H += w * J * J.transpose();
      *g += w * J * r;
      *sum_sq += r * r;
      ++used;
    }
    return used;
  }

 private:
  const StereoRig& rig_;
  const PhotometricPlaneOptions& options_;
  double sign_;  // the partner's pixel is at u - sign * d
  cv::Mat reference_, partner_, partner_du_;
  std::vector<Sample> samples_;
};

}  // namespace

PhotometricPlaneResult RefineRoadPlanePhotometric(const cv::Mat& image, const cv::Mat& partner,
                                                  const cv::Mat& road_mask, const StereoRig& rig,
                                                  const RoadPlane& plane,
                                                  const PhotometricPlaneOptions& options) {
  if (!options.Check()) {
    throw std::invalid_argument("RefineRoadPlanePhotometric: invalid PhotometricPlaneOptions");
  }
  if (image.type() != CV_8UC1 || partner.type() != CV_8UC1 || road_mask.type() != CV_8UC1 ||
      image.size() != partner.size() || image.size() != road_mask.size()) {
    throw std::invalid_argument(
        "RefineRoadPlanePhotometric: needs two 8-bit grey images and an 8-bit mask of one size");
  }
  PhotometricPlaneResult result;
  result.plane = plane;
  if (!plane.found) {
    result.message = "no plane to refine";
    return result;
  }
  Eigen::Vector3d theta = DisparityCoefficients(plane, rig);
  // Coarse (blurred, for a wide basin) then fine.
  for (const double blur_sigma : {1.5, 0.7}) {
    const PlaneWarp warp(image, partner, road_mask, rig, options, blur_sigma);
    for (int iteration = 0; iteration < options.iterations; ++iteration) {
      Eigen::Matrix3d H;
      Eigen::Vector3d g;
      double sum_sq = 0.0;
      const int used = warp.Accumulate(theta, &H, &g, &sum_sq);
      if (used < options.min_pixels) {
        result.message = "too few textured road pixels (" + std::to_string(used) + ")";
        result.plane = plane;
        return result;
      }
      if (iteration == 0 && blur_sigma > 1.0) result.rms_residual_before = std::sqrt(sum_sq / used);
      result.pixels = used;
      result.rms_residual = std::sqrt(sum_sq / used);
      const Eigen::Vector3d step = H.ldlt().solve(-g);
      if (!step.allFinite()) break;
      theta += step;
      if (step.cwiseAbs().maxCoeff() < 1e-4) break;
    }
  }
  const RoadPlane refined = PlaneFromCoefficients(theta, rig, plane);
  if (!std::isfinite(refined.distance_m) ||
      std::abs(refined.distance_m - plane.distance_m) > options.max_height_change_m) {
    result.message = "the refinement moved the camera's height too far; the plane is kept";
    return result;
  }
  result.refined = true;
  result.plane = refined;
  return result;
}

}  // namespace roadcalib
