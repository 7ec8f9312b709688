// The utility of an image for calibration (the paper's eq. 7) and the choice of the K most
// informative images (section IV-A-3).
//
// Differences from the paper, both options:
// - the paper takes the five images of highest utility; consecutive frames of a drive are
//   nearly the same view, so the five best are usually five neighbours showing one stretch of
//   road (one crosswalk) and constrain the extrinsic no better than one. Here an image is taken
//   only when it is at least min_spacing_s and min_spacing_m from every image taken before it
//   (greedy in utility order); when the drive is too short for K such images, the rest are
//   filled in utility order without spacing and the selection says so. Spacing 0 gives the
//   paper's choice.
// - random choice (random = true) for the paper's ablation of the utility.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "calib/stereo/vanishing_point.h"

namespace roadcalib {

struct UtilityOptions {
  double max_term = 1.0;     // eq. 7: each segment adds min(1 / angle_deg, max_term)
  // An image whose vanishing point gathers fewer voting lines is flagged "too few road
  // markings". On plain asphalt the two borders of the road, cut by LSD into pieces, still give
  // 5-16 voting lines; simulated lane lines give 15-20, a crosswalk 30-50; KITTI 0009 2-31.
  int min_voting_lines = 16;
  bool Check() const;
};

// Eq. 7: U_I = (sum_i min(1 / angle(p_van c_i, s_i e_i), max_term)) * U_van; 0 when no vanishing
// point was found.
double ImageUtility(const std::vector<LineSegment>& segments, const VanishingPoint& vanishing,
                    const UtilityOptions& options);

struct ChoiceOptions {
  int count = 5;                 // K (the paper: 5)
  double min_spacing_s = 0.5;    // between chosen images, seconds
  double min_spacing_m = 5.0;    // between chosen images along the path, metres (when known)
  bool random = false;           // ablation: K usable images at random, ignoring utility
  std::uint64_t seed = 1;        // of the random choice
  bool Check() const;
};

// What the choice needs to know of an analysed image.
struct Candidate {
  double utility = 0.0;
  double timestamp_s = 0.0;
  double distance_m = -1.0;  // along the path; < 0 when unknown
  bool usable = false;       // road and vanishing point found
};

struct Choice {
  std::vector<std::size_t> chosen;  // indices into the candidates, best first
  bool spacing_relaxed = false;     // some were taken closer than the spacing
  std::string message;              // e.g. fewer usable images than K
};

// Chooses up to K usable candidates (see the header comment for the rules).
Choice ChooseImages(const std::vector<Candidate>& candidates, const ChoiceOptions& options);

}  // namespace roadcalib
