// One LiDAR scan in the LiDAR's own frame, and the azimuth crop that turns a 360-degree LiDAR
// into a sensor that never sees what the camera sees.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace roadcalib {

struct LidarScan {
  std::vector<Eigen::Vector3f> points_lidar;  // metres, frame lidar_i
  std::vector<float> intensity;               // sensor units (KITTI: reflectance 0..1)
  // Time of each point relative to the scan's timestamp, seconds; empty when the drive has none.
  std::vector<float> time_offset_s;
  // Which laser took each point: an id that no two lasers of a LiDAR share (AssignLasers: its
  // ring's median elevation in tenths of a degree above -90); empty when unknown.
  std::vector<std::uint16_t> laser;

  std::size_t size() const { return points_lidar.size(); }
  bool HasPointTime() const { return !time_offset_s.empty(); }
  bool HasLaser() const { return !laser.empty(); }
  // Keeps the points for which keep[i] is true, in order.
  void Filter(const std::vector<bool>& keep);
};

// Azimuths atan2(y, x) in the LiDAR frame, in degrees, kept when they lie on the arc that runs
// counter-clockwise from min_deg to max_deg: 90:270 keeps the rear half of a LiDAR whose x axis
// points forward, -45:45 the front quarter, 150:-150 the 60 degrees behind it (the arc may wrap
// through +-180), -180:180 everything.
struct AzimuthRange {
  double min_deg = -180.0;
  double max_deg = 180.0;

  bool Contains(double azimuth_deg) const;
  // Parses "MIN:MAX" (degrees); throws std::invalid_argument naming the text when malformed.
  static AzimuthRange Parse(const std::string& text);
  std::string ToString() const;
};

// Removes from `scan` the points whose azimuth lies outside `range`.
void CropAzimuth(const AzimuthRange& range, LidarScan* scan);

// Per-point times for a scan file that has none, from the way a spinning LiDAR takes them: the
// head turns clockwise seen from above (as a Velodyne's does) once per period_s, and the scan's
// timestamp is the instant it faces forward (+x, KITTI's timestamps.txt), so a point at azimuth
// az = atan2(y, x) was taken at t = -az / 2pi * period_s, from -period/2 (behind, at the start
// of the sweep) through 0 (ahead) to +period/2 (behind again).
void SynthesiseSweepTime(double period_s, LidarScan* scan);

// Raises every point's elevation angle by `degrees`, keeping its range and azimuth: the
// correction of a scanner whose published elevations are off by a common angle. The
// LiDAR-odometry literature (IMLS-SLAM, CT-ICP; KISS-ICP's KITTI reader applies it) finds 0.205
// degree in KITTI's HDL-64E scans: the road would bend down like a cone, 3.6 cm low at 10 m.
// Whether it helps a calibration measured against KITTI's own: docs/real-roads.md.
void CorrectElevation(double degrees, LidarScan* scan);

// Laser ids for a scan file that has none, so that each laser's intensity gain can be
// normalised. First the rings: a file that stores its points ring after ring (KITTI's velodyne
// .bin) gives them by its order (within a ring the azimuth turns one way, and a ring ends where
// it jumps back or has turned a full circle); a file in firing order (every laser at one
// azimuth, then the next azimuth) by elevation (lasers at distinct elevations form clusters
// apart by more than cluster_gap_deg). A ring's id is then its median elevation in tenths of a
// degree above -90: a laser keeps about the same id in every scan (within a few tenths of a
// degree: the median moves with what the ring hits) even where a ring is missing or split, and
// lasers a third of a degree apart (an HDL-64E's closest) rarely share one. Leaves
// the scan without ids when neither reading is plausible (fewer than 2 or more than 256 rings,
// or rings of fewer than 20 points on average).
void AssignLasers(LidarScan* scan, double cluster_gap_deg = 0.15);

}  // namespace roadcalib
