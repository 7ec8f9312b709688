// Drives and truths the stereo tests share. Each drive is generated once per test program.
#pragma once

#include <Eigen/Core>
#include <opencv2/core/mat.hpp>

#include "calib/io/drive.h"
#include "tests/render/sim/sim_test_drive.h"

namespace roadcalib::test {

// 2.5 s of the straight crosswalk scene at half resolution (the simulator tests' drive).
const Drive& StraightDrive();
// 1 s of the same road with every marking removed (lines, crosswalk, stop lines, arrows):
// plain asphalt between curbs, at half resolution.
const Drive& PlainAsphaltDrive();

// The true road plane in the calibrated camera's frame from the ground truth T_cam_vehicle
// (vehicle z = 0 on the road), as n (unit, up) and d (camera height).
void TruePlane(const Drive& drive, Eigen::Vector3d* normal, double* distance_m);
// The projection of the vehicle's forward direction: the vanishing point of a straight road.
Eigen::Vector2d TrueVanishingPoint(const Drive& drive);
// The simulator's truth mask of a frame (kind "road_mask" or "paint_mask").
cv::Mat TruthMask(const Drive& drive, const std::string& kind, int frame_index);
// Intersection over union of two 8-bit masks (non-zero is set).
double MaskIou(const cv::Mat& a, const cv::Mat& b);

}  // namespace roadcalib::test
