#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <random>
#include <stdexcept>
#include <utility>

#include "report/plots/gl_interpose.h"
#include "report/plots/line_plot.h"
#include "report/plots/map_view.h"
#include "report/plots/offscreen_context.h"
#include "tests/test_support.h"

namespace roadcalib::plots {
namespace {

// The first two palette colours (Okabe-Ito blue and vermillion) in OpenCV's BGR order.
const cv::Vec3b kBlue(178, 114, 0);
const cv::Vec3b kVermillion(0, 94, 213);

int CountNear(const cv::Mat& bgr, const cv::Vec3b& color, int tolerance = 40) {
  int count = 0;
  for (int y = 0; y < bgr.rows; ++y) {
    for (int x = 0; x < bgr.cols; ++x) {
      const cv::Vec3b p = bgr.at<cv::Vec3b>(y, x);
      if (std::abs(p[0] - color[0]) + std::abs(p[1] - color[1]) + std::abs(p[2] - color[2]) <=
          tolerance) {
        ++count;
      }
    }
  }
  return count;
}

double GreyStdDev(const cv::Mat& bgr) {
  cv::Scalar mean, stddev;
  cv::meanStdDev(bgr, mean, stddev);
  return (stddev[0] + stddev[1] + stddev[2]) / 3.0;
}

// A cost curve as in the paper's Fig. 8: two costs against the offset of one parameter.
LinePlot CostCurve(const std::string& parameter, double half_range) {
  LinePlot plot;
  plot.title = "Cost against " + parameter;
  plot.x_label = "offset of " + parameter;
  plot.y_label = "normalised cost";
  Series ncc{"NCC", {}, {}, {}, 2.0, false};
  Series edges{"edge distance", {}, {}, {}, 2.0, false};
  for (int i = -30; i <= 30; ++i) {
    const double x = half_range * i / 30.0;
    ncc.x.push_back(x);
    ncc.y.push_back(1.0 - std::exp(-std::pow(x / (0.4 * half_range), 2)));
    edges.x.push_back(x);
    edges.y.push_back(0.2 + 0.6 * std::abs(x) / half_range);
  }
  plot.series = {ncc, edges};
  plot.marker_x = 0.0;
  plot.marker_label = "optimum";
  plot.legend_position = LegendPosition::kTopCenter;
  return plot;
}

// A road strip of points, 80 m x 20 m, with bright lane markings, a trajectory down the middle
// and two cameras looking forward along it.
MapView RoadScene(int points) {
  MapView view;
  std::uniform_real_distribution<double> along(0.0, 80.0), across(-10.0, 10.0), noise(-0.02, 0.02);
  view.points_world.resize(3, points);
  view.point_values.resize(points);
  auto& random = test::Random();
  for (int i = 0; i < points; ++i) {
    const double x = along(random), y = across(random);
    const bool marking = std::abs(std::abs(y) - 3.5) < 0.15 || std::abs(y) < 0.1;
    const bool kerb = std::abs(y) > 8.0;
    view.points_world.col(i) = Eigen::Vector3d(x, y, (kerb ? 0.15 : 0.0) + noise(random));
    view.point_values[i] =
        marking ? 200.0 + noise(random) : (kerb ? 60.0 : 20.0) + 300 * noise(random);
  }
  view.trajectory_world.resize(3, 81);
  for (int i = 0; i <= 80; ++i)
    view.trajectory_world.col(i) = Eigen::Vector3d(i, 0.3 * std::sin(i / 15.0), 1.6);
  for (double x : {10.0, 40.0, 70.0}) {
    Frustum& f = view.frusta.emplace_back();
    // cam: z forward along world x, x right along world -y, y down along world -z.
    Eigen::Matrix3d R;
    R.col(0) = -Eigen::Vector3d::UnitY();
    R.col(1) = -Eigen::Vector3d::UnitZ();
    R.col(2) = Eigen::Vector3d::UnitX();
    f.T_world_cam.topLeftCorner<3, 3>() = R;
    f.T_world_cam.topRightCorner<3, 1>() = Eigen::Vector3d(x, 0.0, 1.6);
    f.fx = f.fy = 720.0;
    f.cx = 620.0;
    f.cy = 187.0;
    f.width_px = 1240;
    f.height_px = 375;
    f.depth_m = 4.0;
  }
  view.title = "Map (intensity), trajectory and camera frusta";
  return view;
}

TEST(LinePlot, WritesAChartOfTheRequestedSizeWithItsSeriesInColour) {
  const auto png = test::ScratchDir("plots_line") / "cost_tx.png";
  LinePlot plot = CostCurve("tx [m]", 0.3);
  plot.width_px = 700;
  plot.height_px = 450;
  WriteLinePlot(plot, png);
  const cv::Mat image = cv::imread(png.string(), cv::IMREAD_COLOR);
  ASSERT_FALSE(image.empty()) << png;
  EXPECT_EQ(image.cols, 700);
  EXPECT_EQ(image.rows, 450);
  EXPECT_GT(GreyStdDev(image), 5.0) << "uniform image";
  // Each curve is about 600 px long and 2 px wide: hundreds of pixels of its colour.
  EXPECT_GT(CountNear(image, kBlue), 300);
  EXPECT_GT(CountNear(image, kVermillion), 300);
  // Mostly white background: not black.
  EXPECT_GT(cv::mean(image)[0], 180.0);
  EXPECT_GT(OffscreenContext::LoaderNamesAnswered(), 100) << "GLEW bypassed the interposed loader";
}

TEST(LinePlot, OneContextServesManyPlotsWithIdenticalResults) {
  const auto dir = test::ScratchDir("plots_repeat");
  const LinePlot plot = CostCurve("roll [deg]", 3.0);
  WriteLinePlot(plot, dir / "first.png");
  WriteMapView(RoadScene(2000), dir / "between.png");  // other sizes and GL state in between
  LinePlot other = CostCurve("yaw [deg]", 3.0);
  other.width_px = 300;
  other.height_px = 200;
  WriteLinePlot(other, dir / "small.png");
  WriteLinePlot(plot, dir / "second.png");
  const cv::Mat first = cv::imread((dir / "first.png").string());
  const cv::Mat second = cv::imread((dir / "second.png").string());
  ASSERT_FALSE(first.empty());
  ASSERT_EQ(first.size(), second.size());
  EXPECT_EQ(cv::norm(first, second, cv::NORM_INF), 0.0);
  EXPECT_EQ(cv::imread((dir / "small.png").string()).cols, 300);
}

TEST(LinePlot, ConvergencePlotWithLogAxisAndMarkers) {
  const auto png = test::ScratchDir("plots_convergence") / "convergence.png";
  LinePlot plot;
  plot.title = "Convergence";
  plot.x_label = "evaluation";
  plot.y_label = "cost";
  plot.log_y = true;
  Series cost{"best cost", {}, {}, {}, 2.0, true};
  for (int i = 0; i < 40; ++i) {
    cost.x.push_back(i);
    cost.y.push_back(0.05 + std::exp(-i / 6.0));
  }
  plot.series = {cost};
  WriteLinePlot(plot, png);
  const cv::Mat image = cv::imread(png.string());
  ASSERT_FALSE(image.empty());
  EXPECT_GT(CountNear(image, kBlue), 300);
  // The curve falls from 1.05 to 0.05 on the log axis: it reaches the plot's lower third and
  // its upper part (VTK 9.1 needs a second render for a log axis; a single one misplaces it).
  const int third = image.rows / 3;
  EXPECT_GT(CountNear(image.rowRange(2 * third, image.rows - 30), kBlue), 20);
  EXPECT_GT(CountNear(image.rowRange(0, third), kBlue), 20);
}

// A basin's success rate, falling from 1 to 0.9 over 0.1 to 1 m, on a fixed 0..1.05 axis.
LinePlot SuccessRate() {
  LinePlot plot;
  plot.title = "Success rate";
  plot.x_label = "initial offset [m]";
  plot.y_label = "rate";
  plot.show_legend = false;
  plot.series = {Series{"rate", {0.1, 0.5, 1.0}, {1.0, 0.95, 0.9}, {}, 2.0, true}};
  plot.y_range = std::make_pair(0.0, 1.05);
  return plot;
}

TEST(LinePlot, AFixedYRangeHoldsTheAxisWhateverTheData) {
  // A success rate between 0.9 and 1: fitted, the curve would span the plot's whole height; on a
  // fixed 0..1.05 axis it stays in the top part and the lower half is empty.
  const auto png = test::ScratchDir("plots_y_range") / "rate.png";
  const LinePlot plot = SuccessRate();
  WriteLinePlot(plot, png);
  const cv::Mat image = cv::imread(png.string());
  ASSERT_FALSE(image.empty());
  const int half = image.rows / 2;
  EXPECT_GT(CountNear(image.rowRange(0, image.rows / 3), kBlue), 300);
  EXPECT_EQ(CountNear(image.rowRange(half, image.rows), kBlue), 0);

  LinePlot outside = plot;
  outside.series[0].y[1] = 1.2;
  EXPECT_NE(outside.Problem().find("outside y_range"), std::string::npos) << outside.Problem();
  LinePlot reversed = plot;
  reversed.y_range = std::make_pair(1.0, 0.0);
  EXPECT_NE(reversed.Problem().find("low < high"), std::string::npos) << reversed.Problem();
  EXPECT_THROW(WriteLinePlot(reversed, png), std::invalid_argument);
}

TEST(LinePlot, AFixedXRangeLeavesAMarginBesideTheLastPoint) {
  // The basin's success rate from 0.1 to 1 m: fitted, the last marker sits on the right frame;
  // on a 0..1.1 axis the plot's right columns are empty.
  const auto png = test::ScratchDir("plots_x_range") / "rate.png";
  LinePlot plot = SuccessRate();
  WriteLinePlot(plot, png);
  const cv::Mat fitted = cv::imread(png.string());
  ASSERT_FALSE(fitted.empty());
  EXPECT_GT(CountNear(fitted.colRange(fitted.cols - 40, fitted.cols), kBlue), 0);
  plot.x_range = std::make_pair(0.0, 1.1);
  WriteLinePlot(plot, png);
  const cv::Mat margin = cv::imread(png.string());
  ASSERT_FALSE(margin.empty());
  EXPECT_EQ(CountNear(margin.colRange(margin.cols - 40, margin.cols), kBlue), 0);
  EXPECT_GT(CountNear(margin, kBlue), 300);

  LinePlot outside = plot;
  outside.series[0].x[2] = 1.2;
  EXPECT_NE(outside.Problem().find("outside x_range"), std::string::npos) << outside.Problem();
  LinePlot reversed = plot;
  reversed.x_range = std::make_pair(1.0, 0.0);
  EXPECT_NE(reversed.Problem().find("x_range must be finite with low < high"), std::string::npos)
      << reversed.Problem();
}

// The basin run for one offset size: its success-rate curve has one point, drawn as a dot.
TEST(LinePlot, ASeriesOfOnePointIsDrawnAsItsMarker) {
  const auto png = test::ScratchDir("plots_one_point") / "rate.png";
  LinePlot plot;
  plot.x_label = "initial offset [m]";
  plot.y_label = "rate";
  plot.show_legend = false;
  plot.series = {Series{"rate", {0.5}, {0.8}, {}, 2.0, false}};
  plot.y_range = std::make_pair(0.0, 1.05);
  WriteLinePlot(plot, png);
  const cv::Mat image = cv::imread(png.string());
  ASSERT_FALSE(image.empty());
  const int dot = CountNear(image, kBlue);
  EXPECT_GT(dot, 80);   // a dot found at a glance (14 px across), not a speck
  EXPECT_LT(dot, 300);  // a dot, not a line across the plot
  EXPECT_EQ(CountNear(image.rowRange(image.rows / 2, image.rows), kBlue), 0);  // at 0.8
}

TEST(PlotGrid, LaysSixParametersOutTwoByThree) {
  const auto png = test::ScratchDir("plots_grid") / "cost_curves.png";
  std::vector<LinePlot> plots;
  for (const char* p : {"tx [m]", "ty [m]", "tz [m]"}) plots.push_back(CostCurve(p, 0.3));
  for (const char* p : {"roll [deg]", "pitch [deg]", "yaw [deg]"})
    plots.push_back(CostCurve(p, 3.0));
  for (auto& plot : plots) {
    plot.width_px = 440;
    plot.height_px = 300;
  }
  WritePlotGrid(plots, 3, png);
  const cv::Mat image = cv::imread(png.string());
  ASSERT_FALSE(image.empty());
  EXPECT_EQ(image.cols, 3 * 440);
  EXPECT_EQ(image.rows, 2 * 300);
  for (int row = 0; row < 2; ++row) {
    for (int column = 0; column < 3; ++column) {
      const cv::Mat cell = image(cv::Rect(column * 440, row * 300, 440, 300));
      EXPECT_GT(CountNear(cell, kBlue), 150) << "cell " << row << "," << column;
      EXPECT_GT(CountNear(cell, kVermillion), 150) << "cell " << row << "," << column;
    }
  }
  plots[4].width_px = 500;
  EXPECT_THROW(WritePlotGrid(plots, 3, png), std::invalid_argument);
}

TEST(MapView, DrawsPointsTrajectoryAndFrustaFramed) {
  const auto png = test::ScratchDir("plots_map") / "map.png";
  MapView view = RoadScene(200000);
  // Far from the origin, as UTM coordinates are: drawn relative to the data.
  const Eigen::Vector3d offset(456000.0, 5430000.0, 120.0);
  view.points_world.colwise() += offset;
  view.trajectory_world.colwise() += offset;
  for (auto& f : view.frusta) f.T_world_cam.topRightCorner<3, 1>() += offset;
  WriteMapView(view, png);
  const cv::Mat image = cv::imread(png.string());
  ASSERT_FALSE(image.empty());
  EXPECT_EQ(image.cols, view.width_px);
  EXPECT_EQ(image.rows, view.height_px);
  const cv::Vec3b background(41, 36, 33);  // SetBackground(0.13, 0.14, 0.16) in BGR
  const int pixels = image.rows * image.cols;
  const int drawn = pixels - CountNear(image, background, 12);
  // The strip fills a good part of the frame, but does not spill over it (framed).
  EXPECT_GT(drawn, pixels / 4);
  EXPECT_LT(drawn, pixels * 19 / 20);
  EXPECT_GT(CountNear(image, cv::Vec3b(37, 231, 253), 60), 200) << "no bright lane markings";
  EXPECT_GT(CountNear(image, cv::Vec3b(51, 64, 255), 40), 200) << "no trajectory";
  EXPECT_GT(CountNear(image, cv::Vec3b(255, 255, 255), 30), 50) << "no frustum";
  // The border rows are background: the data is framed, not cut.
  const cv::Mat top = image.rowRange(0, 3), bottom = image.rowRange(image.rows - 3, image.rows);
  EXPECT_GT(CountNear(top, background, 12), top.rows * top.cols * 9 / 10);
  EXPECT_GT(CountNear(bottom, background, 12), bottom.rows * bottom.cols * 9 / 10);
}

TEST(MapView, WritesJpegWhenTheNameSaysSo) {
  // A rendered point cloud is a photograph: as JPEG it looks the same and weighs less.
  const auto dir = test::ScratchDir("plots_map_jpeg");
  MapView view = RoadScene(100000);
  WriteMapView(view, dir / "map.png");
  view.jpeg_quality = 80;
  WriteMapView(view, dir / "map.jpg");
  std::ifstream jpeg(dir / "map.jpg", std::ios::binary);
  unsigned char magic[3] = {};
  jpeg.read(reinterpret_cast<char*>(magic), 3);
  EXPECT_TRUE(magic[0] == 0xFF && magic[1] == 0xD8 && magic[2] == 0xFF) << "not a JPEG";
  const cv::Mat png = cv::imread((dir / "map.png").string());
  const cv::Mat jpg = cv::imread((dir / "map.jpg").string());
  ASSERT_EQ(jpg.size(), png.size());
  cv::Mat difference;
  cv::absdiff(png, jpg, difference);
  EXPECT_LT(cv::mean(difference)[0], 6.0) << "the JPEG does not show the same picture";
  EXPECT_LT(std::filesystem::file_size(dir / "map.jpg"), std::filesystem::file_size(dir / "map.png"));
  view.jpeg_quality = 0;
  EXPECT_THROW(WriteMapView(view, dir / "bad.jpg"), std::invalid_argument);
}

TEST(MapView, SubsamplesToMaxPoints) {
  const auto dir = test::ScratchDir("plots_map_subsample");
  MapView view = RoadScene(20000);
  view.max_points = 500;
  view.frusta.clear();
  view.trajectory_world.resize(3, 0);
  WriteMapView(view, dir / "sparse.png");
  view.max_points = 20000;
  WriteMapView(view, dir / "dense.png");
  const cv::Vec3b background(41, 36, 33);
  const int sparse = CountNear(cv::imread((dir / "sparse.png").string()), background, 12);
  const int dense = CountNear(cv::imread((dir / "dense.png").string()), background, 12);
  EXPECT_GT(sparse, dense) << "fewer points should leave more background";
}

TEST(PlotInput, BadInputThrowsNamingTheField) {
  const auto dir = test::ScratchDir("plots_bad");
  LinePlot plot = CostCurve("tz [m]", 0.3);
  plot.series[1].y.pop_back();
  try {
    WriteLinePlot(plot, dir / "bad.png");
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("series[1] (edge distance)"), std::string::npos)
        << e.what();
  }
  LinePlot empty;
  EXPECT_FALSE(empty.Check());
  LinePlot tiny = CostCurve("tz [m]", 0.3);
  tiny.width_px = 0;
  EXPECT_THROW(WriteLinePlot(tiny, dir / "tiny.png"), std::invalid_argument);
  LinePlot log = CostCurve("tz [m]", 0.3);
  log.log_y = true;  // the curves touch 0
  EXPECT_THROW(WriteLinePlot(log, dir / "log.png"), std::invalid_argument);
  EXPECT_THROW(WriteMapView(MapView{}, dir / "nothing.png"), std::invalid_argument);
  MapView mismatched = RoadScene(100);
  mismatched.point_values.pop_back();
  EXPECT_THROW(WriteMapView(mismatched, dir / "m.png"), std::invalid_argument);
  // A folder that does not exist: a clear runtime error naming the file, nothing half-written.
  try {
    WriteLinePlot(CostCurve("tz [m]", 0.3), dir / "no_such_folder" / "plot.png");
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("no_such_folder"), std::string::npos) << e.what();
  }
}

