#include "render/sim/road_markings.h"

#include <algorithm>
#include <utility>
#include <vector>

namespace roadcalib::sim {
namespace {

using Interval = std::pair<double, double>;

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

void AddLine(const SceneDescription& scene, const RoadCenterline& centerline,
             const LineMarking& line, std::uint32_t object, SceneMesh* mesh) {
  const double to = line.to_m < 0 ? scene.LengthM() : std::min(line.to_m, scene.LengthM());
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
  for (const Interval& piece : Subtract(line.from_m, to, holes)) {
    if (!line.dashed) {
      mesh->AddRoadPatch(centerline, piece.first, piece.second, d0, d1, kPaintHeightM,
                         Material::kPaint, object);
      continue;
    }
    // Dashes keep their phase from the line's start, as if painted before the holes were cut.
    for (double s = line.from_m; s < piece.second; s += line.dash_m + line.gap_m) {
      const double a = std::max(s, piece.first);
      const double b = std::min(s + line.dash_m, piece.second);
      if (b > a)
        mesh->AddRoadPatch(centerline, a, b, d0, d1, kPaintHeightM, Material::kPaint, object);
    }
  }
}

void AddArrow(const RoadCenterline& centerline, const Arrow& arrow, std::uint32_t object,
              SceneMesh* mesh) {
  // Drawn in a local frame (a along the arrow, 0..L; b lateral, + to the left) then mapped.
  const double L = arrow.length_m;
  const double o = arrow.offset_m;
  auto sd = [&](double a, double b) {
    return arrow.reverse ? Eigen::Vector2d(arrow.at_m + L - a, o - b)
                         : Eigen::Vector2d(arrow.at_m + a, o + b);
  };
  auto quad = [&](double a0, double a1, double b0, double b1) {
    mesh->AddRoadTriangle(centerline, sd(a0, b0), sd(a1, b0), sd(a1, b1), kPaintHeightM,
                          Material::kPaint, object);
    mesh->AddRoadTriangle(centerline, sd(a0, b0), sd(a1, b1), sd(a0, b1), kPaintHeightM,
                          Material::kPaint, object);
  };
  const double half_shaft = 0.09;
  if (arrow.kind == ArrowKind::kStraight) {
    quad(0.0, 0.62 * L, -half_shaft, half_shaft);
    mesh->AddRoadTriangle(centerline, sd(0.62 * L, -0.32), sd(L, 0.0), sd(0.62 * L, 0.32),
                          kPaintHeightM, Material::kPaint, object);
    return;
  }
  const double side = arrow.kind == ArrowKind::kLeft ? 1.0 : -1.0;
  quad(0.0, 0.7 * L, -half_shaft, half_shaft);
  // The bent part: a bar to the side at the top of the shaft and a head pointing sideways.
  const double b0 = side > 0 ? -half_shaft : -0.45;
  const double b1 = side > 0 ? 0.45 : half_shaft;
  quad(0.7 * L - 0.2, 0.7 * L + 0.05, b0, b1);
  mesh->AddRoadTriangle(centerline, sd(0.7 * L - 0.45, side * 0.45),
                        sd(0.7 * L - 0.075, side * 0.8), sd(0.7 * L + 0.3, side * 0.45),
                        kPaintHeightM, Material::kPaint, object);
}

}  // namespace

void AddRoadMarkings(const SceneDescription& scene, const RoadCenterline& centerline,
                     SceneMesh* mesh) {
  std::uint32_t object = 1000;
  for (const LineMarking& line : scene.lines) AddLine(scene, centerline, line, object++, mesh);
  const double left = scene.road.width_left_m - 0.4;
  const double right = -scene.road.width_right_m + 0.4;
  for (const Crosswalk& c : scene.crosswalks) {
    for (double d = right; d + c.stripe_m <= left; d += c.stripe_m + c.gap_m) {
      mesh->AddRoadPatch(centerline, c.at_m, c.at_m + c.depth_m, d, d + c.stripe_m, kPaintHeightM,
                         Material::kPaint, object);
    }
    ++object;
  }
  for (const StopLine& stop : scene.stop_lines) {
    mesh->AddRoadPatch(centerline, stop.at_m, stop.at_m + stop.width_m, stop.from_offset_m,
                       stop.to_offset_m, kPaintHeightM, Material::kPaint, object++);
  }
  for (const Arrow& arrow : scene.arrows) AddArrow(centerline, arrow, object++, mesh);
}

}  // namespace roadcalib::sim
