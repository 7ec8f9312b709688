#include "calib/stereo/road_profile.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <random>
#include <stdexcept>
#include <vector>

namespace roadcalib {

bool RoadProfileOptions::Check() const {
  return max_disparity >= 16 && min_cell_count >= 1 && min_slope > 0.0 && max_slope > min_slope &&
         ransac_iterations >= 1 && inlier_tolerance_px > 0.0 && mask_tolerance_px >= 0.0 &&
         mask_relative_tolerance >= 0.0 && mask_close_px >= 0 && mask_fill_holes_fraction >= 0.0 &&
         mask_fill_holes_fraction < 1.0 && min_road_fraction >= 0.0 &&
         min_road_fraction < 1.0;
}

cv::Mat ComputeVDisparity(const cv::Mat& disparity, int max_disparity) {
  if (disparity.type() != CV_32F || max_disparity < 1) {
    throw std::invalid_argument("ComputeVDisparity: needs a CV_32F disparity and max_disparity >= 1");
  }
  cv::Mat histogram = cv::Mat::zeros(disparity.rows, max_disparity + 1, CV_32S);
  for (int v = 0; v < disparity.rows; ++v) {
    const float* d = disparity.ptr<float>(v);
    int* row = histogram.ptr<int>(v);
    for (int u = 0; u < disparity.cols; ++u) {
      if (!(d[u] > 0.0f)) continue;
      const int bin = static_cast<int>(std::lround(d[u]));
      if (bin <= max_disparity) ++row[bin];
    }
  }
  return histogram;
}

namespace {

struct Cell {
  int v;
  int d;
  double count;
};

// Support of a line: pixels within `tolerance` of it, summed over rows with row prefix sums.
class SupportCounter {
 public:
  explicit SupportCounter(const cv::Mat& v_disparity)
      : cols_(v_disparity.cols), prefix_(v_disparity.rows, v_disparity.cols + 1, CV_64F) {
    for (int v = 0; v < v_disparity.rows; ++v) {
      const int* in = v_disparity.ptr<int>(v);
      double* out = prefix_.ptr<double>(v);
      out[0] = 0.0;
      for (int d = 0; d < cols_; ++d) out[d + 1] = out[d] + in[d];
    }
  }
  double Support(double slope, double intercept, double tolerance) const {
    double total = 0.0;
    for (int v = 0; v < prefix_.rows; ++v) {
      const double d = slope * v + intercept;
      const int lo = std::max(1, static_cast<int>(std::ceil(d - tolerance)));
      const int hi = std::min(cols_ - 1, static_cast<int>(std::floor(d + tolerance)));
      if (hi < lo) continue;
      const double* row = prefix_.ptr<double>(v);
      total += row[hi + 1] - row[lo];
    }
    return total;
  }

