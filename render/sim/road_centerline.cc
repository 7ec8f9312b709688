#include "render/sim/road_centerline.h"

#include <cmath>
#include <stdexcept>

namespace roadcalib::sim {
namespace {

// Position after travelling `ds` from `start` with heading `heading0` along curvature k.
Eigen::Vector2d Advance(const Eigen::Vector2d& start, double heading0, double k, double ds) {
  if (std::abs(k) < 1e-12) {
    return start + ds * Eigen::Vector2d(std::cos(heading0), std::sin(heading0));
  }
  const double heading1 = heading0 + k * ds;
  return start + Eigen::Vector2d(std::sin(heading1) - std::sin(heading0),
                                 -std::cos(heading1) + std::cos(heading0)) /
                     k;
}

}  // namespace

RoadCenterline::RoadCenterline(std::vector<CenterlineSegment> segments) {
  if (segments.empty()) throw std::invalid_argument("a road centreline needs a segment");
  Eigen::Vector2d point = Eigen::Vector2d::Zero();
  double heading = 0.0;
  for (const CenterlineSegment& segment : segments) {
    pieces_.push_back({length_m_, segment.length_m, segment.curvature_per_m, point, heading});
    point = Advance(point, heading, segment.curvature_per_m, segment.length_m);
    heading += segment.curvature_per_m * segment.length_m;
    length_m_ += segment.length_m;
  }
}

const RoadCenterline::Piece& RoadCenterline::PieceAt(double s_m) const {
  for (const Piece& piece : pieces_) {
    if (s_m < piece.s0_m + piece.length_m) return piece;
  }
  return pieces_.back();
}

Eigen::Vector2d RoadCenterline::Point(double s_m) const {
  if (s_m < 0.0) {
    return pieces_.front().start + s_m * Eigen::Vector2d(std::cos(pieces_.front().heading0),
                                                         std::sin(pieces_.front().heading0));
  }
  const Piece& piece = PieceAt(s_m);
  const double ds = s_m - piece.s0_m;
  if (ds > piece.length_m) {  // beyond the end: straight on
    const Eigen::Vector2d end =
        Advance(piece.start, piece.heading0, piece.curvature_per_m, piece.length_m);
    const double heading = piece.heading0 + piece.curvature_per_m * piece.length_m;
    return end + (ds - piece.length_m) * Eigen::Vector2d(std::cos(heading), std::sin(heading));
  }
  return Advance(piece.start, piece.heading0, piece.curvature_per_m, ds);
}

double RoadCenterline::Heading(double s_m) const {
  if (s_m < 0.0) return pieces_.front().heading0;
  const Piece& piece = PieceAt(s_m);
  const double ds = std::min(s_m - piece.s0_m, piece.length_m);
  return piece.heading0 + piece.curvature_per_m * ds;
}

double RoadCenterline::Curvature(double s_m) const {
  if (s_m < 0.0 || s_m > length_m_) return 0.0;
  return PieceAt(s_m).curvature_per_m;
}

Eigen::Vector2d RoadCenterline::ToWorld(double s_m, double d_m) const {
  const double heading = Heading(s_m);
  return Point(s_m) + d_m * Eigen::Vector2d(-std::sin(heading), std::cos(heading));
}

}  // namespace roadcalib::sim
