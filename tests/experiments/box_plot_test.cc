// The box plot of report/plots (Fig. 9's style): its statistics and its PNG.
#include "report/plots/box_plot.h"

#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgcodecs.hpp>

#include "tests/test_support.h"

namespace roadcalib::plots {
namespace {

TEST(BoxPlot, StatisticsOfKnownValues) {
  // 1..9 and an outlier: quartiles by linear interpolation over 10 values.
  const BoxStatistics s = ComputeBoxStatistics({5, 1, 9, 3, 7, 2, 8, 4, 6, 40});
  EXPECT_DOUBLE_EQ(s.median, 5.5);
  EXPECT_DOUBLE_EQ(s.q1, 3.25);
  EXPECT_DOUBLE_EQ(s.q3, 7.75);
  EXPECT_DOUBLE_EQ(s.whisker_low, 1.0);
  EXPECT_DOUBLE_EQ(s.whisker_high, 9.0);
  ASSERT_EQ(s.outliers.size(), 1u);
  EXPECT_DOUBLE_EQ(s.outliers[0], 40.0);
  const BoxStatistics one = ComputeBoxStatistics({2.5});
  EXPECT_DOUBLE_EQ(one.q1, 2.5);
  EXPECT_DOUBLE_EQ(one.q3, 2.5);
  EXPECT_THROW(ComputeBoxStatistics({}), std::invalid_argument);
}

TEST(BoxPlot, OneFarOutlierAsksForALogarithmicAxis) {
  BoxPlot plot;
  plot.groups = {{"1", {0.010, 0.012, 0.014, 0.011}}, {"2", {0.004, 0.005, 0.006, 0.005}}};
  EXPECT_FALSE(OutliersDwarfTheBoxes(plot));
  plot.groups[1].values.push_back(0.30);  // one run 30 cm off, an outlier of group 2
  EXPECT_TRUE(OutliersDwarfTheBoxes(plot));
  plot.groups[1].values.back() = 0.08;  // an outlier, but under 20 times the lower box's top
  EXPECT_FALSE(OutliersDwarfTheBoxes(plot));
  plot.groups[1].values.back() = 0.30;
  plot.groups[0].values.push_back(0.0);  // an exact zero cannot go on a logarithmic axis
  EXPECT_FALSE(OutliersDwarfTheBoxes(plot));
}

TEST(BoxPlot, AGroupFarAboveTheOthersAsksForALogarithmicAxis) {
  BoxPlot plot;
  // An ablation: the default within a centimetre, a cost alone 15 to 40 cm off, no outliers.
  plot.groups = {{"all", {0.002, 0.004, 0.005, 0.006}}, {"edge", {0.15, 0.22, 0.30, 0.40}}};
  EXPECT_TRUE(OutliersDwarfTheBoxes(plot));
  plot.groups[1].values = {0.02, 0.03, 0.04, 0.05};  // within ten times: both boxes readable
  EXPECT_FALSE(OutliersDwarfTheBoxes(plot));
}

TEST(BoxPlot, ProblemsNameTheGroup) {
  BoxPlot plot;
  EXPECT_NE(plot.Problem().find("groups is empty"), std::string::npos);
  plot.groups = {{"a", {1.0}}, {"b", {}}};
  EXPECT_NE(plot.Problem().find("groups[1] (b): values is empty"), std::string::npos);
  plot.groups[1].values = {NAN};
  EXPECT_NE(plot.Problem().find("NaN"), std::string::npos);
  plot.groups[1].values = {0.0};
  plot.log_y = true;
  EXPECT_NE(plot.Problem().find("log_y"), std::string::npos);
  EXPECT_THROW(WriteBoxPlot(plot, roadcalib::test::ScratchDir("box_plot_bad") / "b.png"),
               std::invalid_argument);
}

TEST(BoxPlot, WritesAPngOfTheSizeAskedWithTheRedMedian) {
  BoxPlot plot;
  plot.title = "errors";
  plot.x_label = "number of images";
  plot.y_label = "translation error [m]";
  plot.groups = {{"1", {0.1, 0.2, 0.15, 0.5}}, {"2", {0.05, 0.06, 0.04}}, {"3", {0.02, 0.03}}};
  plot.width_px = 500;
  plot.height_px = 300;
  const auto png = roadcalib::test::ScratchDir("box_plot") / "box.png";
  WriteBoxPlot(plot, png);
  const cv::Mat image = cv::imread(png.string(), cv::IMREAD_COLOR);
  ASSERT_FALSE(image.empty());
  EXPECT_EQ(image.cols, 500);
  EXPECT_EQ(image.rows, 300);
  int red = 0;
  for (int y = 0; y < image.rows; ++y) {
    for (int x = 0; x < image.cols; ++x) {
      const cv::Vec3b bgr = image.at<cv::Vec3b>(y, x);
      red += bgr[2] > 180 && bgr[1] < 80 && bgr[0] < 80 ? 1 : 0;
    }
  }
  EXPECT_GT(red, 20);  // three median lines
}

}  // namespace
}  // namespace roadcalib::plots
