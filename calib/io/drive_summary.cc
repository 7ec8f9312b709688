#include "calib/io/drive_summary.h"

#include <algorithm>
#include <limits>

namespace roadcalib {

DriveSummary SummarizeDrive(const Drive& drive, const ProgressCallback& progress) {
  DriveSummary summary;
  summary.frames = drive.frames.size();
  summary.scans = drive.scans.size();
  summary.start_time_s = drive.frames.front().timestamp_s;
  summary.end_time_s = drive.frames.back().timestamp_s;
  summary.path_length_m = drive.trajectory.PathLengthM(summary.start_time_s, summary.end_time_s);
  summary.lidars.resize(drive.lidars.size());
  for (LidarSummary& lidar : summary.lidars) {
    lidar.min_points = std::numeric_limits<std::size_t>::max();
  }
  for (std::size_t i = 0; i < drive.scans.size(); ++i) {
    const ScanRecord& record = drive.scans[i];
    const LidarScan scan = drive.LoadScan(record);
    LidarSummary& lidar = summary.lidars[record.lidar_index];
    ++lidar.scans;
    lidar.min_points = std::min(lidar.min_points, scan.size());
    lidar.max_points = std::max(lidar.max_points, scan.size());
    lidar.mean_points += static_cast<double>(scan.size());
    lidar.point_time = lidar.point_time || scan.HasPointTime();
    ReportProgress(progress, "reading scans", i + 1, drive.scans.size());
  }
  for (LidarSummary& lidar : summary.lidars) {
    if (lidar.scans == 0) {
      lidar.min_points = 0;
    } else {
      lidar.mean_points /= static_cast<double>(lidar.scans);
    }
  }
  return summary;
}

}  // namespace roadcalib