TEST(OffscreenContext, ReportsAWorkingGlAndServesPlotsBesideTheSharedOne) {
  OffscreenContext own;
  EXPECT_FALSE(own.GlVersion().empty());
  EXPECT_GE(std::stod(own.GlVersion()), 3.2) << own.GlVersion();
  EXPECT_GE(own.MaxImageSide(), 4096);
  const auto png = test::ScratchDir("plots_own_context") / "plot.png";
  WriteLinePlot(CostCurve("ty [m]", 0.3), png, own);
  EXPECT_GT(CountNear(cv::imread(png.string()), kBlue), 300);
  LinePlot huge = CostCurve("ty [m]", 0.3);
  huge.width_px = 8192;
  huge.height_px = 8192;
  if (own.MaxImageSide() < 8192) {
    EXPECT_THROW(WriteLinePlot(huge, png, own), std::invalid_argument);
  }
}

TEST(OffscreenContext, DiagnosesTheSilentFailureModes) {
  // The start-up check of a process that links wrongly (it cannot be provoked in this one).
  EXPECT_EQ(internal::DiagnoseGlSetup(true, true, "4.5 (Core Profile) Mesa 22.3.6"), "");
  const std::string black = internal::DiagnoseGlSetup(true, true, nullptr);
  EXPECT_NE(black.find("libOSMesa must come before"), std::string::npos) << black;
  const std::string crash = internal::DiagnoseGlSetup(false, true, "4.5");
  EXPECT_NE(crash.find("glXGetProcAddressARB"), std::string::npos) << crash;
  EXPECT_NE(crash.find("roadcalib_enable_offscreen_gl"), std::string::npos) << crash;
  // And this process is linked right.
  EXPECT_TRUE(internal::LoaderInterposed());
  EXPECT_TRUE(internal::GlewInitInterposed());
}

// Timings for the report (not asserted): --gtest_also_run_disabled_tests --gtest_filter=*Timing*
}  // namespace
}  // namespace roadcalib::plots
