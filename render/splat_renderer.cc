#include "render/splat_renderer.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <memory>
#include <stdexcept>
#include <utility>
#include <vector>

namespace roadcalib {
namespace {

constexpr std::uint64_t kEmpty = std::numeric_limits<std::uint64_t>::max();
constexpr int kBandRows = 16;  // rows of a band of the depth test

// Depth and disc number in one word whose order is (depth, number): positive floats order like
// their bit patterns.
std::uint64_t PackDepthIndex(float depth, std::uint32_t number) {
  std::uint32_t bits = 0;
  std::memcpy(&bits, &depth, sizeof(bits));
  return (static_cast<std::uint64_t>(bits) << 32) | number;
}

// Where the ray (ray_x, ray_y, 1) meets the plane of a disc with camera-frame normal n_cam,
// n . p = n_dot_p and centre depth z, as the ray caster finds it, held within z +- reach so that
// edge-on discs, whose plane runs off to infinity, stay near the disc.
float DiscDepth(const Eigen::Vector3f& n_cam, float n_dot_p, float ray_x, float ray_y, float z,
                float reach) {
  const float n_dot_d = n_cam.x() * ray_x + n_cam.y() * ray_y + n_cam.z();
  const float depth = std::abs(n_dot_d) > 1e-6F ? n_dot_p / n_dot_d : z;
  return std::clamp(depth, z - reach, z + reach);
}

// Two unit vectors spanning the plane orthogonal to n.
void PlaneBasis(const Eigen::Vector3f& n, Eigen::Vector3f* a, Eigen::Vector3f* b) {
  const Eigen::Vector3f helper =
      std::abs(n.x()) < 0.9F ? Eigen::Vector3f::UnitX() : Eigen::Vector3f::UnitY();
  *a = n.cross(helper).normalized();
  *b = n.cross(*a);
}

// One drawn disc on the image: the pixels x with (x - c)^T Q (x - c) <= 1 inside the bounds,
// and the disc's plane in the camera frame for the depth test. Its members have no initial
// values: a render allocates one per drawn disc and fills each (filling them twice took a fifth
// of a half-scale render), a disc out of the depth range with empty bounds only.
struct Footprint {
  Eigen::Vector3f centre;  // camera frame
  Eigen::Vector3f normal;  // camera frame
  float n_dot_base;        // n . x of the surface beneath the disc (its relief taken off)
  // The disc's intensity, read with the rest of its point in drawn_ order: looked up in the map
  // per pixel, in no order, it kept the depth test waiting for memory (a calibration 2 % longer).
  float intensity;
  // How far from the centre's depth a covered pixel's depth may lie (DiscDepth). The footprint's
  // blur reaches pixels whose rays meet the plane off the disc, far off along a grazing ray (a
  // pixel row is 8 cm of road at 10 m), and there the plane's depth is still the surface's. Held
  // within the radius (nearest-centre renders, as measured in the README), a road disc's fringe
  // is drawn at its own centre's depth, nearer than the road behind it, and wins the pixels of
  // the farther discs it overlaps, lengthening a marking at its far end; a blended render would
  // then take the fringe's depth for the surface's and leave out the discs that belong there, so
  // it allows a tenth of the depth.
  float reach;
  float u0, v0;
  Eigen::Matrix2f Q;
  int u_begin, u_end, v_begin, v_end;  // pixel bounds, inclusive; empty unless in view
};

struct ImageFrame {
  float fx, fy, cx, cy;
  const cv::Mat* region;
  // (u - cx) / fx of each column u, the x of its ray at unit depth: computed once per render
  // rather than for every pixel of every disc over it (a division each), to the same bits.
  const std::vector<float>* ray_x;
};

// Calls visit(u, v, q, depth, ray_x, ray_y) for each pixel of the footprint inside the region
// and in rows [row_begin, row_end), q its place in the ellipse (0 centre, 1 rim) and depth where
// its ray meets the surface beneath the disc.
template <typename Visit>
void ForEachCoveredPixel(const Footprint& f, const ImageFrame& frame, Visit&& visit,
                         int row_begin = 0, int row_end = std::numeric_limits<int>::max()) {
  const int v_last = std::min(f.v_end, row_end - 1);
  for (int v = std::max(f.v_begin, row_begin); v <= v_last; ++v) {
    const std::uint8_t* mask_row =
        frame.region->empty() ? nullptr : frame.region->ptr<std::uint8_t>(v);
    const float dv = static_cast<float>(v) - f.v0;
    const float ray_y = (static_cast<float>(v) - frame.cy) / frame.fy;
    for (int u = f.u_begin; u <= f.u_end; ++u) {
      if (mask_row && mask_row[u] == 0) continue;
      const float du = static_cast<float>(u) - f.u0;
      const float q = f.Q(0, 0) * du * du + 2.0F * f.Q(0, 1) * du * dv + f.Q(1, 1) * dv * dv;
      if (q > 1.0F) continue;
      const float ray_x = (*frame.ray_x)[static_cast<std::size_t>(u)];
      visit(u, v, q, DiscDepth(f.normal, f.n_dot_base, ray_x, ray_y, f.centre.z(), f.reach),
            ray_x, ray_y);
    }
  }
}

// The depth test over one band of rows [row_begin, row_end), in a z-buffer of the band's own:
// each pixel goes to the least key (PackDepthIndex) of the discs over it, whatever their order;
// the winner's intensity, depth and map index then fill the view. surface_depth (the band's
// rows), when given, receives the depth of the winner's surface for the blend pass.
void DepthTestBand(const Footprint* footprints, const std::vector<std::uint32_t>& discs,
                   const std::vector<std::uint32_t>& drawn, const ImageFrame& frame,
                   float centre_preference, int row_begin, int row_end,
                   std::vector<float>* surface_depth, RenderedView* view) {
  const int width = view->valid.cols;
  std::vector<std::uint64_t> zbuffer(static_cast<std::size_t>(row_end - row_begin) * width, kEmpty);
  for (const std::uint32_t k : discs) {
    const Eigen::Vector3f& p = footprints[k].centre;
    ForEachCoveredPixel(
        footprints[k], frame,
        [&](int u, int v, float, float depth, float ray_x, float ray_y) {
          const Eigen::Vector3f from_centre(depth * ray_x - p.x(), depth * ray_y - p.y(),
                                            depth - p.z());
          const float key_depth = depth + centre_preference * from_centre.squaredNorm();
          std::uint64_t& cell = zbuffer[static_cast<std::size_t>(v - row_begin) * width + u];
          cell = std::min(cell, PackDepthIndex(key_depth, k));
        },
        row_begin, row_end);
  }
  for (int v = row_begin; v < row_end; ++v) {
    const std::size_t row = static_cast<std::size_t>(v - row_begin) * width;
    float* intensity = view->intensity.ptr<float>(v);
    float* depth = view->depth_m.ptr<float>(v);
    std::uint8_t* valid = view->valid.ptr<std::uint8_t>(v);
    std::int32_t* index = view->point_index.ptr<std::int32_t>(v);
    const float ray_y = (static_cast<float>(v) - frame.cy) / frame.fy;
    for (int u = 0; u < width; ++u) {
      const std::uint64_t key = zbuffer[row + u];
      if (key == kEmpty) continue;
      const std::size_t k = key & 0xffffffffU;
      const Footprint& f = footprints[k];
      intensity[u] = f.intensity;
      // The key's depth carries the centre preference: the winner's own depth at this pixel.
      const float ray_x = (*frame.ray_x)[static_cast<std::size_t>(u)];
      depth[u] = DiscDepth(f.normal, f.normal.dot(f.centre), ray_x, ray_y, f.centre.z(), f.reach);
      if (surface_depth) {
        (*surface_depth)[row + u] =
            DiscDepth(f.normal, f.n_dot_base, ray_x, ray_y, f.centre.z(), f.reach);
      }
      valid[u] = 255;
      index[u] = static_cast<std::int32_t>(drawn[k]);
    }
  }
}

// The blend pass (SplatOptions::blend) over one band of rows [row_begin, row_end): each pixel's
// intensity becomes the mean of the discs of the winner's surface over it, weighted (1 - q)^2 so
// that a disc's share fades to nothing at its rim and the image changes continuously with the
// pose. The sums are kept in fixed point so that they, like the z-buffer, do not depend on the
// order of the discs. surface_depth: the band's rows, the depth of the winner's surface.
void BlendBand(const Footprint* footprints, const std::vector<std::uint32_t>& discs,
               const ImageFrame& frame, float tolerance, int row_begin, int row_end,
               const std::vector<float>& surface_depth, RenderedView* view) {
  constexpr double kOne = 4294967296.0;  // fixed-point unit of a weight: 2^32
  // The winner's own share: where every covering disc has the pixel at its rim, the sums are
  // nearly 0 and their quotient would be rounding; this keeps the winner's intensity there and
  // changes nothing measurable elsewhere.
  constexpr double kWinnerWeight = 1e-3;
  const int width = view->valid.cols;
  std::vector<std::uint64_t> weight(surface_depth.size(), 0);
  std::vector<std::uint64_t> weighted(surface_depth.size(), 0);
  for (const std::uint32_t k : discs) {
    const double intensity = std::max(0.0F, footprints[k].intensity);
    ForEachCoveredPixel(
        footprints[k], frame,
        [&](int u, int v, float q, float depth, float, float) {
          const std::size_t pixel = static_cast<std::size_t>(v - row_begin) * width + u;
          if (view->valid.at<std::uint8_t>(v, u) == 0) return;
          if (std::abs(depth - surface_depth[pixel]) > tolerance) return;
          const double w = (1.0 - q) * (1.0 - q);
          weight[pixel] += static_cast<std::uint64_t>(std::llround(w * kOne));
          weighted[pixel] += static_cast<std::uint64_t>(std::llround(w * intensity * kOne));
        },
        row_begin, row_end);
  }
  for (int v = row_begin; v < row_end; ++v) {
    float* intensity = view->intensity.ptr<float>(v);
    for (int u = 0; u < width; ++u) {
      const std::size_t pixel = static_cast<std::size_t>(v - row_begin) * width + u;
      const double w = static_cast<double>(weight[pixel]);
      const double wi = static_cast<double>(weighted[pixel]);
      intensity[u] = static_cast<float>((wi / kOne + kWinnerWeight * intensity[u]) /
                                        (w / kOne + kWinnerWeight));
    }
  }
}

}  // namespace

SplatRenderer::SplatRenderer(const PointMap& map, SplatOptions options)
    : map_(&map), options_(options) {
  if (!options_.Check()) throw std::invalid_argument("SplatRenderer: invalid options");
  std::vector<std::uint32_t> all(map.size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = static_cast<std::uint32_t>(i);
  SetDrawn(std::move(all));
}

SplatRenderer::SplatRenderer(const PointMap& map, SplatOptions options, VisibleSet visible)
    : map_(&map), options_(options) {
  if (!options_.Check()) throw std::invalid_argument("SplatRenderer: invalid options");
  SetVisiblePoints(std::move(visible));
}

void SplatRenderer::SetVisiblePoints(VisibleSet visible) {
  sampling_scale_ = visible.sampling_scale;
  SetDrawn(std::move(visible.points));
}

void SplatRenderer::SetDrawn(std::vector<std::uint32_t> indices) {
  drawn_ = std::move(indices);
  axis_a_.resize(drawn_.size());
  axis_b_.resize(drawn_.size());
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, drawn_.size(), 8192),
                    [&](const tbb::blocked_range<std::size_t>& range) {
    for (std::size_t k = range.begin(); k < range.end(); ++k) {
      const std::uint32_t i = drawn_[k];
      PlaneBasis(map_->normals_world[i], &axis_a_[k], &axis_b_[k]);
      axis_a_[k] *= map_->radius_m[i];
      axis_b_[k] *= map_->radius_m[i];
    }
  });
}

