#include "render/sim/triangle_scene.h"

#include <embree3/rtcore.h>

#include <cstring>

#include "render/embree/ray_query.h"

namespace roadcalib::sim {

struct TriangleScene::Impl {
  RTCScene scene = nullptr;
  std::vector<Eigen::Vector2f> uv;
  std::vector<std::array<std::uint32_t, 3>> triangles;
};

TriangleScene::TriangleScene(const EmbreeDevice& device, const SceneMesh& mesh)
    : impl_(std::make_unique<Impl>()) {
  auto rtc_device = static_cast<RTCDevice>(device.handle());
  impl_->scene = rtcNewScene(rtc_device);
  rtcSetSceneBuildQuality(impl_->scene, RTC_BUILD_QUALITY_HIGH);
  RTCGeometry geometry = rtcNewGeometry(rtc_device, RTC_GEOMETRY_TYPE_TRIANGLE);
  auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0,
                                                               RTC_FORMAT_FLOAT3, 3 * sizeof(float),
                                                               mesh.vertices.size()));
  auto* indices = static_cast<unsigned*>(
      rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                              3 * sizeof(unsigned), mesh.triangles.size()));
  if (vertices && indices) {
    for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
      std::memcpy(vertices + 3 * i, mesh.vertices[i].data(), 3 * sizeof(float));
    }
    for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
      for (int k = 0; k < 3; ++k)
        indices[3 * i + static_cast<std::size_t>(k)] =
            mesh.triangles[i][static_cast<std::size_t>(k)];
    }
  }
  rtcCommitGeometry(geometry);
  rtcAttachGeometry(impl_->scene, geometry);
  rtcReleaseGeometry(geometry);
  rtcCommitScene(impl_->scene);
  impl_->uv = mesh.uv;
  impl_->triangles = mesh.triangles;
  device.ThrowIfError("building the simulator's triangle scene");
}

TriangleScene::~TriangleScene() {
  if (impl_ && impl_->scene) rtcReleaseScene(impl_->scene);
}

RayHit TriangleScene::Intersect(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                                double t_near, double t_far) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRayHit query = MakeRayQuery(origin, direction, static_cast<float>(t_near),
                                 static_cast<float>(t_far));
  rtcIntersect1(impl_->scene, &context, &query);
  RayHit hit;
  if (query.hit.geomID == RTC_INVALID_GEOMETRY_ID) return hit;
  hit.hit = true;
  hit.distance_m = query.ray.tfar;
  hit.triangle = query.hit.primID;
  Eigen::Vector3d normal(query.hit.Ng_x, query.hit.Ng_y, query.hit.Ng_z);
  normal.normalize();
  if (normal.dot(direction) > 0.0) normal = -normal;
  hit.normal = normal;
  const auto& t = impl_->triangles[hit.triangle];
  const float u = query.hit.u;
  const float v = query.hit.v;
  hit.uv =
      ((1.0f - u - v) * impl_->uv[t[0]] + u * impl_->uv[t[1]] + v * impl_->uv[t[2]]).cast<double>();
  return hit;
}

bool TriangleScene::Occluded(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                             double t_near, double t_far) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRay ray = MakeRayQuery(origin, direction, static_cast<float>(t_near),
                            static_cast<float>(t_far)).ray;
  rtcOccluded1(impl_->scene, &context, &ray);
  return ray.tfar < 0.0f;  // Embree sets tfar to -inf when something is hit
}

}  // namespace roadcalib::sim
