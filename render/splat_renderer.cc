#include "render/splat_renderer.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <Eigen/Dense>
#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>
#include <limits>
#include <memory>
#include <stdexcept>
#include <vector>

namespace roadcalib {
namespace {

constexpr std::uint64_t kEmpty = std::numeric_limits<std::uint64_t>::max();

// Depth and disc number in one word whose order is (depth, number): positive floats order like
// their bit patterns.
std::uint64_t PackDepthIndex(float depth, std::uint32_t number) {
  std::uint32_t bits = 0;
  std::memcpy(&bits, &depth, sizeof(bits));
  return (static_cast<std::uint64_t>(bits) << 32) | number;
}

void AtomicMin(std::atomic<std::uint64_t>& cell, std::uint64_t key) {
  std::uint64_t current = cell.load(std::memory_order_relaxed);
  while (key < current && !cell.compare_exchange_weak(current, key, std::memory_order_relaxed)) {
  }
}

// Where the ray (ray_x, ray_y, 1) meets the plane of a disc with camera-frame normal n_cam,
// n . p = n_dot_p, centre depth z and radius r, as the ray caster finds it; edge-on discs stay
// on the disc (within z +- r).
float DiscDepth(const Eigen::Vector3f& n_cam, float n_dot_p, float ray_x, float ray_y, float z,
                float r) {
  const float n_dot_d = n_cam.x() * ray_x + n_cam.y() * ray_y + n_cam.z();
  const float depth = std::abs(n_dot_d) > 1e-6F ? n_dot_p / n_dot_d : z;
  return std::clamp(depth, z - r, z + r);
}

// Two unit vectors spanning the plane orthogonal to n.
void PlaneBasis(const Eigen::Vector3f& n, Eigen::Vector3f* a, Eigen::Vector3f* b) {
  const Eigen::Vector3f helper =
      std::abs(n.x()) < 0.9F ? Eigen::Vector3f::UnitX() : Eigen::Vector3f::UnitY();
  *a = n.cross(helper).normalized();
  *b = n.cross(*a);
}

}  // namespace

SplatRenderer::SplatRenderer(const PointMap& map, SplatOptions options)
    : map_(&map), options_(options) {
  if (!options_.Check()) throw std::invalid_argument("SplatRenderer: invalid options");
  std::vector<std::uint32_t> all(map.size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = static_cast<std::uint32_t>(i);
  SetDrawn(std::move(all));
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
  const std::size_t pixels = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  std::unique_ptr<std::atomic<std::uint64_t>[]> zbuffer(new std::atomic<std::uint64_t>[pixels]);
  for (std::size_t i = 0; i < pixels; ++i) zbuffer[i].store(kEmpty, std::memory_order_relaxed);

  const Eigen::Matrix3f R = T_cam_world.rotation().cast<float>();
  const Eigen::Vector3f t = T_cam_world.translation().cast<float>();
  const float fx = static_cast<float>(scaled.fx), fy = static_cast<float>(scaled.fy);
  const float cx = static_cast<float>(scaled.cx), cy = static_cast<float>(scaled.cy);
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
  // Each drawn disc's centre and normal in the camera frame, kept for the resolve pass; the
  // z-buffer keys carry the disc's position k in drawn_ (ascending map indices, so ties still go
  // to the lower map index).
  std::vector<Eigen::Vector3f> centres_cam(count), normals_cam(count);

  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, count, 4096),
                    [&](const tbb::blocked_range<std::size_t>& range) {
    for (std::size_t k = range.begin(); k < range.end(); ++k) {
      const std::uint32_t index = drawn_[k];
      const Eigen::Vector3f p = R * map.points_world[index] + t;
      const float z = p.z();
      if (!(z >= min_depth && z <= max_depth)) continue;
      centres_cam[k] = p;
      const float inv_z = 1.0F / z;
      const float u0 = fx * p.x() * inv_z + cx;
      const float v0 = fy * p.y() * inv_z + cy;
      // Rows of the projection's Jacobian at p, and the disc's axes in the camera frame:
      // the disc {p + r (cos t a + sin t b)} projects to the ellipse M [cos t, sin t]^T.
      const Eigen::Vector3f Ju(fx * inv_z, 0.0F, -fx * p.x() * inv_z * inv_z);
      const Eigen::Vector3f Jv(0.0F, fy * inv_z, -fy * p.y() * inv_z * inv_z);
      const Eigen::Vector3f n_cam = R * map.normals_world[index];
      normals_cam[k] = n_cam;
      const Eigen::Vector3f a = R * axis_a_[k];  // disc axes scaled by the radius
      const Eigen::Vector3f b = R * axis_b_[k];
      const float r = map.radius_m[index];
      Eigen::Matrix2f M;
      M << Ju.dot(a), Ju.dot(b), Jv.dot(a), Jv.dot(b);
      // Pixels x with (x - c)^T S^-1 (x - c) <= 1, S = M M^T + blur^2 I.
      Eigen::Matrix2f S = M * M.transpose();
      S(0, 0) += blur2;
      S(1, 1) += blur2;
      const float half_u = std::min(std::sqrt(S(0, 0)), max_half);
      const float half_v = std::min(std::sqrt(S(1, 1)), max_half);
      const Eigen::Matrix2f Q = S.inverse();
      const int u_begin = std::max(0, static_cast<int>(std::ceil(u0 - half_u)));
      const int u_end = std::min(width - 1, static_cast<int>(std::floor(u0 + half_u)));
      const int v_begin = std::max(0, static_cast<int>(std::ceil(v0 - half_v)));
      const int v_end = std::min(height - 1, static_cast<int>(std::floor(v0 + half_v)));
      if (u_begin > u_end || v_begin > v_end) continue;
      // Each pixel's depth test uses the depth where its ray meets the disc's plane, as the ray
      // caster does (d = ((u - cx) / fx, (v - cy) / fy, 1), depth = (n . p) / (n . d)), plus the
      // centre preference. A disc with relief is tested on the surface beneath it
      // (n . x = n . p - relief): a marking a millimetre proud is 5-10 mm nearer along a
      // grazing ray, ten times the centre preference across a disc, and would otherwise take
      // the pixels of every asphalt disc it overlaps, widening the paint by a disc radius.
      const float n_dot_p = n_cam.dot(p);
      const float n_dot_base = map.relief_m.empty() ? n_dot_p : n_dot_p - map.relief_m[index];
      for (int v = v_begin; v <= v_end; ++v) {
        const std::uint8_t* mask_row = region.empty() ? nullptr : region.ptr<std::uint8_t>(v);
        const float dv = static_cast<float>(v) - v0;
        const float ray_y = (static_cast<float>(v) - cy) / fy;
        for (int u = u_begin; u <= u_end; ++u) {
          if (mask_row && mask_row[u] == 0) continue;
          const float du = static_cast<float>(u) - u0;
          if (Q(0, 0) * du * du + 2.0F * Q(0, 1) * du * dv + Q(1, 1) * dv * dv > 1.0F) continue;
          const float ray_x = (static_cast<float>(u) - cx) / fx;
          const float depth = DiscDepth(n_cam, n_dot_base, ray_x, ray_y, z, r);
          const Eigen::Vector3f from_centre(depth * ray_x - p.x(), depth * ray_y - p.y(),
                                            depth - p.z());
          const float key_depth = depth + centre_preference * from_centre.squaredNorm();
          AtomicMin(zbuffer[static_cast<std::size_t>(v) * width + u],
                    PackDepthIndex(key_depth, static_cast<std::uint32_t>(k)));
        }
      }
    }
  });