RenderedView SplatRenderer::Render(const PinholeCamera& camera, const Eigen::Isometry3d& T_cam_world,
                                   const RenderOptions& options) const {
  if (!options.Check()) throw std::invalid_argument("SplatRenderer::Render: invalid options");
  const PinholeCamera scaled = camera.Scaled(options.scale);
  const int width = scaled.width;
  const int height = scaled.height;
  const cv::Mat region = ScaledRegion(options, scaled);

  const Eigen::Matrix3f R = T_cam_world.rotation().cast<float>();
  const Eigen::Vector3f t = T_cam_world.translation().cast<float>();
  const float fx = static_cast<float>(scaled.fx);
  const float cx = static_cast<float>(scaled.cx);
  std::vector<float> column_ray_x(static_cast<std::size_t>(width));
  for (int u = 0; u < width; ++u) {
    column_ray_x[static_cast<std::size_t>(u)] = (static_cast<float>(u) - cx) / fx;
  }
  const ImageFrame frame{
      fx, static_cast<float>(scaled.fy), cx, static_cast<float>(scaled.cy), &region, &column_ray_x};
  const float min_depth = static_cast<float>(options.min_depth_m);
  const float max_depth = static_cast<float>(options.max_depth_m);
  const float max_half = static_cast<float>(options_.max_half_extent_px * options.scale);
  const float centre_preference = static_cast<float>(options_.centre_preference_per_m);
  double blur = options_.blur_px;
  if (sampling_scale_ > 0.0) {
    blur = std::max(blur, options_.gap_fill * options.scale / sampling_scale_);
  }
  const float blur2 = static_cast<float>(blur * blur);
  const PointMap& map = *map_;
  const std::size_t count = drawn_.size();
  // Each drawn disc's footprint, for the depth test, the resolve and the blend pass; the
  // z-buffer keys carry the disc's position k in drawn_ (ascending map indices, so ties still go
  // to the lower map index).
  const std::unique_ptr<Footprint[]> footprints(new Footprint[count]);

  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, count, 4096),
                    [&](const tbb::blocked_range<std::size_t>& range) {
    for (std::size_t k = range.begin(); k < range.end(); ++k) {
      const std::uint32_t index = drawn_[k];
      const Eigen::Vector3f p = R * map.points_world[index] + t;
      const float z = p.z();
      Footprint& f = footprints[k];
      if (!(z >= min_depth && z <= max_depth)) {
        f.u_begin = 0;
        f.u_end = -1;
        continue;
      }
      f.centre = p;
      const float inv_z = 1.0F / z;
      f.u0 = frame.fx * p.x() * inv_z + frame.cx;
      f.v0 = frame.fy * p.y() * inv_z + frame.cy;
      // Rows of the projection's Jacobian at p, and the disc's axes in the camera frame:
      // the disc {p + r (cos t a + sin t b)} projects to the ellipse M [cos t, sin t]^T.
      const Eigen::Vector3f Ju(frame.fx * inv_z, 0.0F, -frame.fx * p.x() * inv_z * inv_z);
      const Eigen::Vector3f Jv(0.0F, frame.fy * inv_z, -frame.fy * p.y() * inv_z * inv_z);
      f.normal = R * map.normals_world[index];
      const Eigen::Vector3f a = R * axis_a_[k];  // disc axes scaled by the radius
      const Eigen::Vector3f b = R * axis_b_[k];
      const float radius = map.radius_m[index];
      f.reach = options_.blend ? std::max(radius, 0.1F * z) : radius;
      Eigen::Matrix2f M;
      M << Ju.dot(a), Ju.dot(b), Jv.dot(a), Jv.dot(b);
      // Pixels x with (x - c)^T S^-1 (x - c) <= 1, S = M M^T + blur^2 I.
      Eigen::Matrix2f S = M * M.transpose();
      S(0, 0) += blur2;
      S(1, 1) += blur2;
      const float half_u = std::min(std::sqrt(S(0, 0)), max_half);
      const float half_v = std::min(std::sqrt(S(1, 1)), max_half);
      f.Q = S.inverse();
      f.u_begin = std::max(0, static_cast<int>(std::ceil(f.u0 - half_u)));
      f.u_end = std::min(width - 1, static_cast<int>(std::floor(f.u0 + half_u)));
      f.v_begin = std::max(0, static_cast<int>(std::ceil(f.v0 - half_v)));
      f.v_end = std::min(height - 1, static_cast<int>(std::floor(f.v0 + half_v)));
      // Each pixel's depth test uses the depth where its ray meets the disc's plane, as the ray
      // caster does (d = ((u - cx) / fx, (v - cy) / fy, 1), depth = (n . p) / (n . d)), plus the
      // centre preference. A disc with relief is tested on the surface beneath it
      // (n . x = n . p - relief): a marking a millimetre proud is 5-10 mm nearer along a
      // grazing ray, ten times the centre preference across a disc, and would otherwise take
      // the pixels of every asphalt disc it overlaps, widening the paint by a disc radius.
      const float n_dot_p = f.normal.dot(p);
      f.n_dot_base = map.relief_m.empty() ? n_dot_p : n_dot_p - map.relief_m[index];
      f.intensity = map.intensity[index];
    }
  });

  // The depth test by bands of rows, each band's z-buffer held by one task: a key is the
  // minimum over the discs, whatever their order, so the render is that of any other schedule,
  // and no pixel needs an atomic update (with them a render took a third longer). The discs of each
  // band are listed in drawn_ order first.
  const int bands = (height + kBandRows - 1) / kBandRows;
  std::vector<std::vector<std::uint32_t>> band_discs(static_cast<std::size_t>(bands));
  for (std::size_t k = 0; k < count; ++k) {
    const Footprint& f = footprints[k];
    if (f.u_begin > f.u_end || f.v_begin > f.v_end) continue;
    for (int band = f.v_begin / kBandRows; band <= f.v_end / kBandRows; ++band) {
      band_discs[static_cast<std::size_t>(band)].push_back(static_cast<std::uint32_t>(k));
    }
  }
  RenderedView view = MakeEmptyView(width, height);
  tbb::parallel_for(0, bands, [&](int band) {
    const int row_begin = band * kBandRows;
    const int row_end = std::min(height, row_begin + kBandRows);
    const std::vector<std::uint32_t>& discs = band_discs[static_cast<std::size_t>(band)];
    std::vector<float> surface_depth(
        options_.blend ? static_cast<std::size_t>(row_end - row_begin) * width : 0);
    DepthTestBand(footprints.get(), discs, drawn_, frame, centre_preference, row_begin, row_end,
                  options_.blend ? &surface_depth : nullptr, &view);
    if (options_.blend) {
      BlendBand(footprints.get(), discs, frame,
                static_cast<float>(options_.blend_surface_tolerance_m), row_begin, row_end,
                surface_depth, &view);
    }
  });
  return view;
}

}  // namespace roadcalib