 private:
  int cols_;
  cv::Mat prefix_;
};

}  // namespace

RoadProfile FitRoadProfile(const cv::Mat& v_disparity, const RoadProfileOptions& options) {
  if (!options.Check()) throw std::invalid_argument("FitRoadProfile: invalid RoadProfileOptions");
  if (v_disparity.type() != CV_32S) {
    throw std::invalid_argument("FitRoadProfile: needs a CV_32S v-disparity image");
  }
  RoadProfile profile;
  std::vector<Cell> cells;
  std::vector<double> weights;
  for (int v = 0; v < v_disparity.rows; ++v) {
    const int* row = v_disparity.ptr<int>(v);
    for (int d = 1; d < v_disparity.cols; ++d) {  // d = 0: at infinity, no road
      if (row[d] < options.min_cell_count) continue;
      cells.push_back({v, d, static_cast<double>(row[d])});
      weights.push_back(row[d]);
    }
  }
  if (cells.size() < 2) {
    profile.message = "no road found: the disparity map has almost no valid pixels";
    return profile;
  }
  // RANSAC: pairs of cells drawn in proportion to their pixel counts (road cells are heavy).
  const SupportCounter counter(v_disparity);
  std::mt19937_64 random(options.seed);
  std::discrete_distribution<std::size_t> pick(weights.begin(), weights.end());
  double best_support = 0.0;
  double best_slope = 0.0, best_intercept = 0.0;
  for (int i = 0; i < options.ransac_iterations; ++i) {
    const Cell& a = cells[pick(random)];
    const Cell& b = cells[pick(random)];
    if (std::abs(a.v - b.v) < 4) continue;
    const double slope = static_cast<double>(b.d - a.d) / (b.v - a.v);
    if (slope < options.min_slope || slope > options.max_slope) continue;
    const double intercept = a.d - slope * a.v;
    const double support = counter.Support(slope, intercept, options.inlier_tolerance_px);
    if (support > best_support) {
      best_support = support;
      best_slope = slope;
      best_intercept = intercept;
    }
  }
  if (best_support <= 0.0) {
    profile.message = "no road found: no line of road-like slope in the v-disparity image";
    return profile;
  }
  // Refinement: weighted least squares of d on v over the supporting cells, twice.
  for (int pass = 0; pass < 2; ++pass) {
    double sw = 0, sv = 0, sd = 0, svv = 0, svd = 0;
    for (const Cell& c : cells) {
      if (std::abs(c.d - (best_slope * c.v + best_intercept)) > options.inlier_tolerance_px) continue;
      sw += c.count;
      sv += c.count * c.v;
      sd += c.count * c.d;
      svv += c.count * c.v * c.v;
      svd += c.count * c.v * c.d;
    }
    const double det = sw * svv - sv * sv;
    if (sw <= 0.0 || std::abs(det) < 1e-9) break;
    const double slope = (sw * svd - sv * sd) / det;
    if (slope < options.min_slope || slope > options.max_slope) break;
    best_slope = slope;
    best_intercept = (sd - slope * sv) / sw;
  }
  profile.found = true;
  profile.slope = best_slope;
  profile.intercept = best_intercept;
  profile.horizon_v = -best_intercept / best_slope;
  profile.support = counter.Support(best_slope, best_intercept, options.inlier_tolerance_px);
  return profile;
}

namespace {

// Sets the mask's holes that touch neither the left, the right nor the top border of the image
// and cover at most `max_fraction` of it.
void FillSurroundedHoles(double max_fraction, cv::Mat* mask) {
  cv::Mat holes;
  cv::bitwise_not(*mask, holes);
  cv::Mat labels, stats, centroids;
  const int count = cv::connectedComponentsWithStats(holes, labels, stats, centroids, 4, CV_32S);
  const double max_area = max_fraction * static_cast<double>(mask->total());
  std::vector<std::uint8_t> fill(static_cast<std::size_t>(count), 0);
  for (int i = 1; i < count; ++i) {
    const int left = stats.at<int>(i, cv::CC_STAT_LEFT);
    const int top = stats.at<int>(i, cv::CC_STAT_TOP);
    const int right = left + stats.at<int>(i, cv::CC_STAT_WIDTH);
    const bool surrounded = left > 0 && top > 0 && right < mask->cols;
    fill[static_cast<std::size_t>(i)] =
        surrounded && stats.at<int>(i, cv::CC_STAT_AREA) <= max_area ? 255 : 0;
  }
  for (int v = 0; v < mask->rows; ++v) {
    const int* label = labels.ptr<int>(v);
    std::uint8_t* out = mask->ptr<std::uint8_t>(v);
    for (int u = 0; u < mask->cols; ++u) out[u] |= fill[static_cast<std::size_t>(label[u])];
  }
}

}  // namespace

cv::Mat ComputeRoadMask(const cv::Mat& disparity, const RoadProfile& profile,
                        const RoadProfileOptions& options) {
  cv::Mat mask = cv::Mat::zeros(disparity.size(), CV_8U);
  if (!profile.found) return mask;
  const int first_row = std::max(0, static_cast<int>(std::ceil(profile.horizon_v)) + 1);
  for (int v = first_row; v < disparity.rows; ++v) {
    const double expected = profile.DisparityAt(v);
    if (expected <= 0.0) continue;
    const double tolerance =
        std::max(options.mask_tolerance_px, options.mask_relative_tolerance * expected);
    const float* d = disparity.ptr<float>(v);
    std::uint8_t* out = mask.ptr<std::uint8_t>(v);
    for (int u = 0; u < disparity.cols; ++u) {
      if (d[u] > 0.0f && std::abs(d[u] - expected) <= tolerance) out[u] = 255;
    }
  }
  if (options.mask_close_px > 1) {
    const cv::Mat kernel = cv::getStructuringElement(
        cv::MORPH_ELLIPSE, cv::Size(options.mask_close_px, options.mask_close_px));
    cv::morphologyEx(mask, mask, cv::MORPH_CLOSE, kernel);
    cv::morphologyEx(mask, mask, cv::MORPH_OPEN,
                     cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(3, 3)));
  }
  // Keep the regions that reach the lowest quarter of the image: the road under the vehicle.
  cv::Mat labels, stats, centroids;
  const int count = cv::connectedComponentsWithStats(mask, labels, stats, centroids, 8, CV_32S);
  std::vector<std::uint8_t> keep(count, 0);
  const int low_rows = disparity.rows * 3 / 4;
  for (int i = 1; i < count; ++i) {
    const int bottom = stats.at<int>(i, cv::CC_STAT_TOP) + stats.at<int>(i, cv::CC_STAT_HEIGHT);
    keep[i] = bottom >= low_rows ? 255 : 0;
  }
  for (int v = 0; v < mask.rows; ++v) {
    const int* label = labels.ptr<int>(v);
    std::uint8_t* out = mask.ptr<std::uint8_t>(v);
    for (int u = 0; u < mask.cols; ++u) out[u] = keep[label[u]];
  }
  if (options.mask_fill_holes_fraction > 0.0) FillSurroundedHoles(options.mask_fill_holes_fraction, &mask);
  return mask;
}

}  // namespace roadcalib
