#include "calib/map/odometry_refinement.h"

#include "render/common/elapsed.h"

namespace roadcalib {

OdometryRefinement RefineOdometry(const Drive& drive, const LocalMapOptions& options,
                                  const ProgressCallback& progress) {
  OdometryRefinement refined{drive, std::nullopt, std::nullopt, 0.0, 0.0};
  if (drive.lidars.empty()) return refined;
  if (options.registration.enabled) {
    const auto start = SteadyClock::now();
    refined.registration = RegisterScans(refined.drive, 0, options.registration, progress);
    refined.drive = WithCorrectedTrajectory(refined.drive, *refined.registration);
    refined.registration_s = SecondsSince(start);
  }
  if (options.levelling.enabled) {
    const auto start = SteadyClock::now();
    refined.levelling = LevelOnRoad(refined.drive, 0, options.levelling, progress);
    refined.drive = WithLevelledTrajectory(refined.drive, *refined.levelling);
    refined.levelling_s = SecondsSince(start);
  }
  return refined;
}

}  // namespace roadcalib
