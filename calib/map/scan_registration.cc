#include "calib/map/scan_registration.h"

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/features/normal_3d.h>
#include <pcl/kdtree/kdtree_flann.h>
#include <pcl/registration/gicp.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <stdexcept>

#include "calib/map/sweep_poses.h"
#include "calib/map/voxel_grid.h"

namespace roadcalib {
namespace {

using Cloud = pcl::PointCloud<pcl::PointXYZ>;

double Degrees(double radians) { return radians * 180.0 / M_PI; }

Eigen::Isometry3d LidarPose(const Drive& drive, std::size_t lidar_index, double t_s) {
  const double t = std::clamp(t_s, drive.trajectory.StartTime(), drive.trajectory.EndTime());
  return drive.trajectory.T_world_vehicle(t) * drive.lidars[lidar_index].T_vehicle_lidar;
}

// One scan in its own LiDAR frame at its timestamp (each point moved by the odometry from its own
// time), one mean point per voxel.
Cloud::Ptr ScanCloud(const Drive& drive, const ScanRecord& record,
                     const ScanRegistrationOptions& options) {
  const LidarScan scan = drive.LoadScan(record);
  const Eigen::Isometry3d T_lidar_world =
      LidarPose(drive, record.lidar_index, record.timestamp_s).inverse();
  std::vector<Eigen::Vector3f> points;
  points.reserve(scan.size());
  const float min2 = static_cast<float>(options.min_range_m * options.min_range_m);
  const float max2 = static_cast<float>(options.max_range_m * options.max_range_m);
  SweepPoses poses(drive.trajectory, drive.lidars[record.lidar_index].T_vehicle_lidar,
                   record.timestamp_s);
  for (std::size_t i = 0; i < scan.size(); ++i) {
    Eigen::Vector3f p = scan.points_lidar[i];
    const float r2 = p.squaredNorm();
    if (r2 < min2 || r2 > max2) continue;
    if (scan.HasPointTime() && scan.time_offset_s[i] != 0.0F) {
      const Eigen::Isometry3d* T_world_lidar = poses.At(scan.time_offset_s[i]);
      if (T_world_lidar == nullptr) continue;
      p = ((T_lidar_world * *T_world_lidar) * p.cast<double>()).cast<float>();
    }
    points.push_back(p);
  }
  auto cloud = std::make_shared<Cloud>();
  for (const Eigen::Vector3f& m : VoxelMeans(points, AssignVoxels(points, options.voxel_m))) {
    cloud->push_back(pcl::PointXYZ(m.x(), m.y(), m.z()));
  }
  return cloud;
}

struct PairMotion {
  bool converged = false;
  Eigen::Vector3d odometry = Eigen::Vector3d::Zero();  // scan j's origin in scan k's frame
  Eigen::Vector3d measured = Eigen::Vector3d::Zero();  // ... as GICP found it
};

PairMotion RegisterPair(const Cloud::Ptr& target, const Cloud::Ptr& source,
                        const Eigen::Isometry3d& guess, const ScanRegistrationOptions& options) {
  pcl::GeneralizedIterativeClosestPoint<pcl::PointXYZ, pcl::PointXYZ> gicp;
  gicp.setInputTarget(target);
  gicp.setInputSource(source);
  gicp.setMaxCorrespondenceDistance(options.max_correspondence_m);
  gicp.setMaximumIterations(options.max_iterations);
  gicp.setTransformationEpsilon(1e-8);
  Cloud aligned;
  gicp.align(aligned, guess.matrix().cast<float>());
  PairMotion motion;
  motion.converged = gicp.hasConverged();
  motion.odometry = guess.translation();
  motion.measured = gicp.getFinalTransformation().cast<double>().block<3, 1>(0, 3);
  return motion;
}

double AngleDeg(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return Degrees(std::atan2(a.cross(b).norm(), a.dot(b)));
}

// The rotation R that best takes each odometry motion onto the measured one (Kabsch), pulled
// towards the identity about axes the motions leave free (a straight drive: the roll about it).
Eigen::Matrix3d FitRotation(const std::vector<PairMotion>& pairs) {
  Eigen::Matrix3d H = Eigen::Matrix3d::Zero();
  double scale = 0.0;
  for (const PairMotion& p : pairs) {
    H += p.odometry * p.measured.transpose();
    scale += p.odometry.squaredNorm();
  }
  H += 1e-3 * scale * Eigen::Matrix3d::Identity();
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(H, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d D = Eigen::Matrix3d::Identity();
  D(2, 2) = (svd.matrixV() * svd.matrixU().transpose()).determinant() < 0 ? -1.0 : 1.0;
  return svd.matrixV() * D * svd.matrixU().transpose();
}

// A scan's surface: its points in a k-d tree, with a normal each (from its 10 nearest).
struct Surface {
  explicit Surface(const Cloud::Ptr& cloud) : points(cloud) {
    tree.setInputCloud(cloud);
    pcl::NormalEstimation<pcl::PointXYZ, pcl::Normal> estimate;
    estimate.setInputCloud(cloud);
    estimate.setSearchMethod(std::make_shared<pcl::search::KdTree<pcl::PointXYZ>>());
    estimate.setKSearch(10);
    estimate.compute(normals);
  }
  Cloud::Ptr points;
  pcl::KdTreeFLANN<pcl::PointXYZ> tree;
  pcl::PointCloud<pcl::Normal> normals;
};

// How far scan j's points lie from scan k's surface (the median of the point-to-plane distances
// of the points within reach), with scan j placed in scan k's frame by T_k_j.
double PairSpreadM(const Surface& target, const Cloud& source, const Eigen::Isometry3d& T_k_j,
                   double reach_m) {
  std::vector<double> distance;
  std::vector<int> index(1);
  std::vector<float> squared(1);
  for (const pcl::PointXYZ& point : source) {
    const Eigen::Vector3f p = (T_k_j * point.getVector3fMap().cast<double>()).cast<float>();
    if (target.tree.nearestKSearch(pcl::PointXYZ(p.x(), p.y(), p.z()), 1, index, squared) < 1) {
      continue;
    }
    if (squared[0] > reach_m * reach_m) continue;
    const auto nearest = static_cast<std::size_t>(index[0]);
    const pcl::Normal& n = target.normals[nearest];
    if (!std::isfinite(n.normal_x)) continue;
    const Eigen::Vector3f normal(n.normal_x, n.normal_y, n.normal_z);
    distance.push_back(std::abs(normal.dot(p - (*target.points)[nearest].getVector3fMap())));
  }
  if (distance.empty()) return 0.0;
  std::nth_element(distance.begin(), distance.begin() + static_cast<long>(distance.size() / 2),
                   distance.end());
  return distance[distance.size() / 2];
}

}  // namespace

ScanRegistrationReport RegisterScans(const Drive& drive, std::size_t lidar_index,
                                     const ScanRegistrationOptions& options,
                                     const ProgressCallback& progress) {
  if (!options.Check()) throw std::invalid_argument("RegisterScans: invalid options");
  ScanRegistrationReport report;
  report.lidar_index = lidar_index;
  std::vector<const ScanRecord*> scans;
  for (const ScanRecord& s : drive.scans) {
    if (s.lidar_index == lidar_index && drive.trajectory.Covers(s.timestamp_s)) scans.push_back(&s);
  }
  const auto gap = static_cast<std::size_t>(options.gap_scans);
  if (scans.size() <= gap) {
    report.message = "too few scans to register (" + std::to_string(scans.size()) + ")";
    return report;
  }
  std::vector<Cloud::Ptr> clouds(scans.size());
  std::atomic<std::size_t> done{0};
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, scans.size(), 1),
                    [&](const tbb::blocked_range<std::size_t>& range) {
    for (std::size_t k = range.begin(); k < range.end(); ++k) {
      clouds[k] = ScanCloud(drive, *scans[k], options);
      ReportProgress(progress, "reading scans to register", ++done, scans.size());
    }
  });
  const std::size_t pair_count = scans.size() - gap;
  std::vector<PairMotion> motions(pair_count);
  done = 0;
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, pair_count, 1),
                    [&](const tbb::blocked_range<std::size_t>& range) {
    for (std::size_t k = range.begin(); k < range.end(); ++k) {
      const Eigen::Isometry3d guess =
          LidarPose(drive, lidar_index, scans[k]->timestamp_s).inverse() *
          LidarPose(drive, lidar_index, scans[k + gap]->timestamp_s);
      motions[k] = RegisterPair(clouds[k], clouds[k + gap], guess, options);
      ReportProgress(progress, "registering scans", ++done, pair_count);
    }
  });
  report.pairs = pair_count;
  std::vector<PairMotion> used;
  for (const PairMotion& m : motions) {
    if (!m.converged || m.odometry.norm() < options.min_motion_m) continue;
    if (AngleDeg(m.odometry, m.measured) > options.max_disagreement_deg) continue;
    used.push_back(m);
  }
  // Twice: the second fit without the pairs furthest from the first (a third of them at most).
  for (int round = 0; round < 2 && used.size() >= static_cast<std::size_t>(options.min_pairs);
       ++round) {
    report.R_lidar_correction = FitRotation(used);
    std::vector<double> residual;
    for (const PairMotion& m : used) {
      residual.push_back(AngleDeg(report.R_lidar_correction * m.odometry, m.measured));
    }
    std::vector<double> sorted = residual;
    std::nth_element(sorted.begin(), sorted.begin() + static_cast<long>(sorted.size() / 2),
                     sorted.end());
    report.median_residual_deg = sorted[sorted.size() / 2];
    if (round == 1) break;
    std::vector<PairMotion> kept;
    for (std::size_t i = 0; i < used.size(); ++i) {
      if (residual[i] <= 3.0 * report.median_residual_deg) kept.push_back(used[i]);
    }
    used = std::move(kept);
  }
  report.pairs_used = used.size();
  if (used.size() < static_cast<std::size_t>(options.min_pairs)) {
    report.R_lidar_correction.setIdentity();
    report.message = "too few scan pairs registered (" + std::to_string(used.size()) + " of " +
                     std::to_string(pair_count) + ")";
    return report;
  }
  const Eigen::AngleAxisd angle_axis(report.R_lidar_correction);
  report.correction_deg = Degrees(angle_axis.angle());
  const Eigen::Vector3d rotation_vector = angle_axis.angle() * angle_axis.axis();
  report.heading_deg = Degrees(rotation_vector.z());
  report.pitch_deg = Degrees(rotation_vector.y());
  report.heading_applied = options.correct_heading;
  if (!options.correct_heading) {
    report.R_lidar_correction =
        Eigen::AngleAxisd(rotation_vector.y(), Eigen::Vector3d::UnitY()).toRotationMatrix();
  }
  // The map's spread, before and after: scans far apart in time (the road a camera sees in one
  // and the LiDAR maps in another), each against the other's surface.
  Eigen::Isometry3d E = Eigen::Isometry3d::Identity();
  E.linear() = report.R_lidar_correction;
  const auto far = static_cast<std::size_t>(options.sharpness_gap_scans);
  std::vector<std::size_t> firsts;
  for (std::size_t k = 0; k + far < scans.size(); k += gap) firsts.push_back(k);
  std::vector<double> before(firsts.size()), after(firsts.size());
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, firsts.size(), 1),
                    [&](const tbb::blocked_range<std::size_t>& range) {
    for (std::size_t i = range.begin(); i < range.end(); ++i) {
      const std::size_t k = firsts[i];
      const Eigen::Isometry3d odometry =
          LidarPose(drive, lidar_index, scans[k]->timestamp_s).inverse() *
          LidarPose(drive, lidar_index, scans[k + far]->timestamp_s);
      const Surface surface(clouds[k]);
      before[i] = PairSpreadM(surface, *clouds[k + far], odometry, 2.0 * options.voxel_m);
      after[i] = PairSpreadM(surface, *clouds[k + far], E * odometry * E.inverse(),
                             2.0 * options.voxel_m);
    }
  });
  const auto median = [](std::vector<double> v) {
    if (v.empty()) return 0.0;
    std::nth_element(v.begin(), v.begin() + static_cast<long>(v.size() / 2), v.end());
    return v[v.size() / 2];
  };
  report.spread_before_m = median(before);
  report.spread_after_m = median(after);
  // The pairs' motions can agree on a direction that the scans far apart do not: a scan matcher
  // on real roads has biases of its own. The correction is kept only when it sharpens the map.
  if (!(report.spread_after_m < report.spread_before_m)) {
    report.message = "the correction would not sharpen the map (its spread " +
                     std::to_string(report.spread_before_m) + " m -> " +
                     std::to_string(report.spread_after_m) + " m); the odometry is kept";
    return report;
  }
  report.applied = true;
  return report;
}

Drive WithCorrectedTrajectory(const Drive& drive, const ScanRegistrationReport& report) {
  if (!report.applied) return drive;
  const Eigen::Isometry3d& T_vehicle_lidar = drive.lidars[report.lidar_index].T_vehicle_lidar;
  Eigen::Isometry3d E_inverse = Eigen::Isometry3d::Identity();
  E_inverse.linear() = report.R_lidar_correction.transpose();
  const Eigen::Isometry3d right = T_vehicle_lidar * E_inverse * T_vehicle_lidar.inverse();
  std::vector<Eigen::Isometry3d> poses = drive.trajectory.poses();
  for (Eigen::Isometry3d& T : poses) T = T * right;
  Drive corrected = drive;
  corrected.trajectory = drive.trajectory.WithPoses(std::move(poses));
  return corrected;
}

}  // namespace roadcalib
