// Line segments on the road and the vanishing point voted for by them (the paper's section
// IV-A-2, eq. 4-6). Road markings point at the vanishing point of the road; shadows of poles
// and trees mostly do not, so the agreement of the segments measures how much marking an image
// shows.
#pragma once

#include <Eigen/Core>
#include <opencv2/core/mat.hpp>
#include <vector>

namespace roadcalib {

// A segment l_i = {s_i, e_i, c_i} in pixels of the calibrated camera.
struct LineSegment {
  Eigen::Vector2d start = Eigen::Vector2d::Zero();  // s_i
  Eigen::Vector2d end = Eigen::Vector2d::Zero();    // e_i
  Eigen::Vector2d Center() const { return 0.5 * (start + end); }  // c_i
  double Length() const { return (end - start).norm(); }
};

struct SegmentOptions {
  double min_length_px = 10.0;      // shorter LSD segments are dropped, pixels
  double min_mask_fraction = 0.8;   // of a segment's samples that must lie on the road mask
  // Segments must lie this far inside the road mask (it is eroded): the road's own borders
  // (curbs, the feet of parked cars, walls) are not markings.
  int mask_margin_px = 4;
  // Segments closer than this to horizontal are dropped: near the horizon row their lines run
  // through the whole voting window and pile up false votes along it (shadows across the road,
  // stop lines, far texture); a marking's image converges on p_van at a steeper angle.
  double min_angle_from_horizontal_deg = 6.0;
  bool Check() const;
};

// LSD (cv::createLineSegmentDetector, standard refinement) on the 8-bit grey image, keeping the
// segments that lie inside the road mask and are not near horizontal (CV_8U, 255 on road) — the paper's \hat{L}_{S_L}.
std::vector<LineSegment> DetectRoadSegments(const cv::Mat& image, const cv::Mat& road_mask,
                                            const SegmentOptions& options);

// The angle, in degrees within [0, 90], between segment s_i e_i and the line from its centre
// c_i to p: the alpha of eq. 4 and the angle of eq. 7. 90 when p is on c_i.
double SegmentAngleDeg(const LineSegment& segment, const Eigen::Vector2d& p);

struct VanishingPointOptions {
  // R_van, the voting window W_w x W_h centred on the centre of the horizon row, as fractions
  // of the image width and height (the paper gives no values).
  double window_width_fraction = 0.5;
  double window_height_fraction = 0.25;
  double rho1_deg = 3.0;      // eq. 4: a segment votes for pixels within this angle
  double max_weight = 10.0;   // eq. 4: min(1 / alpha, max_weight), alpha in degrees
  int step_px = 1;            // spacing of the voted pixels (1: every pixel, as the paper)
  bool Check() const;
};

struct VanishingPoint {
  bool found = false;                                // at least one vote was cast
  Eigen::Vector2d point = Eigen::Vector2d::Zero();   // p_van, eq. 5, pixels
  double confidence = 0.0;                           // U_van, eq. 6: the votes at p_van
  int voting_lines = 0;       // segments within rho1 of p_van (they voted for it)
  cv::Rect window;            // R_van in pixels (may extend past the image)
};

// Eq. 4-6: every segment votes min(1/alpha, max_weight) for each window pixel with
// alpha <= rho1; p_van is the arg max. `horizon_v` is the row of L_horizon.
VanishingPoint VoteVanishingPoint(const std::vector<LineSegment>& segments, double horizon_v,
                                  const cv::Size& image_size, const VanishingPointOptions& options);

}  // namespace roadcalib
