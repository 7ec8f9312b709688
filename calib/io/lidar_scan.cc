#include "calib/io/lidar_scan.h"

#include <cmath>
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

}  // namespace

void LidarScan::Filter(const std::vector<bool>& keep) {
  KeepWhere(keep, &points_lidar);
  KeepWhere(keep, &intensity);
  KeepWhere(keep, &time_offset_s);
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
  if (range.max_deg == range.min_deg || std::abs(range.min_deg) > 360.0 ||
      std::abs(range.max_deg) > 360.0 || range.max_deg - range.min_deg > 360.0) {
    throw std::invalid_argument("azimuth range '" + text +
                                "' must have MIN != MAX, both within +-360 degrees");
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

void SynthesiseSweepTime(double period_s, LidarScan* scan) {
  scan->time_offset_s.resize(scan->size());
  for (std::size_t i = 0; i < scan->size(); ++i) {
    const Eigen::Vector3f& p = scan->points_lidar[i];
    const double azimuth = std::atan2(static_cast<double>(p.y()), static_cast<double>(p.x()));
    scan->time_offset_s[i] = static_cast<float>(-azimuth / (2.0 * M_PI) * period_s);
  }
}

}  // namespace roadcalib
