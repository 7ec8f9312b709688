#include "calib/io/lidar_scan.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>
#include <stdexcept>

#include "render/common/angles.h"

namespace roadcalib {
namespace {

// Maps an angle in degrees to [0, 360).
double Wrap360(double deg) {
  double wrapped = std::fmod(deg, 360.0);
  if (wrapped < 0.0) wrapped += 360.0;
  return wrapped;
}

template <typename T>
void KeepWhere(const std::vector<bool>& keep, std::vector<T>* values) {
  if (values->empty()) return;
  std::size_t out = 0;
  for (std::size_t i = 0; i < values->size(); ++i) {
    if (keep[i]) (*values)[out++] = (*values)[i];
  }
  values->resize(out);
}

// Maps an angle in degrees to (-180, 180].
double Wrap180(double deg) {
  const double wrapped = Wrap360(deg);
  return wrapped > 180.0 ? wrapped - 360.0 : wrapped;
}

constexpr std::size_t kMaxRings = 256;
constexpr std::size_t kMinPointsPerRing = 20;

bool PlausibleRings(std::size_t rings, std::size_t points) {
  return rings >= 2 && rings <= kMaxRings && points >= kMinPointsPerRing * rings;
}

double AzimuthDeg(const Eigen::Vector3f& p) {
  return std::atan2(static_cast<double>(p.y()), static_cast<double>(p.x())) * kRadToDeg;
}

double ElevationDeg(const Eigen::Vector3f& p) {
  return std::atan2(static_cast<double>(p.z()),
                    std::hypot(static_cast<double>(p.x()), static_cast<double>(p.y()))) *
         kRadToDeg;
}

// Rings by file order (see AssignLasers); the number of rings found.
std::size_t RingsByOrder(const LidarScan& scan, std::vector<std::uint16_t>* ring) {
  const std::size_t n = scan.size();
  std::vector<double> step(n - 1);
  for (std::size_t i = 0; i + 1 < n; ++i) {
    step[i] = Wrap180(AzimuthDeg(scan.points_lidar[i + 1]) - AzimuthDeg(scan.points_lidar[i]));
  }
  std::vector<double> sorted = step;
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<long>(sorted.size() / 2), sorted.end());
  const double direction = sorted[sorted.size() / 2] >= 0.0 ? 1.0 : -1.0;
  constexpr double kBackwardsDeg = 5.0;  // more than the jitter of neighbouring returns
  ring->assign(n, 0);
  std::size_t current = 0;
  double turned = 0.0;
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const double forward = direction * step[i];
    if (forward < -kBackwardsDeg || turned + forward >= 360.0) {
      ++current;
      turned = 0.0;
      if (current >= kMaxRings) return current + 1;
    } else {
      turned += std::max(forward, 0.0);
    }
    (*ring)[i + 1] = static_cast<std::uint16_t>(current);
  }
  return current + 1;
}

// Rings by elevation clusters (see AssignLasers); the number of rings found.
std::size_t RingsByElevation(const LidarScan& scan, double gap_deg, std::vector<std::uint16_t>* ring) {
  const std::size_t n = scan.size();
  std::vector<double> elevation(n);
  for (std::size_t i = 0; i < n; ++i) elevation[i] = ElevationDeg(scan.points_lidar[i]);
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return elevation[a] < elevation[b]; });
  ring->assign(n, 0);
  std::size_t current = 0;
  for (std::size_t k = 1; k < n; ++k) {
    if (elevation[order[k]] - elevation[order[k - 1]] > gap_deg) ++current;
    if (current >= kMaxRings) return current + 1;
    (*ring)[order[k]] = static_cast<std::uint16_t>(current);
  }
  return current + 1;
}

}  // namespace

