#include "report/plots/line_plot.h"

#include <vtkAxis.h>
#include <vtkBrush.h>
#include <vtkChartLegend.h>
#include <vtkChartXY.h>
#include <vtkImageData.h>
#include <vtkPen.h>
#include <vtkPlot.h>
#include <vtkPlotLine.h>
#include <vtkPlotPoints.h>
#include <vtkTable.h>
#include <vtkTextProperty.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>

#include "report/plots/context_binding.h"
#include "report/plots/offscreen_context.h"
#include "report/plots/palette.h"
#include "report/plots/vtk_support.h"

namespace roadcalib::plots {
namespace {

constexpr int kMinSide = 64;
constexpr int kMaxSide = 8192;

bool AllFinite(const std::vector<double>& values) {
  return std::all_of(values.begin(), values.end(), [](double v) { return std::isfinite(v); });
}

// Renders one chart into the current context and reads it back.
vtkSmartPointer<vtkImageData> RenderChart(const LinePlot& plot) {
  // A second, small line under the title keeps a legend at the top of the plot area off it.
  internal::ChartCanvas canvas =
      internal::NewChartCanvas(plot.width_px, plot.height_px,
                               plot.title.empty() ? plot.title : plot.title + "\n ", plot.x_label,
                               plot.y_label, plot.log_y);
  vtkChartXY* chart = canvas.chart;
  const double scale = canvas.font_scale;
  chart->GetTitleProperties()->SetLineSpacing(0.6);

  double y_min = std::numeric_limits<double>::infinity();
  double y_max = -y_min;
  bool any_named = false;
  for (size_t i = 0; i < plot.series.size(); ++i) {
    const Series& series = plot.series[i];
    const Eigen::Vector3d color = series.color_rgb.value_or(internal::PaletteColor(i));
    // VTK refuses a line of one point (an error, so no PNG): that one is drawn as its marker.
    const bool one_point = series.x.size() == 1;
    const bool dots = one_point || !series.lines;
    vtkPlot* line = chart->AddPlot(dots ? vtkChart::POINTS : vtkChart::LINE);
    line->SetInputData(internal::XYTable(series.x, series.y), 0, 1);
    line->SetColor(color.x(), color.y(), color.z());
    line->SetWidth(static_cast<float>(series.line_width_px));
    line->SetLabel(series.name);
    line->SetLegendVisibility(!series.name.empty());
    any_named = any_named || !series.name.empty();
    if (auto* points = vtkPlotPoints::SafeDownCast(line)) {
      points->SetMarkerStyle(series.markers || dots ? vtkPlotPoints::CIRCLE : vtkPlotPoints::NONE);
      // A lone point stands for a whole curve, so it is drawn large enough to find at a glance.
      points->SetMarkerSize(static_cast<float>((one_point ? 7.0 : 4.0) * series.line_width_px));
    }
    for (double y : series.y) {
      y_min = std::min(y_min, y);
      y_max = std::max(y_max, y);
    }
  }
  if (plot.marker_x) {
    if (!(y_max > y_min)) {
      y_min -= 1.0;
      y_max += 1.0;
    }
    vtkPlot* marker = chart->AddPlot(vtkChart::LINE);
    marker->SetInputData(internal::XYTable({*plot.marker_x, *plot.marker_x}, {y_min, y_max}), 0, 1);
    marker->SetColor(0.35, 0.35, 0.35);
    marker->SetWidth(1.5f);
    marker->GetPen()->SetLineType(vtkPen::DASH_LINE);
    marker->SetLabel(plot.marker_label);
    marker->SetLegendVisibility(!plot.marker_label.empty());
    any_named = any_named || !plot.marker_label.empty();
  }

  chart->SetShowLegend(plot.show_legend && any_named);
  vtkChartLegend* legend = chart->GetLegend();
  legend->GetLabelProperties()->SetFontSize(static_cast<int>(std::lround(13 * scale)));
  switch (plot.legend_position) {
    case LegendPosition::kTopLeft:
      legend->SetHorizontalAlignment(vtkChartLegend::LEFT);
      break;
    case LegendPosition::kTopCenter:
      legend->SetHorizontalAlignment(vtkChartLegend::CENTER);
      break;
    case LegendPosition::kTopRight:
    case LegendPosition::kBottomRight:
      legend->SetHorizontalAlignment(vtkChartLegend::RIGHT);
      break;
    case LegendPosition::kBottomLeft:
      legend->SetHorizontalAlignment(vtkChartLegend::LEFT);
      break;
  }
  const bool bottom = plot.legend_position == LegendPosition::kBottomLeft ||
                      plot.legend_position == LegendPosition::kBottomRight;
  legend->SetVerticalAlignment(bottom ? vtkChartLegend::BOTTOM : vtkChartLegend::TOP);
  legend->GetBrush()->SetColor(255, 255, 255, 220);

  if (plot.y_range) {
    vtkAxis* left = chart->GetAxis(vtkAxis::LEFT);
    left->SetUnscaledRange(plot.y_range->first, plot.y_range->second);
    left->SetBehavior(vtkAxis::FIXED);
  }
  if (plot.x_range) {
    vtkAxis* bottom_axis = chart->GetAxis(vtkAxis::BOTTOM);
    bottom_axis->SetUnscaledRange(plot.x_range->first, plot.x_range->second);
    bottom_axis->SetBehavior(vtkAxis::FIXED);
  }
  return internal::RenderChartCanvas(canvas, plot.log_y);
}

void CheckPlots(const std::vector<LinePlot>& plots, const std::string& what) {
  for (size_t i = 0; i < plots.size(); ++i) {
    const std::string problem = plots[i].Problem();
    if (!problem.empty()) {
      throw std::invalid_argument(what + ": plot " + std::to_string(i) + " (\"" + plots[i].title +
                                  "\"): " + problem);
    }
  }
}

}  // namespace

std::string LinePlot::Problem() const {
  if (width_px < kMinSide || width_px > kMaxSide || height_px < kMinSide || height_px > kMaxSide) {
    return "width_px x height_px is " + std::to_string(width_px) + "x" + std::to_string(height_px) +
           ", expected 64..8192 each";
  }
  if (series.empty()) return "series is empty, expected at least one";
  // The range first: with a bad one, every y would seem to lie outside it.
  if (y_range && !(std::isfinite(y_range->first) && std::isfinite(y_range->second) &&
                   y_range->first < y_range->second && (!log_y || y_range->first > 0.0))) {
    return "y_range must be finite with low < high (and low > 0 with log_y)";
  }
  if (x_range && !(std::isfinite(x_range->first) && std::isfinite(x_range->second) &&
                   x_range->first < x_range->second)) {
    return "x_range must be finite with low < high";
  }
  for (size_t i = 0; i < series.size(); ++i) {
    const Series& s = series[i];
    const std::string where = "series[" + std::to_string(i) + "] (" + s.name + "): ";
    if (s.x.size() != s.y.size()) {
      return where + "x has " + std::to_string(s.x.size()) + " values, y has " +
             std::to_string(s.y.size());
    }
    if (s.x.empty()) return where + "x and y are empty";
    if (!AllFinite(s.x) || !AllFinite(s.y)) return where + "x or y holds NaN or infinity";
    if (log_y && std::any_of(s.y.begin(), s.y.end(), [](double v) { return v <= 0.0; })) {
      return where + "log_y needs every y > 0";
    }
    if (y_range && std::any_of(s.y.begin(), s.y.end(), [this](double v) {
          return v < y_range->first || v > y_range->second;
        })) {
      return where + "y lies outside y_range";
    }
    if (x_range && std::any_of(s.x.begin(), s.x.end(), [this](double v) {
          return v < x_range->first || v > x_range->second;
        })) {
      return where + "x lies outside x_range";
    }
    if (!(s.line_width_px > 0.0)) return where + "line_width_px must be > 0";
    if (s.color_rgb && (s.color_rgb->minCoeff() < 0.0 || s.color_rgb->maxCoeff() > 1.0)) {
      return where + "color_rgb components must lie in [0, 1]";
    }
  }
  if (marker_x && !std::isfinite(*marker_x)) return "marker_x is not finite";
  return {};
}

void WriteLinePlot(const LinePlot& plot, const std::filesystem::path& png) {
  WriteLinePlot(plot, png, OffscreenContext::Shared());
}

void WriteLinePlot(const LinePlot& plot, const std::filesystem::path& png,
                   OffscreenContext& context) {
  const std::string what = "WriteLinePlot(" + png.string() + ")";
  CheckPlots({plot}, what);
  internal::RenderToPng(context, plot.width_px, plot.height_px, what,
                        [&plot]() { return RenderChart(plot); }, png);
}

void WritePlotGrid(const std::vector<LinePlot>& plots, int columns,
                   const std::filesystem::path& png) {
  WritePlotGrid(plots, columns, png, OffscreenContext::Shared());
}

void WritePlotGrid(const std::vector<LinePlot>& plots, int columns,
                   const std::filesystem::path& png, OffscreenContext& context) {
  const std::string what = "WritePlotGrid(" + png.string() + ")";
  if (plots.empty()) throw std::invalid_argument(what + ": plots is empty");
  if (columns < 1) throw std::invalid_argument(what + ": columns must be >= 1");
  CheckPlots(plots, what);
  const int cell_width = plots[0].width_px;
  const int cell_height = plots[0].height_px;
  for (const LinePlot& plot : plots) {
    if (plot.width_px != cell_width || plot.height_px != cell_height) {
      throw std::invalid_argument(what + ": every plot must have the size of the first, " +
                                  std::to_string(cell_width) + "x" + std::to_string(cell_height));
    }
  }
  const int used_columns = std::min<int>(columns, static_cast<int>(plots.size()));
  const int rows = (static_cast<int>(plots.size()) + used_columns - 1) / used_columns;
  const int width = used_columns * cell_width;
  const int height = rows * cell_height;
  if (width > kMaxSide || height > kMaxSide) {
    throw std::invalid_argument(what + ": the grid would be " + std::to_string(width) + "x" +
                                std::to_string(height) + " pixels, more than 8192 a side");
  }

  internal::ContextBinding binding(context, cell_width, cell_height);
  internal::VtkMessageCapture messages;
  {
    auto grid = vtkSmartPointer<vtkImageData>::New();
    grid->SetDimensions(width, height, 1);
    grid->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
    auto* out = static_cast<unsigned char*>(grid->GetScalarPointer());
    std::memset(out, 255, static_cast<size_t>(width) * height * 3);
    for (size_t i = 0; i < plots.size(); ++i) {
      auto cell = RenderChart(plots[i]);
      const auto* in = static_cast<const unsigned char*>(cell->GetScalarPointer());
      const int column = static_cast<int>(i) % used_columns;
      const int row = static_cast<int>(i) / used_columns;
      // VTK images start at the bottom row: the first grid row is the top one.
      const int y0 = height - (row + 1) * cell_height;
      const int x0 = column * cell_width;
      for (int y = 0; y < cell_height; ++y) {
        std::memcpy(out + (static_cast<size_t>(y0 + y) * width + x0) * 3,
                    in + static_cast<size_t>(y) * cell_width * 3,
                    static_cast<size_t>(cell_width) * 3);
      }
    }
    internal::WritePng(grid, png);
  }
  messages.ThrowIfErrors(what);
}

}  // namespace roadcalib::plots
