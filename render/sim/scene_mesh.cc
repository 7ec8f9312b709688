#include "render/sim/scene_mesh.h"

#include <algorithm>
#include <cmath>

#include "render/sim/road_centerline.h"

namespace roadcalib::sim {

void SceneMesh::AddTriangle(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                            const Eigen::Vector3d& c, const Eigen::Vector2d& uv_a,
                            const Eigen::Vector2d& uv_b, const Eigen::Vector2d& uv_c, Material m,
                            std::uint32_t object_id) {
  const auto first = static_cast<std::uint32_t>(vertices.size());
  for (const Eigen::Vector3d* p : {&a, &b, &c}) vertices.push_back(p->cast<float>());
  for (const Eigen::Vector2d* t : {&uv_a, &uv_b, &uv_c}) uv.push_back(t->cast<float>());
  triangles.push_back({first, first + 1, first + 2});
  material.push_back(m);
  object.push_back(object_id);
}

void SceneMesh::AddQuad(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                        const Eigen::Vector3d& c, const Eigen::Vector3d& d,
                        const Eigen::Vector2d& uv_a, const Eigen::Vector2d& uv_b,
                        const Eigen::Vector2d& uv_c, const Eigen::Vector2d& uv_d, Material m,
                        std::uint32_t object_id) {
  AddTriangle(a, b, c, uv_a, uv_b, uv_c, m, object_id);
  AddTriangle(a, c, d, uv_a, uv_c, uv_d, m, object_id);
}

void SceneMesh::AddRoadPatch(const RoadCenterline& centerline, double s0, double s1, double d0,
                             double d1, double z, Material m, std::uint32_t object_id,
                             double max_step_m) {
  if (s1 <= s0 || d1 <= d0) return;
  const int steps = std::max(1, static_cast<int>(std::ceil((s1 - s0) / max_step_m)));
  auto at = [&](double s, double d) {
    const Eigen::Vector2d p = centerline.ToWorld(s, d);
    return Eigen::Vector3d(p.x(), p.y(), z);
  };
  for (int i = 0; i < steps; ++i) {
    const double sa = s0 + (s1 - s0) * i / steps;
    const double sb = s0 + (s1 - s0) * (i + 1) / steps;
    AddQuad(at(sa, d0), at(sb, d0), at(sb, d1), at(sa, d1), {sa, d0}, {sb, d0}, {sb, d1}, {sa, d1},
            m, object_id);
  }
}

void SceneMesh::AddRoadTriangle(const RoadCenterline& centerline, const Eigen::Vector2d& a,
                                const Eigen::Vector2d& b, const Eigen::Vector2d& c, double z,
                                Material m, std::uint32_t object_id) {
  auto at = [&](const Eigen::Vector2d& sd) {
    const Eigen::Vector2d p = centerline.ToWorld(sd.x(), sd.y());
    return Eigen::Vector3d(p.x(), p.y(), z);
  };
  AddTriangle(at(a), at(b), at(c), a, b, c, m, object_id);
}

void SceneMesh::AddRoadWall(const RoadCenterline& centerline, double s0, double s1, double d,
                            double z0, double z1, Material m, std::uint32_t object_id,
                            double max_step_m) {
  if (s1 <= s0 || z1 <= z0) return;
  const int steps = std::max(1, static_cast<int>(std::ceil((s1 - s0) / max_step_m)));
  for (int i = 0; i < steps; ++i) {
    const double sa = s0 + (s1 - s0) * i / steps;
    const double sb = s0 + (s1 - s0) * (i + 1) / steps;
    const Eigen::Vector2d pa = centerline.ToWorld(sa, d);
    const Eigen::Vector2d pb = centerline.ToWorld(sb, d);
    AddQuad({pa.x(), pa.y(), z0}, {pb.x(), pb.y(), z0}, {pb.x(), pb.y(), z1}, {pa.x(), pa.y(), z1},
            {sa, z0}, {sb, z0}, {sb, z1}, {sa, z1}, m, object_id);
  }
}

void SceneMesh::AddPrism(const std::array<Eigen::Vector2d, 4>& f, double z0, double z1, Material m,
                         std::uint32_t object_id) {
  double u = 0.0;
  for (int i = 0; i < 4; ++i) {
    const Eigen::Vector2d& a = f[static_cast<std::size_t>(i)];
    const Eigen::Vector2d& b = f[static_cast<std::size_t>((i + 1) % 4)];
    const double length = (b - a).norm();
    AddQuad({a.x(), a.y(), z0}, {b.x(), b.y(), z0}, {b.x(), b.y(), z1}, {a.x(), a.y(), z1}, {u, z0},
            {u + length, z0}, {u + length, z1}, {u, z1}, m, object_id);
    u += length;
  }
  AddQuad({f[0].x(), f[0].y(), z1}, {f[1].x(), f[1].y(), z1}, {f[2].x(), f[2].y(), z1},
          {f[3].x(), f[3].y(), z1}, f[0], f[1], f[2], f[3], m, object_id);
}

}  // namespace roadcalib::sim
