// The utility U_I (eq. 7) and the choice of the K best images: spacing, filling, random
// ablation; marked road ranks above plain asphalt.
#include "calib/stereo/image_selection.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "calib/stereo/stereo_analysis.h"
#include "tests/calib/stereo/stereo_fixtures.h"

namespace roadcalib {
namespace {

TEST(ImageUtility, IsEquationSeven) {
  VanishingPoint vp;
  vp.found = true;
  vp.point = Eigen::Vector2d(100, 0);
  vp.confidence = 7.0;
  LineSegment towards;  // centre (50, 50), points at p_van exactly: term 1
  towards.start = Eigen::Vector2d(40, 60);
  towards.end = Eigen::Vector2d(60, 40);
  LineSegment off;  // horizontal through (50, 50): angle 45 deg, term 1/45
  off.start = Eigen::Vector2d(40, 50);
  off.end = Eigen::Vector2d(60, 50);
  EXPECT_NEAR(ImageUtility({towards, off}, vp, UtilityOptions{}), (1.0 + 1.0 / 45.0) * 7.0, 1e-9);
  vp.found = false;
  EXPECT_EQ(ImageUtility({towards, off}, vp, UtilityOptions{}), 0.0);
}

std::vector<Candidate> Drive10Hz(const std::vector<double>& utilities) {
  std::vector<Candidate> candidates;
  for (std::size_t i = 0; i < utilities.size(); ++i) {
    candidates.push_back({utilities[i], 0.1 * i, 1.0 * i, utilities[i] > 0.0});
  }
  return candidates;
}

TEST(ChooseImages, TakesTheBestThatAreFarEnoughApart) {
  // Frames 0.1 s and 1 m apart; the best frames 3, 4, 5 are neighbours.
  const std::vector<Candidate> candidates =
      Drive10Hz({1, 2, 3, 9, 10, 8, 1, 1, 1, 1, 5, 1, 1, 1, 1, 1, 7, 0, 0, 0});
  ChoiceOptions options;
  options.count = 3;
  options.min_spacing_s = 0.0;
  options.min_spacing_m = 0.0;
  EXPECT_EQ(ChooseImages(candidates, options).chosen, (std::vector<std::size_t>{4, 3, 5}));
  options.min_spacing_m = 5.0;
  const Choice spaced = ChooseImages(candidates, options);
  EXPECT_EQ(spaced.chosen, (std::vector<std::size_t>{4, 16, 10}));
  EXPECT_FALSE(spaced.spacing_relaxed);
  EXPECT_TRUE(spaced.message.empty());
  options.min_spacing_m = 0.0;
  options.min_spacing_s = 0.35;  // time works alike
  EXPECT_EQ(ChooseImages(candidates, options).chosen, (std::vector<std::size_t>{4, 16, 10}));
}

TEST(ChooseImages, FillsWithoutSpacingOnAShortDriveAndSaysSo) {
  const std::vector<Candidate> candidates = Drive10Hz({1, 5, 3, 4});
  ChoiceOptions options;
  options.count = 3;
  const Choice choice = ChooseImages(candidates, options);
  EXPECT_EQ(choice.chosen, (std::vector<std::size_t>{1, 3, 2}));
  EXPECT_TRUE(choice.spacing_relaxed);
  EXPECT_NE(choice.message.find("too short"), std::string::npos);
}

TEST(ChooseImages, SkipsUnusableAndReportsTooFew) {
  const std::vector<Candidate> candidates = Drive10Hz({0, 0, 3, 0});
  const Choice choice = ChooseImages(candidates, ChoiceOptions{});
  EXPECT_EQ(choice.chosen, (std::vector<std::size_t>{2}));
  EXPECT_NE(choice.message.find("only 1 usable"), std::string::npos);
  EXPECT_TRUE(ChooseImages(Drive10Hz({0, 0}), ChoiceOptions{}).chosen.empty());
}

TEST(ChooseImages, RandomAblationIsSeededAndIgnoresUtility) {
  std::vector<double> utilities(50, 1.0);
  utilities[7] = 100.0;
  const std::vector<Candidate> candidates = Drive10Hz(utilities);
  ChoiceOptions options;
  options.random = true;
  const Choice a = ChooseImages(candidates, options);
  EXPECT_EQ(a.chosen.size(), 5u);
  EXPECT_EQ(std::set<std::size_t>(a.chosen.begin(), a.chosen.end()).size(), 5u);
  EXPECT_EQ(ChooseImages(candidates, options).chosen, a.chosen);
  options.seed = 2;
  EXPECT_NE(ChooseImages(candidates, options).chosen, a.chosen);
}

// The frames of the marked road (crosswalk, stop line, dashed and solid lines) outrank the frames
// of the same road without paint, all but the odd one (measured over all frames: marked
// 830-9600, the crosswalk frames above 3000, one of 25 under 880; plain 140-880; the utility
// moves by 20-30 % between two simulations of the same frame). The flag
// "too few road markings" counts voting lines, which separates less cleanly (marked 15-43,
// plain 5-16: LSD cuts the kerbs into many collinear pieces): most plain frames and the plain
// drive's selection are flagged, the marked drive's selection is not.
TEST(ImageSelection, MarkingsRankAbovePlainAsphalt) {
  SelectionOptions options;
  options.analysis.fit_plane = false;
  const ImageSelection marked = SelectImages(test::StraightDrive(), options);
  const ImageSelection plain = SelectImages(test::PlainAsphaltDrive(), options);
  double best_plain = 0.0;
  int marked_flagged = 0, plain_flagged = 0;
  for (const ImageAnalysis& a : plain.images) {
    best_plain = std::max(best_plain, a.utility);
    plain_flagged += a.few_markings;
  }
  int marked_below_plain = 0;
  for (const ImageAnalysis& a : marked.images) {
    marked_below_plain += a.utility <= best_plain;
    marked_flagged += a.few_markings;
  }
  EXPECT_LE(marked_below_plain, static_cast<int>(marked.images.size()) / 10);
  ASSERT_FALSE(marked.selected.empty());  // the best (a crosswalk frame): far above
  EXPECT_GT(marked.images[marked.selected[0]].utility, 3.0 * best_plain);
  EXPECT_LE(marked_flagged, static_cast<int>(marked.images.size()) / 4);
  EXPECT_GE(plain_flagged, static_cast<int>(plain.images.size()) * 3 / 4);
  EXPECT_TRUE(plain.few_markings);
  EXPECT_NE(plain.message.find("too few road markings"), std::string::npos);
  EXPECT_FALSE(marked.few_markings);
  // The selection from the marked drive: K images, spaced, the best first.
  ASSERT_EQ(marked.selected.size(), 5u);
  EXPECT_TRUE(std::is_sorted(marked.selected.begin(), marked.selected.end(),
                             [&](std::size_t a, std::size_t b) {
                               return marked.images[a].utility > marked.images[b].utility;
                             }));
}

}  // namespace
}  // namespace roadcalib
