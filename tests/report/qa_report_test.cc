#include "report/qa_report.h"

#include <gtest/gtest.h>

#include <fstream>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "calib/io/input_error.h"
#include "calib/io/kitti_raw.h"
#include "calib/stereo/disparity.h"
#include "render/disc_raycaster.h"
#include "render/geometry/rigid_transform.h"
#include "report/overlay.h"
#include "tests/report/browser.h"
#include "tests/test_support.h"

namespace roadcalib {
namespace {

std::string ReadText(const std::filesystem::path& file) {
  std::ifstream in(file);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

TEST(QaReport, WritesOverlaysAndAnIndexThatLinksThem) {
  DriveLoadOptions load;
  load.frames = FrameRange::Parse("0:10");
  const Drive drive = LoadKittiRawDrive(test::KittiRawDrive("0002"), load);
  const auto out = test::ScratchDir("qa_report") / "qa";
  QaOptions options;
  options.max_images = 2;
  const QaResult result =
      WriteQaReport(drive, *drive.ground_truth_T_cam_vehicle, "ground truth", options, out);
  ASSERT_EQ(result.frames.size(), 2u);
  EXPECT_EQ(result.frames[0].frame_index, 0);
  EXPECT_EQ(result.frames[1].frame_index, 9);
  EXPECT_EQ(result.scans_used, 10u);
  const std::string html = ReadText(result.index_html);
  for (const QaFrame& frame : result.frames) {
    ASSERT_EQ(frame.views.size(), 1u);
    const QaView& view = frame.views.front();
    for (const std::string& file : {view.intensity_overlay, view.depth_overlay,
                                    view.render_comparison, view.blend}) {
      const cv::Mat image = cv::imread((out / file).string());
      ASSERT_FALSE(image.empty()) << file;
      EXPECT_EQ(image.cols, 1242);
      EXPECT_NE(html.find("<a href=\"" + file + "\"><img src=\"" + file + "\""), std::string::npos) << file;
    }
    EXPECT_GT(view.rendered_pixels, 1242 * 375 / 4);  // the map covers the road and more
    EXPECT_TRUE(frame.covered);
  }
  EXPECT_EQ(html.find("id=\"uncovered\""), std::string::npos) << "a warning with every frame covered";
  EXPECT_NE(html.find("id=\"alignment\""), std::string::npos);
  EXPECT_NE(html.find("ground truth"), std::string::npos);
  for (const auto& entry : std::filesystem::directory_iterator(out)) {  // no staging left
    EXPECT_EQ(entry.path().filename().string().find(".partial"), std::string::npos) << entry.path();
  }
  EXPECT_TRUE(std::filesystem::exists(out / kOutputMarkerName));
  // Running again replaces the earlier QA output: one frame now, the other frame's files removed.
  options.max_images = 1;
  EXPECT_NO_THROW(WriteQaReport(drive, *drive.ground_truth_T_cam_vehicle, "again", options, out));
  EXPECT_NE(ReadText(out / "index.html").find("again"), std::string::npos);
  EXPECT_TRUE(std::filesystem::exists(out / result.frames[0].views[0].blend));
  EXPECT_FALSE(std::filesystem::exists(out / result.frames[1].views[0].blend));
}

// Two extrinsics side by side on the frames asked for: the truth aligns the map's paint with the
// image's better than the truth moved 0.3 m sideways and 1.5 deg in yaw; a frame the map leaves
// empty is warned of.
TEST(QaReport, ComparesTwoExtrinsicsOnTheFramesAskedFor) {
  DriveLoadOptions load;
  const Drive drive = LoadKittiRawDrive(test::KittiRawDrive("0002"), load);
  const Eigen::Isometry3d truth = *drive.ground_truth_T_cam_vehicle;
  Vector6d offset = Vector6d::Zero();
  offset[1] = 0.3;
  offset[5] = 1.5 * M_PI / 180;
  // The camera 500 m above the vehicle, looking ahead: nothing of the map lands in the image.
  Eigen::Isometry3d T_vehicle_cam_high = truth.inverse();
  T_vehicle_cam_high.translation().z() += 500.0;
  const std::vector<QaExtrinsic> extrinsics = {{truth, "truth"},
                                               {truth * FromXyzRpy(offset), "moved"}};
  const auto out_dir = test::ScratchDir("qa_compare") / "qa";
  OutputFolderOptions rule;
  rule.command = "qa";
  rule.inputs = {drive.source};
  OutputFolder out(out_dir, rule);
  QaOptions options;
  options.frames = {2, 7, 999};  // 999: not in the drive, skipped
  const QaResult result = WriteQaReport(drive, extrinsics, options, out);
  ASSERT_EQ(result.frames.size(), 2u);
  EXPECT_EQ(result.frames[0].frame_index, 2);
  EXPECT_EQ(result.frames[1].frame_index, 7);
  const std::string html = ReadText(result.index_html);
  for (const QaFrame& frame : result.frames) {
    ASSERT_EQ(frame.views.size(), 2u);
    const PaintDistance& at_truth = frame.views[0].alignment;
    const PaintDistance& moved = frame.views[1].alignment;
    ASSERT_TRUE(at_truth.Measured() && moved.Measured()) << frame.frame_index;
    EXPECT_LT(at_truth.median_px, moved.median_px) << "frame " << frame.frame_index;
    EXPECT_NE(frame.views[0].intensity_overlay, frame.views[1].intensity_overlay);
    for (const QaView& view : frame.views) {
      EXPECT_TRUE(std::filesystem::exists(out_dir / view.intensity_overlay)) << view.intensity_overlay;
    }
  }
  std::size_t flickers = 0;
  for (std::size_t at = html.find("<figure class=\"flicker\">"); at != std::string::npos;
       at = html.find("<figure class=\"flicker\">", at + 1)) {
    ++flickers;
  }
  EXPECT_EQ(flickers, 4u);
  EXPECT_NE(html.find("extrinsic B"), std::string::npos);
  // In chromium at a laptop's and a desktop's width: every picture loads, A and B side by side,
  // no horizontal scroll, no console errors.
  for (const int width : {1280, 1920}) {
    test::BrowserOptions browser;
    browser.window_width_px = width;
    const test::BrowserResult page = test::LoadPage(result.index_html, browser);
    EXPECT_TRUE(page.Ok()) << width << " px: " << page.Summary();
  }

  const auto empty_dir = test::ScratchDir("qa_uncovered") / "qa";
  OutputFolder empty_out(empty_dir, rule);
  options.frames = {2};
  const QaResult sky = WriteQaReport(drive, {{T_vehicle_cam_high.inverse(), "500 m up"}}, options, empty_out);
  ASSERT_EQ(sky.frames.size(), 1u);
  EXPECT_FALSE(sky.frames[0].covered);
  EXPECT_NE(ReadText(sky.index_html).find("id=\"uncovered\""), std::string::npos);
}

// The colour bar says what the colours mean: drawn in the top-left corner, blue at its low end
// and red at its high end, over a darkened box; without a legend the corner is the image's.
TEST(Overlay, DrawsAColourBarWhereALegendIsGiven) {
  PinholeCamera camera;
  camera.width = 640;
  camera.height = 360;
  camera.fx = camera.fy = 500;
  camera.cx = 320;
  camera.cy = 180;
  const cv::Mat grey(camera.height, camera.width, CV_8U, cv::Scalar(200));
  const std::vector<Eigen::Vector3f> points = {{0.0F, 0.0F, 10.0F}};
  const std::vector<float> values = {0.5F};
  const cv::Mat plain = DrawPointOverlay(grey, camera, points, values, OverlayOptions{});
  EXPECT_EQ(plain.at<cv::Vec3b>(5, 5), cv::Vec3b(200, 200, 200));
  OverlayOptions options;
  options.legend = "LiDAR intensity";
  const cv::Mat barred = DrawPointOverlay(grey, camera, points, values, options);
  EXPECT_LT(barred.at<cv::Vec3b>(2, 2)[0], 100) << "the box is darkened";
  // Along the bar's row: blue dominates near the left end (turbo starts dark violet), red near
  // the right end.
  const int bar = std::min(256, camera.width / 4);
  bool blue = false, red = false;
  for (int y = 0; y < 60; ++y) {
    const cv::Vec3b left = barred.at<cv::Vec3b>(y, 8 + bar / 8);
    const cv::Vec3b right = barred.at<cv::Vec3b>(y, 8 + bar - bar / 16);
    blue = blue || (left[0] > left[2] + 60);
    red = red || (right[2] > right[0] + 60);
  }
  EXPECT_TRUE(blue);
  EXPECT_TRUE(red);
  EXPECT_EQ(barred.at<cv::Vec3b>(300, 600), cv::Vec3b(200, 200, 200)) << "the rest of the image is untouched";
}

TEST(QaReport, RefusesAFolderHoldingOtherFiles) {
  const Drive drive = LoadKittiRawDrive(test::KittiRawDrive("0002"), DriveLoadOptions{});
  const auto out = test::ScratchDir("qa_refuse");
  std::ofstream(out / "precious.txt") << "keep me";
  std::ofstream(out / "index.html") << "a page of mine";  // once enough to have it all removed
  EXPECT_THROW(WriteQaReport(drive, drive.initial_T_cam_vehicle, "x", QaOptions{}, out), InputError);
  EXPECT_TRUE(std::filesystem::exists(out / "precious.txt"));
  EXPECT_EQ(ReadText(out / "index.html"), "a page of mine");
  EXPECT_FALSE(std::filesystem::exists(out / kOutputMarkerName));
}

TEST(QaReport, RefusesTheDriveItself) {
  const Drive drive = LoadKittiRawDrive(test::KittiRawDrive("0002"), DriveLoadOptions{});
  EXPECT_THROW(WriteQaReport(drive, drive.initial_T_cam_vehicle, "x", QaOptions{}, drive.source),
               InputError);
  EXPECT_FALSE(std::filesystem::exists(drive.source / "index.html"));
}

TEST(QaReport, SpreadFramesIncludesBothEnds) {
  EXPECT_EQ(SpreadFrames(51, 3), (std::vector<std::size_t>{0, 25, 50}));
  EXPECT_EQ(SpreadFrames(2, 6), (std::vector<std::size_t>{0, 1}));
  EXPECT_EQ(SpreadFrames(10, 1), (std::vector<std::size_t>{0}));
}

// Normalised information distance between the camera's grey level and the rendered LiDAR
// intensity over the pixels the map covers (lower is better aligned), computed here
// independently of roadcalib's costs.
double RenderImageInformationDistance(const cv::Mat& image, const RenderedView& view) {
  constexpr int kBins = 24;
  cv::Mat grey;
  cv::resize(image, grey, view.valid.size(), 0, 0, cv::INTER_AREA);
  Eigen::MatrixXd joint = Eigen::MatrixXd::Zero(kBins, kBins);
  double n = 0;
  for (int v = 0; v < grey.rows; ++v) {
    for (int u = 0; u < grey.cols; ++u) {
      if (!view.valid.at<uchar>(v, u)) continue;
      const int a = grey.at<uchar>(v, u) * kBins / 256;
      const int b = std::min(kBins - 1, static_cast<int>(view.intensity.at<float>(v, u) * kBins));
      joint(a, b) += 1;
      n += 1;
    }
  }
  joint /= n;
  const Eigen::VectorXd pa = joint.rowwise().sum();
  const Eigen::RowVectorXd pb = joint.colwise().sum();
  const auto entropy = [](const auto& p) {
    double h = 0;
    for (Eigen::Index i = 0; i < p.size(); ++i) {
      if (p(i) > 0) h -= p(i) * std::log(p(i));
    }
    return h;
  };
  double joint_entropy = 0;
  for (int a = 0; a < kBins; ++a) {
    for (int b = 0; b < kBins; ++b) {
      if (joint(a, b) > 0) joint_entropy -= joint(a, b) * std::log(joint(a, b));
    }
  }
  // Normalised information distance: 2 - (H(X) + H(Y)) / H(X, Y), 0 for identical images.
  return 2.0 - (entropy(pa) + entropy(pb.transpose().eval())) / joint_entropy;
}

// What the QA overlays show, measured over several frames: the accumulated map rendered with
// KITTI's calibration is nearer the images in information than when the camera is turned by
// 2 degrees or moved by 0.4 m about any axis.
void ExpectTruthAlignsBest(const std::string& drive_number, const std::vector<std::size_t>& frames) {
  const Drive drive = LoadKittiRawDrive(test::KittiRawDrive(drive_number), DriveLoadOptions{});
  std::vector<double> times;
  for (std::size_t f : frames) times.push_back(drive.frames[f].timestamp_s);
  const LocalMap map = BuildLocalMap(drive, times, LocalMapOptions{});
  const EmbreeDevice device;
  const DiscRaycaster raycaster(device, map.points);
  RenderOptions half;
  half.scale = 0.5;
  std::vector<cv::Mat> images;
  for (std::size_t f : frames) images.push_back(drive.LoadImage(drive.frames[f]));
  const auto nid_at = [&](const Eigen::Isometry3d& T_cam_vehicle) {
    double sum = 0.0;
    for (std::size_t k = 0; k < frames.size(); ++k) {
      const Eigen::Isometry3d T_cam_world =
          T_cam_vehicle * drive.trajectory.T_world_vehicle(times[k]).inverse();
      sum += RenderImageInformationDistance(images[k],
                                          raycaster.Render(drive.stereo.camera, T_cam_world, half));
    }
    return sum;
  };
  const double truth = nid_at(*drive.ground_truth_T_cam_vehicle);
  for (int axis = 0; axis < 6; ++axis) {
    for (double sign : {-1.0, 1.0}) {
      Vector6d delta = Vector6d::Zero();
      delta[axis] = sign * (axis < 3 ? 0.4 : 2.0 * M_PI / 180.0);
      EXPECT_LT(truth, nid_at(FromXyzRpy(delta) * *drive.ground_truth_T_cam_vehicle))
          << "drive " << drive_number << " axis " << axis << " sign " << sign;
    }
  }
}

// With the LiDAR cropped to the rear half no scan sees what the camera sees at its instant, yet
// the map built from the scans taken after an image covers most of the road in it.
TEST(QaReport, KittiRearCroppedMapCoversTheRoadAheadFromLaterScans) {
  DriveLoadOptions load;
  load.lidar_azimuth_deg = AzimuthRange::Parse("90:270");
  const Drive drive = LoadKittiRawDrive(test::KittiRawDrive("0009"), load);
  const StereoFrame& frame = drive.frames[10];
  const LocalMap map = BuildLocalMap(drive, {frame.timestamp_s}, LocalMapOptions{});
  const EmbreeDevice device;
  const DiscRaycaster raycaster(device, map.points);
  const Eigen::Isometry3d T_cam_world = *drive.ground_truth_T_cam_vehicle *
                                        drive.trajectory.T_world_vehicle(frame.timestamp_s).inverse();
  const RenderedView view = raycaster.Render(drive.stereo.camera, T_cam_world, RenderOptions{});
  // The bottom quarter of the image is road and parked cars.
  const cv::Rect bottom(0, 375 * 3 / 4, 1242, 375 / 4);
  EXPECT_GT(cv::countNonZero(view.valid(bottom)), 0.7 * bottom.area());  // measured 0.76
  EXPECT_GT(map.scans_used, 20u);
}

TEST(QaReport, KittiUncroppedMapAlignsWithTheImageAtTheTruth) {
  ExpectTruthAlignsBest("0002", {0, 3, 6, 9});
}

// The rear-cropped map is built only from scans taken after each image, up to 3 s later, each
// placed at its own time and de-skewed over its sweep (KITTI's scans carry no per-point time;
// the loader gives it from azimuth). Information distance over whole frames of drive 0009 (trees,
// deep shadows) is too weak a measure there, so geometry is compared: the map's depth, rendered
// by ray casting, against the depth the stereo pair measures (SGBM), as the median relative
// difference over the pixels both have between 4 and 25 m. Measured: 5.4 % at KITTI's
// calibration, lower than at any offset of 1 m or 5 degrees. Not at every offset of 0.4 m or
// 2 degrees: a lateral shift or a yaw barely changes depth on a flat road, and the map also
// depends on KITTI's IMU-to-velodyne calibration, which a single scan does not (see README).
TEST(QaReport, KittiRearCroppedMapMatchesStereoDepthAtTheTruth) {
  DriveLoadOptions load;
  load.lidar_azimuth_deg = AzimuthRange::Parse("90:270");
  const Drive drive = LoadKittiRawDrive(test::KittiRawDrive("0009"), load);
  const std::vector<std::size_t> frames = {4, 14, 24};
  std::vector<double> times;
  std::vector<cv::Mat> stereo_depth;
  for (std::size_t f : frames) {
    const StereoFrame& frame = drive.frames[f];
    times.push_back(frame.timestamp_s);
    const cv::Mat disparity = ComputeDisparity(drive.LoadImage(frame), drive.LoadImage(frame, true),
                                               drive.stereo.PartnerIsRight(), DisparityOptions{});
    cv::Mat depth(disparity.size(), CV_32F, cv::Scalar(0));
    for (int v = 0; v < depth.rows; ++v) {
      for (int u = 0; u < depth.cols; ++u) {
        const float d = disparity.at<float>(v, u);
        if (d > 0) depth.at<float>(v, u) = static_cast<float>(drive.stereo.DepthFromDisparity(d));
      }
    }
    stereo_depth.push_back(depth);
  }
  const LocalMap map = BuildLocalMap(drive, times, LocalMapOptions{});
  const EmbreeDevice device;
  const DiscRaycaster raycaster(device, map.points);
  const auto depth_error_at = [&](const Eigen::Isometry3d& T_cam_vehicle) {
    std::vector<float> relative;
    for (std::size_t k = 0; k < frames.size(); ++k) {
      const Eigen::Isometry3d T_cam_world =
          T_cam_vehicle * drive.trajectory.T_world_vehicle(times[k]).inverse();
      const RenderedView view = raycaster.Render(drive.stereo.camera, T_cam_world, RenderOptions{});
      for (int v = 0; v < view.valid.rows; ++v) {
        for (int u = 0; u < view.valid.cols; ++u) {
          const float stereo = stereo_depth[k].at<float>(v, u);
          if (!view.valid.at<uchar>(v, u) || stereo < 4.0F || stereo > 25.0F) continue;
          relative.push_back(std::abs(view.depth_m.at<float>(v, u) - stereo) / stereo);
        }
      }
    }
    std::nth_element(relative.begin(), relative.begin() + relative.size() / 2, relative.end());
    return relative[relative.size() / 2];
  };
  const double truth = depth_error_at(*drive.ground_truth_T_cam_vehicle);
  EXPECT_LT(truth, 0.06);
  for (int axis = 0; axis < 6; ++axis) {
    for (double sign : {-1.0, 1.0}) {
      Vector6d delta = Vector6d::Zero();
      delta[axis] = sign * (axis < 3 ? 1.0 : 5.0 * M_PI / 180.0);
      EXPECT_LT(truth, depth_error_at(FromXyzRpy(delta) * *drive.ground_truth_T_cam_vehicle))
          << "axis " << axis << " sign " << sign;
    }
  }
}

}  // namespace
}  // namespace roadcalib
