#include "render/sim/sim_scene.h"

#include <cmath>

#include "render/sim/scene_builder.h"

namespace roadcalib::sim {
namespace {

// Object ids of the cars in traffic, far above those of the mesh's objects.
constexpr std::uint32_t kFirstCarObject = 1u << 24;

}  // namespace

SimScene::SimScene(SceneDescription description)
    : description_(std::move(description)),
      centerline_(description_.road.centerline),
      traffic_(description_.traffic, centerline_),
      mesh_(BuildSceneMesh(description_, centerline_)),
      scene_(std::make_unique<TriangleScene>(device_, mesh_)) {}

std::optional<TracedSurface> SimScene::Trace(const Eigen::Vector3d& origin_world,
                                             const Eigen::Vector3d& direction_world, double t_near,
                                             double t_far) const {
  const RayHit hit = scene_->Intersect(origin_world, direction_world, t_near, t_far);
  if (!hit.hit) return std::nullopt;
  TracedSurface traced;
  traced.distance_m = hit.distance_m;
  traced.normal = hit.normal;
  traced.surface.material = mesh_.material[hit.triangle];
  traced.surface.object = mesh_.object[hit.triangle];
  traced.surface.uv = hit.uv;
  traced.surface.p_world = origin_world + hit.distance_m * direction_world;
  return traced;
}

std::optional<TracedSurface> SimScene::TraceAt(double time_s, const Eigen::Vector3d& origin_world,
                                               const Eigen::Vector3d& direction_world,
                                               double t_near, double t_far) const {
  std::optional<TracedSurface> traced = Trace(origin_world, direction_world, t_near, t_far);
  if (traffic_.empty()) return traced;
  const double far = traced ? traced->distance_m : t_far;
  const auto car = traffic_.Trace(origin_world, direction_world, t_near, far, time_s);
  if (!car) return traced;
  TracedSurface hit;
  hit.distance_m = car->distance_m;
  hit.normal = car->normal;
  hit.surface.material = Material::kVehicle;
  hit.surface.object = kFirstCarObject + static_cast<std::uint32_t>(car->car);
  hit.surface.uv = car->face_uv;
  hit.surface.p_world = origin_world + car->distance_m * direction_world;
  return hit;
}

bool SimScene::OccludedAt(double time_s, const Eigen::Vector3d& origin_world,
                          const Eigen::Vector3d& direction_world, double t_near,
                          double t_far) const {
  if (scene_->Occluded(origin_world, direction_world, t_near, t_far)) return true;
  return traffic_.Trace(origin_world, direction_world, t_near, t_far, time_s).has_value();
}

Material SimScene::MaterialBelow(const Eigen::Vector3d& p_world) const {
  const auto traced =
      Trace(p_world + Eigen::Vector3d(0, 0, 0.3), Eigen::Vector3d(0, 0, -1), 0.0, 100.0);
  return traced ? traced->surface.material : Material::kGround;
}

Eigen::Vector3d SimScene::SunDirection() const {
  const double az = description_.sun.azimuth_deg * M_PI / 180.0;
  const double el = description_.sun.elevation_deg * M_PI / 180.0;
  return {std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el)};
}

}  // namespace roadcalib::sim
