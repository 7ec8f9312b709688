#include "calib/stereo/stereo_motion.h"

#include <tbb/parallel_for.h>

#include <mutex>
#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/video/tracking.hpp>
#include <stdexcept>

namespace roadcalib {

bool StereoMotionOptions::Check() const {
  return frame_gap >= 1 && frame_step >= 1 && max_corners > 0 && corner_quality > 0 &&
         corner_quality < 1 && min_corner_distance_px >= 0 && flow_window_px >= 3 &&
         flow_levels >= 0 && max_round_trip_px > 0 && min_disparity_px > 0 &&
         ransac_reprojection_px > 0 && ransac_iterations > 0 && min_inliers >= 6 &&
         disparity.Check();
}

namespace {

// Corners of `first` followed into `second` and back; keeps those whose round trip closes.
void FollowCorners(const cv::Mat& first, const cv::Mat& second,
                   const StereoMotionOptions& options, std::vector<cv::Point2f>* from,
                   std::vector<cv::Point2f>* to) {
  std::vector<cv::Point2f> corners;
  cv::goodFeaturesToTrack(first, corners, options.max_corners, options.corner_quality,
                          options.min_corner_distance_px);
  if (corners.empty()) return;
  const cv::Size window(options.flow_window_px, options.flow_window_px);
  std::vector<cv::Point2f> forward, back;
  std::vector<unsigned char> forward_ok, back_ok;
  std::vector<float> error;
  cv::calcOpticalFlowPyrLK(first, second, corners, forward, forward_ok, error, window,
                           options.flow_levels);
  cv::calcOpticalFlowPyrLK(second, first, forward, back, back_ok, error, window,
                           options.flow_levels);
  for (std::size_t i = 0; i < corners.size(); ++i) {
    if (forward_ok[i] && back_ok[i] && cv::norm(back[i] - corners[i]) < options.max_round_trip_px) {
      from->push_back(corners[i]);
      to->push_back(forward[i]);
    }
  }
}

}  // namespace

std::optional<StereoMotion> EstimateStereoMotion(const cv::Mat& first,
                                                 const cv::Mat& first_disparity,
                                                 const cv::Mat& second, const StereoRig& rig,
                                                 const StereoMotionOptions& options) {
  if (!options.Check()) throw std::invalid_argument("EstimateStereoMotion: invalid options");
  if (first.type() != CV_8UC1 || second.type() != CV_8UC1 || first.size() != second.size() ||
      first_disparity.size() != first.size() || first_disparity.type() != CV_32F) {
    throw std::invalid_argument("EstimateStereoMotion: two 8-bit grey images of one size needed");
  }
  std::vector<cv::Point2f> from, to;
  FollowCorners(first, second, options, &from, &to);
  const PinholeCamera& camera = rig.camera;
  std::vector<cv::Point3f> points;
  std::vector<cv::Point2f> seen;
  for (std::size_t i = 0; i < from.size(); ++i) {
    const int u = cvRound(from[i].x), v = cvRound(from[i].y);
    if (u < 0 || v < 0 || u >= first.cols || v >= first.rows) continue;
    const float disparity = first_disparity.at<float>(v, u);
    if (!(disparity >= options.min_disparity_px)) continue;
    const double z = rig.DepthFromDisparity(disparity);
    points.emplace_back(static_cast<float>((from[i].x - camera.cx) * z / camera.fx),
                        static_cast<float>((from[i].y - camera.cy) * z / camera.fy),
                        static_cast<float>(z));
    seen.push_back(to[i]);
  }
  if (static_cast<int>(points.size()) < options.min_inliers) return std::nullopt;
  const cv::Matx33d K(camera.fx, 0, camera.cx, 0, camera.fy, camera.cy, 0, 0, 1);
  cv::Mat rvec, tvec;
  std::vector<int> inliers;
  if (!cv::solvePnPRansac(points, seen, K, cv::noArray(), rvec, tvec, false,
                          options.ransac_iterations, options.ransac_reprojection_px, 0.99,
                          inliers, cv::SOLVEPNP_ITERATIVE) ||
      static_cast<int>(inliers.size()) < options.min_inliers) {
    return std::nullopt;
  }
  std::vector<cv::Point3f> inlier_points;
  std::vector<cv::Point2f> inlier_seen;
  for (int i : inliers) {
    inlier_points.push_back(points[i]);
    inlier_seen.push_back(seen[i]);
  }
  cv::solvePnPRefineLM(inlier_points, inlier_seen, K, cv::noArray(), rvec, tvec);
  cv::Mat rotation;
  cv::Rodrigues(rvec, rotation);
  Eigen::Matrix3d R;
  Eigen::Vector3d t;
  cv::cv2eigen(rotation, R);
  cv::cv2eigen(tvec, t);
  Eigen::Isometry3d T_cam2_cam1 = Eigen::Isometry3d::Identity();
  T_cam2_cam1.linear() = R;
  T_cam2_cam1.translation() = t;
  StereoMotion motion;
  motion.T_cam1_cam2 = T_cam2_cam1.inverse();
  motion.inliers = static_cast<int>(inliers.size());
  return motion;
}

std::vector<StereoMotion> EstimateDriveMotions(const Drive& drive,
                                               const StereoMotionOptions& options,
                                               const ProgressCallback& progress) {
  if (!options.Check()) throw std::invalid_argument("EstimateDriveMotions: invalid options");
  std::vector<std::size_t> starts;
  for (std::size_t k = 0; k + options.frame_gap < drive.frames.size(); k += options.frame_step) {
    starts.push_back(k);
  }
  std::vector<std::optional<StereoMotion>> found(starts.size());
  std::mutex progress_mutex;
  std::size_t done = 0;
  ReportProgress(progress, "following the camera", 0, starts.size());
  tbb::parallel_for(std::size_t{0}, starts.size(), [&](std::size_t i) {
    const StereoFrame& first = drive.frames[starts[i]];
    const StereoFrame& second = drive.frames[starts[i] + options.frame_gap];
    const cv::Mat image = drive.LoadImage(first);
    const cv::Mat disparity = ComputeDisparity(image, drive.LoadImage(first, true),
                                               drive.stereo.PartnerIsRight(), options.disparity);
    found[i] = EstimateStereoMotion(image, disparity, drive.LoadImage(second), drive.stereo,
                                    options);
    if (found[i]) {
      found[i]->first_frame = first.frame_index;
      found[i]->second_frame = second.frame_index;
      found[i]->first_time_s = first.timestamp_s;
      found[i]->second_time_s = second.timestamp_s;
    }
    const std::lock_guard<std::mutex> lock(progress_mutex);
    ReportProgress(progress, "following the camera", ++done, starts.size());
  });
  std::vector<StereoMotion> motions;
  for (auto& motion : found) {
    if (motion) motions.push_back(std::move(*motion));
  }
  return motions;
}

}  // namespace roadcalib