  RenderedView view = MakeEmptyView(width, height);
  tbb::parallel_for(tbb::blocked_range<int>(0, height), [&](const tbb::blocked_range<int>& rows) {
    for (int v = rows.begin(); v < rows.end(); ++v) {
      float* intensity = view.intensity.ptr<float>(v);
      float* depth = view.depth_m.ptr<float>(v);
      std::uint8_t* valid = view.valid.ptr<std::uint8_t>(v);
      std::int32_t* index = view.point_index.ptr<std::int32_t>(v);
      for (int u = 0; u < width; ++u) {
        const std::uint64_t key =
            zbuffer[static_cast<std::size_t>(v) * width + u].load(std::memory_order_relaxed);
        if (key == kEmpty) continue;
        const std::size_t k = key & 0xffffffffU;
        const std::uint32_t point = drawn_[k];
        intensity[u] = map.intensity[point];
        // The key's depth carries the centre preference: the winner's own depth at this pixel.
        const Eigen::Vector3f& p = centres_cam[k];
        const Eigen::Vector3f& n_cam = normals_cam[k];
        depth[u] = DiscDepth(n_cam, n_cam.dot(p), (static_cast<float>(u) - cx) / fx,
                             (static_cast<float>(v) - cy) / fy, p.z(), map.radius_m[point]);
        valid[u] = 255;
        index[u] = static_cast<std::int32_t>(point);
      }
    }
  });
  return view;
}

}  // namespace roadcalib