void AssignLasers(LidarScan* scan, double cluster_gap_deg) {
  scan->laser.clear();
  if (scan->size() < 2 * kMinPointsPerRing) return;
  std::vector<std::uint16_t> ring;
  std::size_t rings = RingsByOrder(*scan, &ring);
  if (!PlausibleRings(rings, scan->size())) {
    rings = RingsByElevation(*scan, cluster_gap_deg, &ring);
    if (!PlausibleRings(rings, scan->size())) return;
  }
  std::vector<std::vector<double>> elevations(rings);
  for (std::size_t i = 0; i < scan->size(); ++i) elevations[ring[i]].push_back(ElevationDeg(scan->points_lidar[i]));
  std::vector<std::uint16_t> id(rings, 0);
  for (std::size_t r = 0; r < rings; ++r) {
    std::vector<double>& e = elevations[r];
    if (e.empty()) continue;
    std::nth_element(e.begin(), e.begin() + static_cast<long>(e.size() / 2), e.end());
    id[r] = static_cast<std::uint16_t>(std::clamp(std::lround((e[e.size() / 2] + 90.0) * 10.0), 0L, 1800L));
  }
  scan->laser.resize(scan->size());
  for (std::size_t i = 0; i < scan->size(); ++i) scan->laser[i] = id[ring[i]];
}

void LidarScan::Filter(const std::vector<bool>& keep) {
  KeepWhere(keep, &points_lidar);
  KeepWhere(keep, &intensity);
  KeepWhere(keep, &time_offset_s);
  KeepWhere(keep, &laser);
}

bool AzimuthRange::Contains(double azimuth_deg) const {
  const double span = max_deg - min_deg;
  if (span >= 360.0) return true;
  return Wrap360(azimuth_deg - min_deg) <= Wrap360(span);
}

AzimuthRange AzimuthRange::Parse(const std::string& text) {
  const auto colon = text.find(':');
  AzimuthRange range;
  try {
    if (colon == std::string::npos) throw std::invalid_argument("no colon");
    std::size_t used_min = 0;
    std::size_t used_max = 0;
    const std::string min_text = text.substr(0, colon);
    const std::string max_text = text.substr(colon + 1);
    range.min_deg = std::stod(min_text, &used_min);
    range.max_deg = std::stod(max_text, &used_max);
    if (used_min != min_text.size() || used_max != max_text.size()) {
      throw std::invalid_argument("trailing characters");
    }
  } catch (const std::logic_error&) {
    throw std::invalid_argument("azimuth range '" + text +
                                "' is not MIN:MAX in degrees (for example 90:270)");
  }
  if (!(std::abs(range.min_deg) <= 360.0) || !(std::abs(range.max_deg) <= 360.0) ||
      range.max_deg == range.min_deg || range.max_deg - range.min_deg > 360.0) {
    throw std::invalid_argument("azimuth range '" + text +
                                "' must have MIN != MAX, both numbers within +-360 degrees");
  }
  return range;
}

std::string AzimuthRange::ToString() const {
  std::ostringstream text;
  text << min_deg << ":" << max_deg;
  return text.str();
}

void CropAzimuth(const AzimuthRange& range, LidarScan* scan) {
  std::vector<bool> keep(scan->size());
  for (std::size_t i = 0; i < scan->size(); ++i) {
    const Eigen::Vector3f& p = scan->points_lidar[i];
    keep[i] = range.Contains(std::atan2(p.y(), p.x()) * kRadToDeg);
  }
  scan->Filter(keep);
}

void CorrectElevation(double degrees, LidarScan* scan) {
  const double angle = degrees * M_PI / 180.0;
  for (Eigen::Vector3f& point : scan->points_lidar) {
    const Eigen::Vector3d p = point.cast<double>();
    const double horizontal = std::hypot(p.x(), p.y());
    const double range = p.norm();
    if (horizontal < 1e-9) continue;  // straight up or down: no azimuth to keep
    const double elevation = std::atan2(p.z(), horizontal) + angle;
    const double scale = range * std::cos(elevation) / horizontal;
    point = Eigen::Vector3d(p.x() * scale, p.y() * scale, range * std::sin(elevation)).cast<float>();
  }
}

void SynthesiseSweepTime(double period_s, LidarScan* scan) {
  scan->time_offset_s.resize(scan->size());
  for (std::size_t i = 0; i < scan->size(); ++i) {
    const Eigen::Vector3f& p = scan->points_lidar[i];
    const double azimuth = std::atan2(static_cast<double>(p.y()), static_cast<double>(p.x()));
    scan->time_offset_s[i] = static_cast<float>(-azimuth / (2.0 * M_PI) * period_s);
  }
}

}  // namespace roadcalib
