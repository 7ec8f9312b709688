// A triangle mesh with a material, an object id and texture coordinates per vertex: the
// geometry of the simulated world (frame `world`, metres), before it becomes an Embree scene.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <vector>

#include "render/sim/materials.h"

namespace roadcalib::sim {

class RoadCenterline;

struct SceneMesh {
  std::vector<Eigen::Vector3f> vertices;
  std::vector<Eigen::Vector2f> uv;  // per vertex (materials.h SurfacePoint::uv)
  std::vector<std::array<std::uint32_t, 3>> triangles;
  std::vector<Material> material;     // per triangle
  std::vector<std::uint32_t> object;  // per triangle

  std::size_t TriangleCount() const { return triangles.size(); }

  void AddTriangle(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                   const Eigen::Vector2d& uv_a, const Eigen::Vector2d& uv_b,
                   const Eigen::Vector2d& uv_c, Material m, std::uint32_t object_id);
  // A planar quad a-b-c-d (in order around it) as two triangles.
  void AddQuad(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
               const Eigen::Vector3d& d, const Eigen::Vector2d& uv_a, const Eigen::Vector2d& uv_b,
               const Eigen::Vector2d& uv_c, const Eigen::Vector2d& uv_d, Material m,
               std::uint32_t object_id);
  // A flat patch of road coordinates s in [s0, s1], d in [d0, d1] at height z, cut along s into
  // pieces of at most max_step_m so that it follows curves; uv = (s, d).
  void AddRoadPatch(const RoadCenterline& centerline, double s0, double s1, double d0, double d1,
                    double z, Material m, std::uint32_t object_id, double max_step_m = 1.0);
  // A triangle given in road coordinates (s, d) at height z; uv = (s, d).
  void AddRoadTriangle(const RoadCenterline& centerline, const Eigen::Vector2d& a,
                       const Eigen::Vector2d& b, const Eigen::Vector2d& c, double z, Material m,
                       std::uint32_t object_id);
  // A vertical strip along the road at offset d from z0 to z1, over s in [s0, s1];
  // uv = (s, z).
  void AddRoadWall(const RoadCenterline& centerline, double s0, double s1, double d, double z0,
                   double z1, Material m, std::uint32_t object_id, double max_step_m = 1.0);
  // A prism over the quadrilateral footprint f (world xy, counter-clockwise or not) from z0 to
  // z1: four walls (uv = (distance along the wall, z)) and a top.
  void AddPrism(const std::array<Eigen::Vector2d, 4>& footprint, double z0, double z1, Material m,
                std::uint32_t object_id);
};

}  // namespace roadcalib::sim
