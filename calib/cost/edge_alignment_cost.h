// Edge alignment, the paper's eq. 8: f_edge = sum_p E_L(p) G_{S_L}(p), LiDAR edges E_L of the
// rendered intensity weighted by the distance transform G of the camera's edges on the road.
// The raw sum falls whenever fewer LiDAR edges are in view (a render that slides off the road
// scores well), so the default divides it by the total edge weight: the mean distance, in level
// pixels, from a LiDAR edge to the nearest camera edge.
//
// E_L: the paper's binary Canny edges are an option. By default each pixel's edge weight is its
// gradient magnitude ramped between two thresholds: Canny's hysteresis connects or breaks whole
// edge chains when the pose moves by a fraction of a pixel, which made f_edge jump by 5 % between
// poses 5 mm apart on the simulated drive, noise that moved the optimum by centimetres; the
// ramp changes only the pixels whose gradient changes.
#pragma once

#include <cstddef>
#include <optional>
#include <string>

#include "calib/cost/cost_term.h"

namespace roadcalib {

struct EdgeAlignmentOptions {
  // kPaint: not edges but the road's paint on both sides. The LiDAR's is where the render stands
  // above its own surroundings (paint_low..paint_high below); the camera's is its paint mask
  // (MarkingMask, cost_image.h), and G the distance to it, 0 on the paint. A render's returns
  // are noisy and its gradients weak where the paint's are strong: on a real road the ramp finds
  // few LiDAR edges on the markings, while the paint itself stands 0.2-0.3 above the asphalt.
  enum class Edges { kGradientRamp, kCanny, kPaint };
  Edges edges = Edges::kGradientRamp;
  // The camera's side: Canny of the grey image (false) or the edges of its paint only
  // (CostLevelOptions::marking_edges, cost_image.h).
  bool camera_marking_edges = false;
  bool normalise = true;    // false: the paper's raw sum
  int min_edge_pixels = 10; // less LiDAR edge weight than this many pixels: not enough overlap
  // LiDAR edges this close to the render's empty pixels are ignored. The eroded border moves by
  // whole pixels as holes in the render open and close with the pose, which makes f_edge jump by
  // 0.01-0.02 between poses 2.5 mm apart; 0 (the smoothing below already ignores empty pixels)
  // removes those jumps, and is measured with blending only (README). kPaint ignores it.
  int border_px = 2;
  // Before that border is taken, gaps in the render up to twice this many pixels wide are closed
  // (a morphological closing of its valid pixels): the thin gaps between a real scanner's rings,
  // across which the smoothing already carries the intensity, then leave the edges beside them.
  int gap_close_px = 0;
  // Each pixel of a render shows one disc, whose intensity is one noisy LiDAR return: the render
  // is smoothed (a Gaussian over the valid pixels only, sigma in level pixels) before Canny.
  double lidar_smoothing_px = 0.7;
  // Canny thresholds on the smoothed render scaled to 8 bits (normalised intensity 1 = 255):
  // retro-reflective paint stands 0.5 or more above asphalt, whose own return noise must not
  // count as edges.
  double lidar_canny_low = 40.0;
  double lidar_canny_high = 100.0;
  // The ramp: Sobel gradient magnitude of the smoothed render (normalised intensity per level
  // pixel) weighs 0 below `low` and 1 above `high`. A paint edge of contrast 0.5 under the
  // smoothing peaks near 0.3; asphalt's return noise stays under 0.05.
  double gradient_low = 0.06;
  double gradient_high = 0.2;
  // kPaint: the render smoothed as above less its mean over a Gaussian of this sigma (full-scale
  // pixels: a lane's width of asphalt around a marking near the camera) weighs 0 below `low`
  // and 1 above `high` (normalised intensity).
  double paint_background_px = 8.0;
  double paint_low = 0.08;
  double paint_high = 0.2;
  bool Check() const {
    return min_edge_pixels > 0 && border_px >= 0 && gap_close_px >= 0 && lidar_smoothing_px >= 0 &&
           lidar_canny_high >= lidar_canny_low && gradient_low >= 0 &&
           gradient_high > gradient_low && paint_background_px > 0 && paint_high > paint_low;
  }
};

class EdgeAlignmentCost : public CostTerm {
 public:
  explicit EdgeAlignmentCost(EdgeAlignmentOptions options = {});
  std::string Name() const override { return "edge"; }
  std::optional<double> Evaluate(const CostInput& input) const override;
  double WorstValue(const CostLevelImage& image) const override;

 private:
  EdgeAlignmentOptions options_;
};

// The edge choices' names in options files and calibration.json: "gradient", "canny", "paint".
const char* ToString(EdgeAlignmentOptions::Edges edges);
std::optional<EdgeAlignmentOptions::Edges> EdgesFromString(const std::string& name);

// A render's intensity smoothed by a Gaussian over its valid pixels only (normalised
// convolution), so its empty pixels do not darken it: sigma = lidar_smoothing_px and the level's
// own blur together (a new image; the view is left as it is).
cv::Mat SmoothedRenderIntensity(const RenderedView& view, const CostLevelImage& image,
                                const EdgeAlignmentOptions& options);

// E_L of a rendered view as weights in 0..1 (CV_32F, level size): the ramp or Canny on its
// smoothed intensity (SmoothedRenderIntensity), or its paint, kept inside the road mask and away
// from the render's empty pixels.
cv::Mat LidarEdgeWeights(const RenderedView& view, const cv::Mat& smoothed_intensity,
                         const CostLevelImage& image, const EdgeAlignmentOptions& options);
cv::Mat LidarEdgeWeights(const RenderedView& view, const CostLevelImage& image,
                         const EdgeAlignmentOptions& options);
// The same as an 8-bit image (weight 1 = 255), for the report.
cv::Mat LidarEdges(const RenderedView& view, const CostLevelImage& image,
                   const EdgeAlignmentOptions& options);

// How far the paint the camera sees lies from the paint in a render of the LiDAR map, in camera
// pixels: the median, over the image's road paint (MarkingMask inside the road), of the distance
// to the nearest paint of the render (LidarEdgeWeights with Edges::kPaint, weight 1/2 or more).
// The picture a person checks a calibration with (the image's markings on the map's), as a number
// that needs no cost weights and that the asphalt's grain does not fake: Canny of a real road's
// image puts an edge within a pixel or two of anywhere. From the image's side, because the
// render's bright pixels also hold kerbs, cars and lonely returns far from any paint. Distances
// are clipped at kMaxPaintDistancePx, so a median there (`clipped`) means "at least that far".
constexpr double kMaxPaintDistancePx = 50.0;
struct PaintDistance {
  double median_px = 0.0;
  std::size_t lidar_paint_pixels = 0;   // none, or no paint in the image: nothing measured
  std::size_t camera_paint_pixels = 0;
  bool clipped = false;
  bool Measured() const { return lidar_paint_pixels > 0 && camera_paint_pixels > 0; }
};
PaintDistance MeasurePaintDistance(const RenderedView& view, const CostLevelImage& image,
                                   const EdgeAlignmentOptions& options);

}  // namespace roadcalib
