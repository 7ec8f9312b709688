// A static triangle mesh as an Embree scene, for ray casting by the simulator's camera and
// LiDAR models. Embree's types stay in the .cc (pimpl). Queries are thread-safe; every thread
// that traces should call EnableEmbreeFloatMode() once.
#pragma once

#include <Eigen/Core>
#include <memory>

#include "render/embree/embree_device.h"
#include "render/sim/scene_mesh.h"

namespace roadcalib::sim {

struct RayHit {
  bool hit = false;
  double distance_m = 0.0;  // along the unit direction
  std::uint32_t triangle = 0;
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  // unit, facing the ray's origin
  Eigen::Vector2d uv = Eigen::Vector2d::Zero();       // interpolated mesh uv
};

class TriangleScene {
 public:
  // Copies the mesh into Embree buffers and builds the BVH; throws std::runtime_error with
  // Embree's message when that fails. The device must outlive the scene.
  TriangleScene(const EmbreeDevice& device, const SceneMesh& mesh);
  ~TriangleScene();
  TriangleScene(const TriangleScene&) = delete;
  TriangleScene& operator=(const TriangleScene&) = delete;

  // The closest hit along origin + t * direction (direction unit) for t in [t_near, t_far].
  RayHit Intersect(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, double t_near,
                   double t_far) const;
  // Whether anything lies on the segment (shadow rays).
  bool Occluded(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, double t_near,
                double t_far) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace roadcalib::sim
