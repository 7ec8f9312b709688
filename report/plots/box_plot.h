// Box plots written as PNG (VTK vtkChartXY, rendered off-screen): the spread of calibration
// errors over repeated runs, one box per group, as the paper's Fig. 9 (repeatability against the
// number of images). The box spans the 25th to 75th percentile, the red line is the median, the
// whiskers reach the furthest values within 1.5 interquartile ranges (Tukey), dots are outliers.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace roadcalib::plots {

class OffscreenContext;

struct BoxGroup {
  std::string label;           // under the box, e.g. "3 images"
  std::vector<double> values;  // at least 1, all finite
};

struct BoxPlot {
  std::string title;
  std::string x_label;  // e.g. "number of images"
  std::string y_label;  // with units, e.g. "translation error [m]"
  std::vector<BoxGroup> groups;  // at least one, left to right
  bool log_y = false;            // logarithmic y axis (all values must then be > 0)
  int width_px = 640;            // image size, 64 to 8192
  int height_px = 420;

  // The first problem found ("groups[2] (3 images): values is empty"), empty when valid.
  std::string Problem() const;
  bool Check() const { return Problem().empty(); }
};

// The five numbers a box shows, and the values beyond its whiskers.
struct BoxStatistics {
  double q1 = 0.0;      // 25th percentile (linear interpolation between order statistics)
  double median = 0.0;
  double q3 = 0.0;      // 75th percentile
  double whisker_low = 0.0;   // smallest value >= q1 - 1.5 IQR
  double whisker_high = 0.0;  // largest value <= q3 + 1.5 IQR
  std::vector<double> outliers;
};
// Throws std::invalid_argument for no values.
BoxStatistics ComputeBoxStatistics(std::vector<double> values);

// Whether the boxes need a logarithmic y axis to be seen: every value is positive and the
// largest is more than `factor` times some box's top (75th percentile). One run that failed by
// 30 cm among runs within 1 cm squashes every box into the bottom pixels of a linear axis, and
// a cost that fails on its own (an ablation's variant 30 cm off) squashes the others' boxes.
bool OutliersDwarfTheBoxes(const BoxPlot& plot, double factor = 20.0);

// Writes one chart. Throws std::invalid_argument naming the field for a plot that fails Check(),
// std::runtime_error when rendering or writing `png` fails.
void WriteBoxPlot(const BoxPlot& plot, const std::filesystem::path& png);
void WriteBoxPlot(const BoxPlot& plot, const std::filesystem::path& png,
                  OffscreenContext& context);

}  // namespace roadcalib::plots
