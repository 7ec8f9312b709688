// The entry points on KITTI (plane height, ranking of drive 0002 against 0009, the right
// camera) and on bad input.
#include "calib/stereo/stereo_analysis.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <opencv2/imgcodecs.hpp>

#include "calib/io/input_error.h"
#include "calib/io/kitti_raw.h"
#include "tests/calib/stereo/stereo_fixtures.h"
#include "tests/test_support.h"

namespace roadcalib {
namespace {

double Median(std::vector<double> values) {
  std::nth_element(values.begin(), values.begin() + values.size() / 2, values.end());
  return values[values.size() / 2];
}

// KITTI's cameras are mounted 1.65 m above the road (the KITTI setup); every frame of 0002
// gives d within 7 cm of it and the median within 4 cm (measured 1.62-1.64, median 1.633; the
// car's suspension and the road's camber move it by a few cm). n is nearly -y of the camera.
TEST(StereoAnalysis, KittiRoadPlaneIsTheCameraHeight) {
  for (int camera : {0, 1}) {
    DriveLoadOptions load;
    load.camera = camera;
    const Drive drive = LoadKittiRawDrive(test::KittiRawDrive("0002"), load);
    SelectionOptions options;
    const ImageSelection selection = SelectImages(drive, options);
    std::vector<double> heights;
    for (const ImageAnalysis& a : selection.images) {
      ASSERT_TRUE(a.plane.found) << "camera " << camera << " frame " << a.frame_index;
      EXPECT_NEAR(a.plane.distance_m, 1.65, 0.07) << "camera " << camera << " frame " << a.frame_index;
      EXPECT_LT(a.plane.normal.y(), -0.99);
      EXPECT_TRUE(a.vanishing.found);
      heights.push_back(a.plane.distance_m);
    }
    EXPECT_NEAR(Median(heights), 1.65, 0.04) << "camera " << camera;
    EXPECT_EQ(selection.selected.size(), 5u);
  }
}

// Drive 0002 (dashed lane lines, tram tracks) against 0009 (residential, almost no markings):
// the five best of the two drives together all come from 0002, and its median utility is more
// than twice 0009's (measured about 2850 against 700).
TEST(StereoAnalysis, KittiMarkedDriveRanksAboveUnmarkedDrive) {
  SelectionOptions options;
  options.analysis.fit_plane = false;
  const ImageSelection marked =
      SelectImages(LoadKittiRawDrive(test::KittiRawDrive("0002"), {}), options);
  const ImageSelection plain =
      SelectImages(LoadKittiRawDrive(test::KittiRawDrive("0009"), {}), options);
  std::vector<std::pair<double, bool>> all;  // utility, from 0002
  std::vector<double> marked_utilities, plain_utilities;
  for (const ImageAnalysis& a : marked.images) {
    all.emplace_back(a.utility, true);
    marked_utilities.push_back(a.utility);
  }
  for (const ImageAnalysis& a : plain.images) {
    all.emplace_back(a.utility, false);
    plain_utilities.push_back(a.utility);
  }
  std::sort(all.rbegin(), all.rend());
  for (int i = 0; i < 5; ++i) EXPECT_TRUE(all[i].second) << "rank " << i << ": " << all[i].first;
  EXPECT_GT(Median(marked_utilities), 2.0 * Median(plain_utilities));
  int flagged = 0;
  for (const ImageAnalysis& a : plain.images) flagged += a.few_markings;
  EXPECT_GT(flagged, static_cast<int>(plain.images.size()) / 2);
}

TEST(StereoAnalysis, ImagesWithoutRoadGiveAResult) {
  const Drive& drive = test::StraightDrive();
  const cv::Size size(drive.stereo.camera.width, drive.stereo.camera.height);
  const cv::Mat flat(size, CV_8U, cv::Scalar(128));  // no texture: no disparity
  const ImageAnalysis analysis =
      AnalyseStereoPair(flat, flat, drive.stereo, StereoAnalysisOptions{});
  EXPECT_FALSE(analysis.road_found);
  EXPECT_FALSE(analysis.IsUsable());
  EXPECT_NE(analysis.message.find("no road"), std::string::npos) << analysis.message;
  EXPECT_THROW(AnalyseStereoPair(flat, cv::Mat(10, 10, CV_8U), drive.stereo, {}),
               std::invalid_argument);
}

TEST(StereoAnalysis, UnreadablePartnerImagesAreNamed) {
  Drive drive = test::StraightDrive();
  const std::filesystem::path small = test::ScratchDir("stereo_bad_partner") / "small.png";
  cv::imwrite(small.string(), cv::Mat(20, 30, CV_8U, cv::Scalar(0)));
  drive.frames[0].partner_image = "/no/such/partner.png";
  drive.frames[1].partner_image = small;
  try {
    AnalyseImage(drive, drive.frames[0], {});
    FAIL() << "no InputError";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("/no/such/partner.png"), std::string::npos);
  }
  EXPECT_THROW(AnalyseImage(drive, drive.frames[1], {}), InputError);

  SelectionOptions options;
  options.analysis.fit_plane = false;
  options.frame_step = 4;  // frames 0, 4, 8, ...: one of them broken
  const ImageSelection selection = SelectImages(drive, options);
  EXPECT_FALSE(selection.images[0].IsUsable());
  EXPECT_NE(selection.images[0].message.find("partner.png"), std::string::npos);
  EXPECT_NE(selection.message.find("1 frames could not be read"), std::string::npos);
  EXPECT_TRUE(selection.IsUsable());

  for (StereoFrame& frame : drive.frames) frame.partner_image = small;
  EXPECT_THROW(SelectImages(drive, options), InputError);
}

}  // namespace
}  // namespace roadcalib
