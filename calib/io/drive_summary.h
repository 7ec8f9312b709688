// The figures `roadcalib info` prints about a drive.
#pragma once

#include <cstddef>
#include <vector>

#include "calib/io/drive.h"
#include "render/common/progress.h"

namespace roadcalib {

struct LidarSummary {
  std::size_t scans = 0;
  std::size_t min_points = 0;  // per scan, after the azimuth crop
  std::size_t max_points = 0;
  double mean_points = 0.0;
  bool point_time = false;  // whether its scans carry per-point time
};

struct DriveSummary {
  std::size_t frames = 0;
  std::size_t scans = 0;
  double start_time_s = 0.0;  // of the first and last frame
  double end_time_s = 0.0;
  double path_length_m = 0.0;  // driven between the first and the last frame
  std::vector<LidarSummary> lidars;  // one per Drive::lidars
};

// Reads every scan once (reported through `progress`) to count its points.
DriveSummary SummarizeDrive(const Drive& drive, const ProgressCallback& progress = nullptr);

}  // namespace roadcalib
