#include "report/result_plots.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <string>

#include "render/common/angles.h"
#include "render/geometry/rigid_transform.h"
#include "report/plots/line_plot.h"

namespace roadcalib {
namespace {

// 0 at the lowest value, 1 at the highest; a constant curve stays at 0.
std::vector<double> Normalised(const std::vector<double>& values) {
  const auto [low, high] = std::minmax_element(values.begin(), values.end());
  std::vector<double> out;
  for (const double v : values) out.push_back(*high > *low ? (v - *low) / (*high - *low) : 0.0);
  return out;
}

Eigen::Vector3d StageColour(int level) {
  if (level == kLateralGridLevel) return {0.85, 0.37, 0.01};
  if (level == kAlongRoadProbeLevel) return {0.0, 0.45, 0.95};
  if (level == kAlongRoadFitLevel) return {0.5, 0.5, 0.0};
  static const Eigen::Vector3d kLevels[] = {{0.20, 0.63, 0.17}, {0.46, 0.44, 0.70},
                                            {0.91, 0.16, 0.54}, {0.65, 0.46, 0.11}};
  return kLevels[level % 4];
}

}  // namespace

bool WriteUtilityPlot(const ImageSelection& selection, const std::filesystem::path& png) {
  if (selection.images.empty()) return false;
  plots::LinePlot plot;
  plot.title = "Utility U_I of every candidate image";
  plot.x_label = "frame";
  plot.y_label = "U_I";
  plot.width_px = 960;
  plot.height_px = 360;
  plots::Series all;
  all.name = "candidates";
  all.markers = true;
  all.line_width_px = 1.5;
  for (const ImageAnalysis& image : selection.images) {
    all.x.push_back(image.frame_index);
    all.y.push_back(image.utility);
  }
  plot.series.push_back(all);
  for (std::size_t r = 0; r < selection.selected.size(); ++r) {
    const ImageAnalysis& image = selection.images[selection.selected[r]];
    plots::Series chosen;
    chosen.name = r == 0 ? "chosen" : "";
    // Two equal points: VTK draws no line of fewer than two points, only this one's marker.
    chosen.x = {static_cast<double>(image.frame_index), static_cast<double>(image.frame_index)};
    chosen.y = {image.utility, image.utility};
    chosen.markers = true;
    chosen.line_width_px = 4.0;
    chosen.color_rgb = Eigen::Vector3d(0.84, 0.37, 0.0);
    plot.series.push_back(chosen);
  }
  plot.legend_position = plots::LegendPosition::kTopLeft;
  plots::WriteLinePlot(plot, png);
  return true;
}

bool WriteCostCurves(const std::vector<CostSweep>& sweeps, const std::filesystem::path& png) {
  if (sweeps.empty()) return false;
  std::vector<plots::LinePlot> grid;
  for (const CostSweep& sweep : sweeps) {
    const bool rotation = sweep.axis >= 3;
    const double scale = rotation ? kRadToDeg : 1.0;
    std::vector<double> x;
    for (const double offset : sweep.offsets) x.push_back(offset * scale);
    plots::LinePlot plot;
    plot.title = std::string("sweep of ") + kXyzRpyNames[sweep.axis];
    plot.x_label =
        std::string("offset of ") + kXyzRpyNames[sweep.axis] + (rotation ? " [deg]" : " [m]");
    plot.y_label = "cost, scaled to 0..1";
    plot.width_px = 520;
    plot.height_px = 360;
    for (std::size_t t = 0; t < sweep.names.size(); ++t) {
      plots::Series series;
      series.name = sweep.names[t];
      series.x = x;
      series.y = Normalised(sweep.terms[t]);
      series.markers = true;
      plot.series.push_back(series);
    }
    plots::Series total;
    total.name = "f_sum";
    total.x = x;
    total.y = Normalised(sweep.total);
    total.line_width_px = 3.5;
    total.color_rgb = Eigen::Vector3d(0.1, 0.1, 0.1);
    plot.series.push_back(total);
    plot.marker_x = 0.0;
    plot.marker_label = "optimum";
    plot.legend_position = plots::LegendPosition::kTopCenter;
    // The curves fill 0..1; the room above them holds the legend of the first cell, which would
    // otherwise cover the curves near the optimum. Every cell alike, so that they compare.
    plot.y_range = std::make_pair(0.0, 1.6);
    const double margin = 0.04 * (x.back() - x.front());
    plot.x_range = std::make_pair(x.front() - margin, x.back() + margin);
    plot.show_legend = grid.empty();  // one legend for the grid: the series are the same
    grid.push_back(plot);
  }
  plots::WritePlotGrid(grid, 3, png);
  return true;
}

bool WriteConvergencePlot(const std::vector<TraceEntry>& trace, const std::filesystem::path& png) {
  if (trace.empty()) return false;
  plots::LinePlot plot;
  // The plane-first stage's evaluations are left out: their f_plane alone would squash the axis.
  plot.title = "Convergence: f_sum at every evaluation after the plane-first stage";
  plot.x_label = "evaluation";
  plot.y_label = "f_sum";
  plot.width_px = 960;
  plot.height_px = 400;
  // One polyline per run of a stage, in the stage's colour, named once: a search restarted
  // from the probe or the cost curves runs the levels again, and one line per level would join
  // its runs across the evaluations between them.
  std::set<int> named;
  plots::Series best;
  best.name = "best so far";
  best.line_width_px = 2.5;
  best.color_rgb = Eigen::Vector3d(0.1, 0.1, 0.1);
  double lowest = 0.0;
  for (std::size_t i = 0; i < trace.size(); ++i) {
    const TraceEntry& entry = trace[i];
    if (entry.level == kPlaneFirstLevel) continue;
    const bool new_run = plot.series.empty() || entry.level != trace[i - 1].level;
    if (new_run) {
      plots::Series run;
      if (named.insert(entry.level).second) run.name = TraceStageName(entry.level);
      run.color_rgb = StageColour(entry.level);
      run.line_width_px = 1.0;
      plot.series.push_back(std::move(run));
      // f_sum of different levels differ (scale, blur): the best-so-far restarts at each run.
      lowest = entry.total;
    }
    plot.series.back().x.push_back(entry.evaluation);
    plot.series.back().y.push_back(entry.total);
    lowest = std::min(lowest, entry.total);
    best.x.push_back(entry.evaluation);
    best.y.push_back(lowest);
  }
  if (plot.series.empty()) return false;
  plot.series.push_back(best);
  plot.legend_position = plots::LegendPosition::kTopRight;
  plots::WriteLinePlot(plot, png);
  return true;
}

}  // namespace roadcalib
