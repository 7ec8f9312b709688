#include "report/plots/box_plot.h"

#include <vtkAxis.h>
#include <vtkChartXY.h>
#include <vtkDoubleArray.h>
#include <vtkImageData.h>
#include <vtkPlot.h>
#include <vtkPlotPoints.h>
#include <vtkStringArray.h>
#include <vtkTable.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "report/plots/offscreen_context.h"
#include "report/plots/palette.h"
#include "report/plots/vtk_support.h"

namespace roadcalib::plots {
namespace {

constexpr int kMinSide = 64;
constexpr int kMaxSide = 8192;
constexpr double kHalfWidth = 0.3;  // of a box, in group spacings

// The p-quantile of sorted values, interpolated linearly between order statistics.
double Quantile(const std::vector<double>& sorted, double p) {
  const double position = p * static_cast<double>(sorted.size() - 1);
  const auto below = static_cast<std::size_t>(std::floor(position));
  const std::size_t above = std::min(below + 1, sorted.size() - 1);
  const double f = position - static_cast<double>(below);
  return sorted[below] + f * (sorted[above] - sorted[below]);
}

// A polyline through the points in their order (a box outline runs back on itself in x).
void AddLine(vtkChartXY* chart, const std::vector<double>& x, const std::vector<double>& y,
             const Eigen::Vector3d& color, float width) {
  vtkPlot* line = chart->AddPlot(vtkChart::LINE);
  line->SetInputData(internal::XYTable(x, y), 0, 1);
  line->SetColor(color.x(), color.y(), color.z());
  line->SetWidth(width);
  line->SetLegendVisibility(false);
  if (auto* points = vtkPlotPoints::SafeDownCast(line)) points->SetMarkerStyle(vtkPlotPoints::NONE);
}

vtkSmartPointer<vtkImageData> RenderChart(const BoxPlot& plot) {
  internal::ChartCanvas canvas = internal::NewChartCanvas(
      plot.width_px, plot.height_px, plot.title, plot.x_label, plot.y_label, plot.log_y);
  vtkChartXY* chart = canvas.chart;
  chart->SetShowLegend(false);
  vtkAxis* bottom = chart->GetAxis(vtkAxis::BOTTOM);

  const Eigen::Vector3d median_color(0.85, 0.1, 0.1);  // the paper's red median line
  auto positions = vtkSmartPointer<vtkDoubleArray>::New();
  auto labels = vtkSmartPointer<vtkStringArray>::New();
  for (std::size_t i = 0; i < plot.groups.size(); ++i) {
    const double x = static_cast<double>(i + 1);
    positions->InsertNextValue(x);
    labels->InsertNextValue(plot.groups[i].label);
    const BoxStatistics s = ComputeBoxStatistics(plot.groups[i].values);
    const Eigen::Vector3d color = internal::PaletteColor(0);
    const double l = x - kHalfWidth;
    const double r = x + kHalfWidth;
    AddLine(chart, {l, r, r, l, l}, {s.q1, s.q1, s.q3, s.q3, s.q1}, color, 2.0f);
    AddLine(chart, {l, r}, {s.median, s.median}, median_color, 2.5f);
    AddLine(chart, {x, x}, {s.q3, s.whisker_high}, color, 1.5f);
    AddLine(chart, {x, x}, {s.q1, s.whisker_low}, color, 1.5f);
    const double cap = 0.5 * kHalfWidth;
    AddLine(chart, {x - cap, x + cap}, {s.whisker_high, s.whisker_high}, color, 1.5f);
    AddLine(chart, {x - cap, x + cap}, {s.whisker_low, s.whisker_low}, color, 1.5f);
    if (!s.outliers.empty()) {
      vtkPlot* dots = chart->AddPlot(vtkChart::POINTS);
      dots->SetInputData(internal::XYTable(std::vector<double>(s.outliers.size(), x), s.outliers), 0, 1);
      dots->SetColor(0.3, 0.3, 0.3);
      dots->SetLegendVisibility(false);
      if (auto* points = vtkPlotPoints::SafeDownCast(dots)) {
        points->SetMarkerStyle(vtkPlotPoints::CIRCLE);
        points->SetMarkerSize(6.0f);
      }
    }
  }
  // The y range with room above the largest value, so that an outlier's dot is not cut in half
  // by the frame (VTK's automatic range ends at it).
  double low = plot.groups.front().values.front();
  double high = low;
  for (const BoxGroup& group : plot.groups) {
    for (double v : group.values) {
      low = std::min(low, v);
      high = std::max(high, v);
    }
  }
  vtkAxis* left = chart->GetAxis(vtkAxis::LEFT);
  if (plot.log_y) {
    left->SetUnscaledRange(low / 1.5, high * 1.5);
  } else {
    const double pad = 0.06 * std::max(high - std::min(low, 0.0), 1e-12);
    left->SetUnscaledRange(low >= 0.0 ? 0.0 : low - pad, high + pad);
  }
  left->SetBehavior(vtkAxis::FIXED);
  bottom->SetCustomTickPositions(positions, labels);
  bottom->SetBehavior(vtkAxis::FIXED);
  bottom->SetRange(0.5, static_cast<double>(plot.groups.size()) + 0.5);
  bottom->SetGridVisible(false);

  return internal::RenderChartCanvas(canvas, plot.log_y);
}

}  // namespace

BoxStatistics ComputeBoxStatistics(std::vector<double> values) {
  if (values.empty()) throw std::invalid_argument("ComputeBoxStatistics: no values");
  std::sort(values.begin(), values.end());
  BoxStatistics s;
  s.q1 = Quantile(values, 0.25);
  s.median = Quantile(values, 0.5);
  s.q3 = Quantile(values, 0.75);
  const double reach = 1.5 * (s.q3 - s.q1);
  s.whisker_low = s.q1;
  s.whisker_high = s.q3;
  for (double v : values) {
    if (v < s.q1 - reach || v > s.q3 + reach) {
      s.outliers.push_back(v);
    } else {
      s.whisker_low = std::min(s.whisker_low, v);
      s.whisker_high = std::max(s.whisker_high, v);
    }
  }
  return s;
}

bool OutliersDwarfTheBoxes(const BoxPlot& plot, double factor) {
  double largest = 0.0;
  double lowest_box = std::numeric_limits<double>::infinity();
  for (const BoxGroup& group : plot.groups) {
    if (group.values.empty()) continue;
    for (double v : group.values) {
      if (!(v > 0.0)) return false;
      largest = std::max(largest, v);
    }
    lowest_box = std::min(lowest_box, ComputeBoxStatistics(group.values).q3);
  }
  return largest > factor * lowest_box;
}

std::string BoxPlot::Problem() const {
  if (width_px < kMinSide || width_px > kMaxSide || height_px < kMinSide || height_px > kMaxSide) {
    return "width_px x height_px is " + std::to_string(width_px) + "x" + std::to_string(height_px) +
           ", expected 64..8192 each";
  }
  if (groups.empty()) return "groups is empty, expected at least one";
  for (std::size_t i = 0; i < groups.size(); ++i) {
    const BoxGroup& g = groups[i];
    const std::string where = "groups[" + std::to_string(i) + "] (" + g.label + "): ";
    if (g.values.empty()) return where + "values is empty";
    for (double v : g.values) {
      if (!std::isfinite(v)) return where + "values holds NaN or infinity";
      if (log_y && v <= 0.0) return where + "log_y needs every value > 0";
    }
  }
  return {};
}

void WriteBoxPlot(const BoxPlot& plot, const std::filesystem::path& png) {
  WriteBoxPlot(plot, png, OffscreenContext::Shared());
}

void WriteBoxPlot(const BoxPlot& plot, const std::filesystem::path& png,
                  OffscreenContext& context) {
  const std::string what = "WriteBoxPlot(" + png.string() + ")";
  const std::string problem = plot.Problem();
  if (!problem.empty()) throw std::invalid_argument(what + ": " + problem);
  internal::RenderToPng(context, plot.width_px, plot.height_px, what,
                        [&plot]() { return RenderChart(plot); }, png);
}

}  // namespace roadcalib::plots
