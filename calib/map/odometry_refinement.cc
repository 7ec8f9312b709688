#include "calib/map/odometry_refinement.h"

#include <chrono>

namespace roadcalib {
namespace {

using Clock = std::chrono::steady_clock;

double Seconds(Clock::time_point since) {
  return std::chrono::duration<double>(Clock::now() - since).count();
}

}  // namespace

OdometryRefinement RefineOdometry(const Drive& drive, const LocalMapOptions& options,
                                  const ProgressCallback& progress) {
  OdometryRefinement refined{drive, std::nullopt, std::nullopt, 0.0, 0.0};
  if (drive.lidars.empty()) return refined;
  if (options.registration.enabled) {
    const auto start = Clock::now();
    refined.registration = RegisterScans(refined.drive, 0, options.registration, progress);
    refined.drive = WithCorrectedTrajectory(refined.drive, *refined.registration);
    refined.registration_s = Seconds(start);
  }
  if (options.levelling.enabled) {
    const auto start = Clock::now();
    refined.levelling = LevelOnRoad(refined.drive, 0, options.levelling, progress);
    refined.drive = WithLevelledTrajectory(refined.drive, *refined.levelling);
    refined.levelling_s = Seconds(start);
  }
  return refined;
}

}  // namespace roadcalib
