#include "render/sim/scene_builder.h"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "render/sim/road_markings.h"
#include "render/sim/sim_random.h"

namespace roadcalib::sim {
namespace {

constexpr double kGroundZ = -0.02;  // below the road so that the two never tie
constexpr double kApronM = 15.0;    // road built beyond both ends of the centreline

// Whether [s0, s1] on side `side` (+1/-1) touches a junction's mouth.
bool InJunction(const SceneDescription& scene, int side, double s0, double s1, double margin) {
  for (const Junction& j : scene.junctions) {
    if (j.side == side && s1 > j.at_m - j.width_m / 2 - margin &&
        s0 < j.at_m + j.width_m / 2 + margin) {
      return true;
    }
  }
  return false;
}

// Pieces of [a, b] on `side` outside every junction mouth.
std::vector<std::pair<double, double>> OutsideJunctions(const SceneDescription& scene, int side,
                                                        double a, double b) {
  std::vector<std::pair<double, double>> holes;
  for (const Junction& j : scene.junctions) {
    if (j.side == side) holes.push_back({j.at_m - j.width_m / 2, j.at_m + j.width_m / 2});
  }
  std::sort(holes.begin(), holes.end());
  std::vector<std::pair<double, double>> pieces;
  double start = a;
  for (const auto& hole : holes) {
    if (hole.first > start) pieces.push_back({start, std::min(hole.first, b)});
    start = std::max(start, hole.second);
  }
  if (start < b) pieces.push_back({start, b});
  return pieces;
}

void AddRoadAndSidewalks(const SceneDescription& scene, const RoadCenterline& cl, SceneMesh* mesh) {
  const RoadLayout& road = scene.road;
  const double s0 = -kApronM;
  const double s1 = scene.LengthM() + kApronM;
  mesh->AddRoadPatch(cl, s0, s1, -road.width_right_m, road.width_left_m, 0.0, Material::kAsphalt,
                     1);
  const double h = road.curb_height_m;
  const double sw = road.sidewalk_width_m;
  for (int side : {1, -1}) {
    const double edge = side > 0 ? road.width_left_m : road.width_right_m;
    for (const auto& piece : OutsideJunctions(scene, side, s0, s1)) {
      mesh->AddRoadWall(cl, piece.first, piece.second, side * edge, 0.0, h, Material::kCurb, 2);
      const double d0 = side > 0 ? edge : -edge - sw;
      const double d1 = side > 0 ? edge + sw : -edge;
      mesh->AddRoadPatch(cl, piece.first, piece.second, d0, d1, h, Material::kSidewalk, 3);
      mesh->AddRoadWall(cl, piece.first, piece.second, side * (edge + sw), kGroundZ, h,
                        Material::kCurb, 2);
    }
  }
  // Side roads: a straight strip of asphalt leaving the main road at a right angle.
  for (const Junction& j : scene.junctions) {
    const double edge = j.side > 0 ? road.width_left_m : road.width_right_m;
    const double heading = cl.Heading(j.at_m);
    const Eigen::Vector2d tangent(std::cos(heading), std::sin(heading));
    const Eigen::Vector2d out = j.side * Eigen::Vector2d(-tangent.y(), tangent.x());
    const Eigen::Vector2d mouth = cl.ToWorld(j.at_m, j.side * (edge - 0.5));
    const Eigen::Vector2d a = mouth - tangent * j.width_m / 2;
    const Eigen::Vector2d b = mouth + tangent * j.width_m / 2;
    const Eigen::Vector2d c = b + out * j.length_m;
    const Eigen::Vector2d d = a + out * j.length_m;
    mesh->AddQuad({a.x(), a.y(), -0.001}, {b.x(), b.y(), -0.001}, {c.x(), c.y(), -0.001},
                  {d.x(), d.y(), -0.001}, {j.at_m - j.width_m / 2, 0}, {j.at_m + j.width_m / 2, 0},
                  {j.at_m + j.width_m / 2, j.length_m}, {j.at_m - j.width_m / 2, j.length_m},
                  Material::kAsphalt, 4);
  }
}

// A box of road-aligned footprint: s in [s0, s1], d in [d0, d1], z in [z0, z1].
void AddRoadBox(const RoadCenterline& cl, double s0, double s1, double d0, double d1, double z0,
                double z1, Material m, std::uint32_t object, SceneMesh* mesh) {
  mesh->AddPrism({cl.ToWorld(s0, d0), cl.ToWorld(s1, d0), cl.ToWorld(s1, d1), cl.ToWorld(s0, d1)},
                 z0, z1, m, object);
}

void AddBuildings(const SceneDescription& scene, const RoadCenterline& cl, SceneMesh* mesh) {
  const BuildingRows& rows = scene.buildings;
  std::uint32_t object = 10000;
  for (int side : {1, -1}) {
    if ((side > 0 && !rows.left) || (side < 0 && !rows.right)) continue;
    const double edge = side > 0 ? scene.road.width_left_m : scene.road.width_right_m;
    const double front = edge + scene.road.sidewalk_width_m + rows.setback_m;
    double s = -kApronM;
    while (s < scene.LengthM() + kApronM) {
      const std::uint64_t key = HashKey(scene.seed, 101, object);
      const double width = UniformIn(HashKey(key, 1), rows.min_width_m, rows.max_width_m);
      const double height = UniformIn(HashKey(key, 2), rows.min_height_m, rows.max_height_m);
      const double gap = UniformIn(HashKey(key, 3), rows.min_gap_m, rows.max_gap_m);
      const double extra = UniformIn(HashKey(key, 4), 0.0, 1.5);  // facades not all aligned
      if (!InJunction(scene, side, s, s + width, 2.0)) {
        const double d_front = side * (front + extra);
        const double d_back = side * (front + extra + rows.depth_m);
        AddRoadBox(cl, s, s + width, std::min(d_front, d_back), std::max(d_front, d_back), kGroundZ,
                   height, Material::kBuilding, object, mesh);
      }
      ++object;
      s += width + gap;
    }
  }
}

void AddStreetFurniture(const SceneDescription& scene, const RoadCenterline& cl, SceneMesh* mesh) {
  const double length = scene.LengthM();
  std::uint32_t object = 20000;
  for (int side : {1, -1}) {
    const double edge = side > 0 ? scene.road.width_left_m : scene.road.width_right_m;
    const double h = scene.road.curb_height_m;
    // Poles near the curb: square 0.16 m masts.
    for (double s = scene.poles.phase_m; s < length + kApronM; s += scene.poles.spacing_m) {
      if (InJunction(scene, side, s, s, 1.5)) continue;
      const double d = side * (edge + 0.4);
      AddRoadBox(cl, s - 0.08, s + 0.08, d - 0.08, d + 0.08, h, h + scene.poles.height_m,
                 Material::kPole, object++, mesh);
    }
    // Trees near the sidewalk's outer edge: a trunk and a crown of two stacked boxes turned
    // against each other.
    const TreeRows& t = scene.trees;
    for (double s = t.phase_m; s < length + kApronM; s += t.spacing_m) {
      if (InJunction(scene, side, s, s, t.crown_radius_m + 1.0)) continue;
      const double d = side * (edge + scene.road.sidewalk_width_m - 0.8);
      AddRoadBox(cl, s - 0.15, s + 0.15, d - 0.15, d + 0.15, h, h + t.trunk_height_m,
                 Material::kTrunk, object, mesh);
      const double r = t.crown_radius_m;
      const double z0 = h + t.trunk_height_m - 0.3;
      AddRoadBox(cl, s - r, s + r, d - r * 0.8, d + r * 0.8, z0, z0 + 1.2 * r, Material::kFoliage,
                 object, mesh);
      AddRoadBox(cl, s - r * 0.7, s + r * 0.7, d - r, d + r, z0 + 0.5 * r, z0 + 1.9 * r,
                 Material::kFoliage, object, mesh);
      ++object;
    }
  }
  // Parked vehicles as boxes against the curb, on a low plinth so the road shows under them.
  for (const ParkedBox& box : scene.parked) {
    const double edge = box.side > 0 ? scene.road.width_left_m : scene.road.width_right_m;
    const double d_out = box.side * (edge - 0.25);
    const double d_in = box.side * (edge - 0.25 - box.width_m);
    AddRoadBox(cl, box.at_m, box.at_m + box.length_m, std::min(d_in, d_out), std::max(d_in, d_out),
               0.3, box.height_m, Material::kVehicle, object++, mesh);
  }
}

void AddGround(const SceneDescription& scene, const RoadCenterline& cl, SceneMesh* mesh) {
  Eigen::Vector2d lo(1e9, 1e9);
  Eigen::Vector2d hi(-1e9, -1e9);
  for (double s = -kApronM; s <= scene.LengthM() + kApronM; s += 5.0) {
    lo = lo.cwiseMin(cl.Point(s));
    hi = hi.cwiseMax(cl.Point(s));
  }
  lo -= Eigen::Vector2d(250, 250);
  hi += Eigen::Vector2d(250, 250);
  mesh->AddQuad({lo.x(), lo.y(), kGroundZ}, {hi.x(), lo.y(), kGroundZ}, {hi.x(), hi.y(), kGroundZ},
                {lo.x(), hi.y(), kGroundZ}, lo, {hi.x(), lo.y()}, hi, {lo.x(), hi.y()},
                Material::kGround, 0);
}

}  // namespace

SceneMesh BuildSceneMesh(const SceneDescription& scene, const RoadCenterline& centerline) {
  SceneMesh mesh;
  AddGround(scene, centerline, &mesh);
  AddRoadAndSidewalks(scene, centerline, &mesh);
  AddRoadMarkings(scene, centerline, &mesh);
  AddBuildings(scene, centerline, &mesh);
  AddStreetFurniture(scene, centerline, &mesh);
  return mesh;
}

}  // namespace roadcalib::sim
