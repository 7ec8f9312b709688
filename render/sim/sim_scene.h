// The simulated world ready for ray casting: the scene description, its centreline, its mesh
// and the Embree scene built from it, plus the queries the camera and LiDAR models (and tests)
// make of it.
#pragma once

#include <memory>
#include <optional>

#include "render/embree/embree_device.h"
#include "render/sim/materials.h"
#include "render/sim/road_centerline.h"
#include "render/sim/scene_description.h"
#include "render/sim/scene_mesh.h"
#include "render/sim/traffic.h"
#include "render/sim/triangle_scene.h"

namespace roadcalib::sim {

struct TracedSurface {
  SurfacePoint surface;
  double distance_m = 0.0;
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  // unit, facing the ray's origin
};

class SimScene {
 public:
  explicit SimScene(SceneDescription description);

  const SceneDescription& description() const { return description_; }
  const RoadCenterline& centerline() const { return centerline_; }
  const SceneMesh& mesh() const { return mesh_; }

  // The first surface of the static world (everything but the traffic) along the ray (world
  // frame, unit direction) within [t_near, t_far].
  std::optional<TracedSurface> Trace(const Eigen::Vector3d& origin_world,
                                     const Eigen::Vector3d& direction_world, double t_near,
                                     double t_far) const;
  // The same with the traffic where it is at time_s (seconds from the drive's start).
  std::optional<TracedSurface> TraceAt(double time_s, const Eigen::Vector3d& origin_world,
                                       const Eigen::Vector3d& direction_world, double t_near,
                                       double t_far) const;
  bool OccludedAt(double time_s, const Eigen::Vector3d& origin_world,
                  const Eigen::Vector3d& direction_world, double t_near, double t_far) const;
  const Traffic& traffic() const { return traffic_; }
  // The material of the top surface under a world point (a vertical ray from 0.3 m above it):
  // the simulator's truth of where paint and road are.
  Material MaterialBelow(const Eigen::Vector3d& p_world) const;
  // Unit vector towards the sun (world frame).
  Eigen::Vector3d SunDirection() const;

 private:
  SceneDescription description_;
  RoadCenterline centerline_;
  Traffic traffic_;
  SceneMesh mesh_;
  EmbreeDevice device_;
  std::unique_ptr<TriangleScene> scene_;
};

}  // namespace roadcalib::sim
