#include "render/disc_raycaster.h"

#include <embree3/rtcore.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <stdexcept>

#include "render/embree/ray_query.h"

namespace roadcalib {
namespace {

// Rays per Embree packet: eight neighbouring pixels of a row, whose rays take nearly the same
// path through the BVH, so that Embree traverses it once for all eight (the visibility refresh
// took 12 % less than with one ray at a time, and finds the same discs).
constexpr int kPacket = 8;

}  // namespace

struct DiscRaycaster::Impl {
  const EmbreeDevice* device = nullptr;
  const PointMap* map = nullptr;
  RTCScene scene = nullptr;
  ~Impl() {
    if (scene) rtcReleaseScene(scene);
  }
};

DiscRaycaster::DiscRaycaster(const EmbreeDevice& device, const PointMap& map)
    : impl_(std::make_unique<Impl>()) {
  if (const std::string problem = map.Problem(); !problem.empty()) {
    throw std::invalid_argument("DiscRaycaster: " + problem);
  }
  impl_->device = &device;
  impl_->map = &map;
  auto rtc_device = static_cast<RTCDevice>(device.handle());
  impl_->scene = rtcNewScene(rtc_device);
  rtcSetSceneBuildQuality(impl_->scene, RTC_BUILD_QUALITY_MEDIUM);
  if (!map.empty()) {
    RTCGeometry geometry = rtcNewGeometry(rtc_device, RTC_GEOMETRY_TYPE_ORIENTED_DISC_POINT);
    auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(
        geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT4, 4 * sizeof(float), map.size()));
    auto* normals = static_cast<float*>(rtcSetNewGeometryBuffer(
        geometry, RTC_BUFFER_TYPE_NORMAL, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), map.size()));
    device.ThrowIfError("allocating the disc buffers of " + std::to_string(map.size()) + " points");
    for (std::size_t i = 0; i < map.size(); ++i) {
      const Eigen::Vector3f& p = map.points_world[i];
      const Eigen::Vector3f& n = map.normals_world[i];
      vertices[4 * i + 0] = p.x();
      vertices[4 * i + 1] = p.y();
      vertices[4 * i + 2] = p.z();
      vertices[4 * i + 3] = map.radius_m[i];
      normals[3 * i + 0] = n.x();
      normals[3 * i + 1] = n.y();
      normals[3 * i + 2] = n.z();
    }
    rtcCommitGeometry(geometry);
    rtcAttachGeometry(impl_->scene, geometry);
    rtcReleaseGeometry(geometry);
  }
  rtcCommitScene(impl_->scene);
  device.ThrowIfError("building the BVH of the map");
}

DiscRaycaster::~DiscRaycaster() = default;

RenderedView DiscRaycaster::Render(const PinholeCamera& camera, const Eigen::Isometry3d& T_cam_world,
                                   const RenderOptions& options) const {
  if (!options.Check()) throw std::invalid_argument("DiscRaycaster::Render: invalid options");
  const PinholeCamera scaled = camera.Scaled(options.scale);
  RenderedView view = MakeEmptyView(scaled.width, scaled.height);
  const cv::Mat region = ScaledRegion(options, scaled);
  const Eigen::Isometry3d T_world_cam = T_cam_world.inverse();
  const Eigen::Matrix3f R_world_cam = T_world_cam.rotation().cast<float>();
  const Eigen::Vector3f origin = T_world_cam.translation().cast<float>();
  const PointMap& map = *impl_->map;
  RTCScene scene = impl_->scene;

  const float t_near = static_cast<float>(options.min_depth_m);
  const float t_far = static_cast<float>(options.max_depth_m);
  tbb::parallel_for(tbb::blocked_range<int>(0, scaled.height), [&](const tbb::blocked_range<int>& rows) {
    EnableEmbreeFloatMode();
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
    RTCRayHit8 packet;
    alignas(32) int lane_valid[kPacket];
    for (int v = rows.begin(); v < rows.end(); ++v) {
      const std::uint8_t* mask_row = region.empty() ? nullptr : region.ptr<std::uint8_t>(v);
      float* intensity = view.intensity.ptr<float>(v);
      float* depth = view.depth_m.ptr<float>(v);
      std::uint8_t* valid = view.valid.ptr<std::uint8_t>(v);
      std::int32_t* index = view.point_index.ptr<std::int32_t>(v);
      for (int u_first = 0; u_first < scaled.width; u_first += kPacket) {
        bool any = false;
        for (int lane = 0; lane < kPacket; ++lane) {
          const int u = u_first + lane;
          lane_valid[lane] = u < scaled.width && !(mask_row && mask_row[u] == 0) ? -1 : 0;
          if (lane_valid[lane] == 0) continue;
          any = true;
          // Direction with unit z in the camera, so the hit distance t is the depth z.
          const Eigen::Vector3f d_cam(static_cast<float>((u - scaled.cx) / scaled.fx),
                                      static_cast<float>((v - scaled.cy) / scaled.fy), 1.0F);
          const Eigen::Vector3f d_world = R_world_cam * d_cam;
          SetRayInPacket(origin, d_world, t_near, t_far, lane, &packet);
        }
        if (!any) continue;
        rtcIntersect8(lane_valid, scene, &context, &packet);
        for (int lane = 0; lane < kPacket; ++lane) {
          if (lane_valid[lane] == 0 || packet.hit.geomID[lane] == RTC_INVALID_GEOMETRY_ID) continue;
          const int u = u_first + lane;
          const unsigned prim = packet.hit.primID[lane];
          intensity[u] = map.intensity[prim];
          depth[u] = packet.ray.tfar[lane];
          valid[u] = 255;
          index[u] = static_cast<std::int32_t>(prim);
        }
      }
    }
  });
  return view;
}

}  // namespace roadcalib
