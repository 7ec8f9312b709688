// 2D line charts written as PNG (VTK vtkChartXY, rendered off-screen): the report's cost curves
// (one chart per swept parameter, one series per cost, as the paper's Fig. 8) and convergence
// plots (cost against evaluation).
#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace roadcalib::plots {

class OffscreenContext;

struct Series {
  std::string name;       // legend entry; empty: not in the legend
  std::vector<double> x;  // equal lengths, at least 1 point, all finite
  std::vector<double> y;
  std::optional<Eigen::Vector3d> color_rgb;  // components in [0, 1]; default: the palette
  double line_width_px = 2.0;
  bool markers = false;  // also draw a dot at each point
  bool lines = true;     // false: the dots alone (a scatter plot)
};

// Where the legend sits inside the plot area. Cost curves (minimum in the middle) read best with
// kTopCenter, decreasing convergence curves with kTopRight.
enum class LegendPosition { kTopLeft, kTopCenter, kTopRight, kBottomLeft, kBottomRight };

struct LinePlot {
  std::string title;
  std::string x_label;  // with units, e.g. "offset of tx [m]"
  std::string y_label;
  std::vector<Series> series;      // at least one
  std::optional<double> marker_x;  // a dashed vertical line, e.g. the optimum at 0
  std::string marker_label;        // its legend entry; empty: not in the legend
  bool show_legend = true;
  LegendPosition legend_position = LegendPosition::kTopRight;
  bool log_y = false;  // logarithmic y axis (all y must then be > 0)
  // A fixed y axis [low, high] instead of one fitted to the data: a rate reads against 0..1
  // whatever its values. Every y must lie inside it.
  std::optional<std::pair<double, double>> y_range;
  // Likewise a fixed x axis, e.g. with a margin so that the first and last points' markers are
  // not cut by the frame. Every x must lie inside it.
  std::optional<std::pair<double, double>> x_range;
  int width_px = 640;  // image size, 64 to 8192
  int height_px = 420;

  // The first problem found ("series[1] (ncc): x has 5 values, y has 4"), empty when valid.
  std::string Problem() const;
  bool Check() const { return Problem().empty(); }
};

// Writes one chart. Throws std::invalid_argument naming the field for a plot that fails Check(),
// std::runtime_error when rendering or writing `png` fails. Not for concurrent use of one context
// from several threads at once (calls are serialised by a lock).
void WriteLinePlot(const LinePlot& plot, const std::filesystem::path& png);
void WriteLinePlot(const LinePlot& plot, const std::filesystem::path& png,
                   OffscreenContext& context);

// Lays several charts out in one PNG, row by row, `columns` per row (e.g. 3 for the 2x3 grid of
// the six parameters). Every plot must have the same width_px and height_px: the cell size.
void WritePlotGrid(const std::vector<LinePlot>& plots, int columns,
                   const std::filesystem::path& png);
void WritePlotGrid(const std::vector<LinePlot>& plots, int columns,
                   const std::filesystem::path& png, OffscreenContext& context);

}  // namespace roadcalib::plots
