#include "render/sim/road_markings.h"

#include <algorithm>
#include <utility>
#include <vector>

namespace roadcalib::sim {
namespace {

using Interval = std::pair<double, double>;

// Where markings go: the centreline they follow, the slab's thickness, the mesh.
struct PaintTarget {
  const RoadCenterline& centerline;
  double top_m;
  SceneMesh* mesh;
};

// A vertical side of a marking, from the asphalt to its top, between two points given in road
// coordinates (s, d); uv = (s, z).
void AddPaintSide(const PaintTarget& to, const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                  std::uint32_t object) {
  const Eigen::Vector2d pa = to.centerline.ToWorld(a.x(), a.y());
  const Eigen::Vector2d pb = to.centerline.ToWorld(b.x(), b.y());
  const double z = to.top_m;
  to.mesh->AddQuad({pa.x(), pa.y(), 0.0}, {pb.x(), pb.y(), 0.0}, {pb.x(), pb.y(), z},
                   {pa.x(), pa.y(), z}, {a.x(), 0.0}, {b.x(), 0.0}, {b.x(), z}, {a.x(), z},
                   Material::kPaint, object);
}

// A rectangular marking over s in [s0, s1], d in [d0, d1]: top, two long sides that follow the
// road, two ends.
void AddPaintPatch(const PaintTarget& to, double s0, double s1, double d0, double d1,
                   std::uint32_t object) {
  to.mesh->AddRoadPatch(to.centerline, s0, s1, d0, d1, to.top_m, Material::kPaint, object);
  to.mesh->AddRoadWall(to.centerline, s0, s1, d0, 0.0, to.top_m, Material::kPaint, object);
  to.mesh->AddRoadWall(to.centerline, s0, s1, d1, 0.0, to.top_m, Material::kPaint, object);
  AddPaintSide(to, {s0, d0}, {s0, d1}, object);
  AddPaintSide(to, {s1, d0}, {s1, d1}, object);
}

// A triangular marking given in road coordinates: top and three sides.
void AddPaintTriangle(const PaintTarget& to, const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                      const Eigen::Vector2d& c, std::uint32_t object) {
  to.mesh->AddRoadTriangle(to.centerline, a, b, c, to.top_m, Material::kPaint, object);
  AddPaintSide(to, a, b, object);
  AddPaintSide(to, b, c, object);
  AddPaintSide(to, c, a, object);
}

// [a, b] minus the `holes`, as sorted pieces.
std::vector<Interval> Subtract(double a, double b, std::vector<Interval> holes) {
  std::sort(holes.begin(), holes.end());
  std::vector<Interval> pieces;
  double start = a;
  for (const Interval& hole : holes) {
    if (hole.second <= start || hole.first >= b) continue;
    if (hole.first > start) pieces.push_back({start, hole.first});
    start = std::max(start, hole.second);
  }
  if (start < b) pieces.push_back({start, b});
  return pieces;
}

void AddLine(const SceneDescription& scene, const PaintTarget& to, const LineMarking& line,
             std::uint32_t object) {
  const double end = line.to_m < 0 ? scene.LengthM() : std::min(line.to_m, scene.LengthM());
  // Lines stop before crossings, and edge lines are interrupted where a side road joins.
  std::vector<Interval> holes;
  for (const Crosswalk& c : scene.crosswalks)
    holes.push_back({c.at_m - 1.0, c.at_m + c.depth_m + 1.0});
  for (const Junction& j : scene.junctions) {
    if (line.offset_m * j.side > 0.5) {
      holes.push_back({j.at_m - j.width_m / 2, j.at_m + j.width_m / 2});
    }
  }
  const double d0 = line.offset_m - line.width_m / 2;
  const double d1 = line.offset_m + line.width_m / 2;
  for (const Interval& piece : Subtract(line.from_m, end, holes)) {
    if (!line.dashed) {
      AddPaintPatch(to, piece.first, piece.second, d0, d1, object);
      continue;
    }
    // Dashes keep their phase from the line's start, as if painted before the holes were cut.
    for (double s = line.from_m; s < piece.second; s += line.dash_m + line.gap_m) {
      const double a = std::max(s, piece.first);
      const double b = std::min(s + line.dash_m, piece.second);
      if (b > a) AddPaintPatch(to, a, b, d0, d1, object);
    }
  }
}

void AddArrow(const PaintTarget& to, const Arrow& arrow, std::uint32_t object) {
  // Drawn in a local frame (a along the arrow, 0..L; b lateral, + to the left) then mapped.
  const double L = arrow.length_m;
  const double o = arrow.offset_m;
  auto sd = [&](double a, double b) {
    return arrow.reverse ? Eigen::Vector2d(arrow.at_m + L - a, o - b)
                         : Eigen::Vector2d(arrow.at_m + a, o + b);
  };
  auto quad = [&](double a0, double a1, double b0, double b1) {
    AddPaintTriangle(to, sd(a0, b0), sd(a1, b0), sd(a1, b1), object);
    AddPaintTriangle(to, sd(a0, b0), sd(a1, b1), sd(a0, b1), object);
  };
  const double half_shaft = 0.09;
  if (arrow.kind == ArrowKind::kStraight) {
    quad(0.0, 0.62 * L, -half_shaft, half_shaft);
    AddPaintTriangle(to, sd(0.62 * L, -0.32), sd(L, 0.0), sd(0.62 * L, 0.32), object);
    return;
  }
  const double side = arrow.kind == ArrowKind::kLeft ? 1.0 : -1.0;
  quad(0.0, 0.7 * L, -half_shaft, half_shaft);
  // The bent part: a bar to the side at the top of the shaft and a head pointing sideways.
  const double b0 = side > 0 ? -half_shaft : -0.45;
  const double b1 = side > 0 ? 0.45 : half_shaft;
  quad(0.7 * L - 0.2, 0.7 * L + 0.05, b0, b1);
  AddPaintTriangle(to, sd(0.7 * L - 0.45, side * 0.45), sd(0.7 * L - 0.075, side * 0.8),
                   sd(0.7 * L + 0.3, side * 0.45), object);
}

}  // namespace

void AddRoadMarkings(const SceneDescription& scene, const RoadCenterline& centerline,
                     SceneMesh* mesh) {
  const PaintTarget to{centerline, scene.road.paint_thickness_m, mesh};
  std::uint32_t object = 1000;
  for (const LineMarking& line : scene.lines) AddLine(scene, to, line, object++);
  const double left = scene.road.width_left_m - 0.4;
  const double right = -scene.road.width_right_m + 0.4;
  for (const Crosswalk& c : scene.crosswalks) {
    for (double d = right; d + c.stripe_m <= left; d += c.stripe_m + c.gap_m) {
      AddPaintPatch(to, c.at_m, c.at_m + c.depth_m, d, d + c.stripe_m, object);
    }
    ++object;
  }
  for (const StopLine& stop : scene.stop_lines) {
    AddPaintPatch(to, stop.at_m, stop.at_m + stop.width_m, stop.from_offset_m, stop.to_offset_m,
                  object++);
  }
  for (const Arrow& arrow : scene.arrows) AddArrow(to, arrow, object++);
}

}  // namespace roadcalib::sim
