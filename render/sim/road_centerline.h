// The road's centreline as a function of arc length: the map from road coordinates (s, d) to
// the world plane (scene_description.h).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "render/sim/scene_description.h"

namespace roadcalib::sim {

class RoadCenterline {
 public:
  explicit RoadCenterline(std::vector<CenterlineSegment> segments);

  double LengthM() const { return length_m_; }
  // World xy of the centreline at arc length s (clamped to the road; beyond the ends the last
  // direction is extended straight).
  Eigen::Vector2d Point(double s_m) const;
  // Heading (radians, counter-clockwise from world +x) of the driving direction at s.
  double Heading(double s_m) const;
  // Curvature (1/m, > 0 turning left) at s.
  double Curvature(double s_m) const;
  // World xy of road coordinates (s, d): the centreline point moved d to the left.
  Eigen::Vector2d ToWorld(double s_m, double d_m) const;

 private:
  struct Piece {
    double s0_m;
    double length_m;
    double curvature_per_m;
    Eigen::Vector2d start;
    double heading0;
  };
  const Piece& PieceAt(double s_m) const;

  std::vector<Piece> pieces_;
  double length_m_ = 0.0;
};

}  // namespace roadcalib::sim
