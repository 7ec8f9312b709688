#include "experiments/workbench/run_table.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <utility>

#include "calib/io/input_error.h"
#include "render/geometry/rigid_transform.h"
#include "report/plots/box_plot.h"
#include "report/plots/line_plot.h"

namespace roadcalib::experiments {
namespace {

std::vector<double> TranslationErrors(const RunGroup& group) {
  std::vector<double> values;
  for (const RunRecord& run : group.runs) values.push_back(run.error.translation_m);
  return values;
}

std::vector<double> RotationErrorsDeg(const RunGroup& group) {
  std::vector<double> values;
  for (const RunRecord& run : group.runs) values.push_back(run.error.rotation_rad * kRadToDeg);
  return values;
}

// A per-axis value in metres or degrees.
double AxisValue(const Vector6d& v, int axis) { return axis < 3 ? v[axis] : v[axis] * kRadToDeg; }
std::string AxisUnit(int axis) { return axis < 3 ? "_m" : "_deg"; }

// The inverse of AxisValue.
double AxisFromCsv(double value, int axis) { return axis < 3 ? value : value * kDegToRad; }

CalibrationResult::Status StatusFromCsv(const std::string& text, const std::string& where) {
  for (const auto status :
       {CalibrationResult::Status::kConverged, CalibrationResult::Status::kNotConverged,
        CalibrationResult::Status::kFailed}) {
    if (ToString(status) == text) return status;
  }
  throw std::invalid_argument(where + ": status '" + text +
                              "' is none of converged, not converged, failed");
}

double NumberFromCsv(const std::string& text, const std::string& where) {
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size()) {
    throw std::invalid_argument(where + ": '" + text + "' is not a number");
  }
  return value;
}

// What the summary says of one group.
struct GroupStats {
  std::size_t runs = 0;
  int successes = 0;
  plots::BoxStatistics translation, rotation;  // m, deg
  double translation_max = 0.0, rotation_max = 0.0;
  double mean_seconds = 0.0;
};

GroupStats StatsOf(const RunGroup& group, const SuccessCriterion& success) {
  GroupStats stats;
  stats.runs = group.runs.size();
  for (const RunRecord& run : group.runs) {
    stats.successes += success.Accepts(run.error) ? 1 : 0;
    stats.mean_seconds += run.seconds / static_cast<double>(stats.runs);
  }
  const std::vector<double> ts = TranslationErrors(group);
  const std::vector<double> rs = RotationErrorsDeg(group);
  stats.translation = plots::ComputeBoxStatistics(ts);
  stats.rotation = plots::ComputeBoxStatistics(rs);
  stats.translation_max = *std::max_element(ts.begin(), ts.end());
  stats.rotation_max = *std::max_element(rs.begin(), rs.end());
  return stats;
}

// "0.36 cm, 0.047 deg": an error pair as the page shows it.
std::string ErrorPair(double translation_m, double rotation_deg) {
  return fmt::format("{:.3g} cm, {:.2g} deg", 100.0 * translation_m, rotation_deg);
}

}  // namespace

CsvTable RunsCsv(const std::vector<RunGroup>& groups) {
  std::vector<std::string> header = {"group", "run", "seed"};
  for (int a = 0; a < 6; ++a) {
    header.push_back(std::string("offset_") + kXyzRpyNames[a] + AxisUnit(a));
  }
  for (const char* column : {"status", "initial_translation_error_m", "initial_rotation_error_deg",
                             "translation_error_m", "rotation_error_deg"}) {
    header.push_back(column);
  }
  for (int a = 0; a < 6; ++a) {
    header.push_back(std::string("error_") + kXyzRpyNames[a] + AxisUnit(a));
  }
  for (const char* column : {"evaluations", "final_cost", "seconds"}) header.push_back(column);
  CsvTable table(header);
  for (const RunGroup& group : groups) {
    for (std::size_t i = 0; i < group.runs.size(); ++i) {
      const RunRecord& run = group.runs[i];
      std::vector<std::string> row = {group.label, std::to_string(i + 1), std::to_string(run.seed)};
      for (int a = 0; a < 6; ++a) row.push_back(Number(AxisValue(run.offset, a)));
      row.push_back(ToString(run.status));
      row.push_back(Number(run.initial_error.translation_m));
      row.push_back(Number(run.initial_error.rotation_rad * kRadToDeg));
      row.push_back(Number(run.error.translation_m));
      row.push_back(Number(run.error.rotation_rad * kRadToDeg));
      for (int a = 0; a < 6; ++a) row.push_back(Number(AxisValue(run.error.per_axis, a)));
      row.push_back(std::to_string(run.evaluations));
      row.push_back(Number(run.final_cost));
      row.push_back(Number(run.seconds));
      table.AddRow(std::move(row));
    }
  }
  return table;
}

std::vector<RunGroup> ReadRunsCsv(const std::filesystem::path& file) {
  std::vector<std::size_t> lines;
  const std::vector<std::vector<std::string>> rows = ReadCsvRows(file, &lines);
  const std::vector<std::string> header = RunsCsv({}).header();
  if (rows.empty() || rows[0] != header) {
    throw InputError(file, fmt::format("line {}: not the header of an experiment's runs "
                                       "(group,run,seed,...)",
                                       rows.empty() ? 1 : lines[0]));
  }
  std::vector<RunGroup> groups;
  for (std::size_t r = 1; r < rows.size(); ++r) {
    const std::vector<std::string>& row = rows[r];
    const std::string line = fmt::format("line {}", lines[r]);
    if (row.size() != header.size()) {
      throw InputError(file,
                       fmt::format("{}: {} cells for {} columns", line, row.size(), header.size()));
    }
    try {
      std::size_t c = 0;
      const std::string& label = row[c++];
      ++c;  // the run's number within its group, rewritten on output
      RunRecord run;
      const double seed = NumberFromCsv(row[c], line + ", column " + header[c]);
      if (seed < 0.0 || seed != static_cast<double>(static_cast<std::uint64_t>(seed))) {
        throw std::invalid_argument(line + ": seed '" + row[c] + "' is not a whole number");
      }
      run.seed = static_cast<std::uint64_t>(seed);
      ++c;
      const auto next = [&]() {
        const double value = NumberFromCsv(row[c], line + ", column " + header[c]);
        ++c;
        return value;
      };
      for (int a = 0; a < 6; ++a) run.offset[a] = AxisFromCsv(next(), a);
      run.status = StatusFromCsv(row[c], line);
      ++c;
      run.initial_error.translation_m = next();
      run.initial_error.rotation_rad = next() * kDegToRad;
      run.error.translation_m = next();
      run.error.rotation_rad = next() * kDegToRad;
      for (int a = 0; a < 6; ++a) run.error.per_axis[a] = AxisFromCsv(next(), a);
      run.evaluations = static_cast<int>(next());
      run.final_cost = next();
      run.seconds = next();
      if (groups.empty() || groups.back().label != label) {
        for (const RunGroup& group : groups) {
          if (group.label == label) {
            throw std::invalid_argument(line + ": group '" + label +
                                        "' again after other groups' runs");
          }
        }
        groups.push_back({label, {}});
      }
      groups.back().runs.push_back(run);
    } catch (const std::invalid_argument& error) {
      throw InputError(file, error.what());
    }
  }
  if (groups.empty()) throw InputError(file, "holds no runs, only the header");
  return groups;
}

std::vector<std::string> SummaryHeader() {
  return {"group",
          "runs",
          "success_rate",
          "translation_error_median_m",
          "translation_error_q1_m",
          "translation_error_q3_m",
          "translation_error_max_m",
          "rotation_error_median_deg",
          "rotation_error_q1_deg",
          "rotation_error_q3_deg",
          "rotation_error_max_deg",
          "mean_seconds"};
}

std::vector<std::vector<std::string>> SummaryRows(const std::vector<RunGroup>& groups,
                                                  const SuccessCriterion& success) {
  std::vector<std::vector<std::string>> rows;
  for (const RunGroup& group : groups) {
    if (group.runs.empty()) continue;
    const GroupStats s = StatsOf(group, success);
    rows.push_back({group.label, std::to_string(s.runs),
                    Number(s.successes / static_cast<double>(s.runs)), Number(s.translation.median),
                    Number(s.translation.q1), Number(s.translation.q3), Number(s.translation_max),
                    Number(s.rotation.median), Number(s.rotation.q1), Number(s.rotation.q3),
                    Number(s.rotation_max), Number(s.mean_seconds)});
  }
  return rows;
}

CsvTable SummaryCsv(const std::vector<RunGroup>& groups, const SuccessCriterion& success) {
  CsvTable table(SummaryHeader());
  for (auto& row : SummaryRows(groups, success)) table.AddRow(std::move(row));
  return table;
}

std::string GroupAxisName(const std::string& prefix) {
  if (prefix == "basin") return "offset size";
  if (prefix == "repeatability") return "number of images";
  if (prefix.rfind("ablation_", 0) == 0) return "variant";
  return "group";  // parts of different experiments merged
}

std::vector<std::filesystem::path> WriteErrorBoxPlots(const std::vector<RunGroup>& groups,
                                                      const std::string& x_label,
                                                      const std::string& title,
                                                      const std::filesystem::path& folder,
                                                      const std::string& prefix) {
  plots::BoxPlot translation;
  translation.title = title + ": translation error";
  translation.x_label = x_label;
  translation.y_label = "translation error [m]";
  plots::BoxPlot rotation = translation;
  rotation.title = title + ": rotation error";
  rotation.y_label = "rotation error [deg]";
  for (const RunGroup& group : groups) {
    if (group.runs.empty()) continue;
    translation.groups.push_back({group.label, TranslationErrors(group)});
    rotation.groups.push_back({group.label, RotationErrorsDeg(group)});
  }
  // Many groups (the ablations) need room for their labels.
  const int width = std::max(640, 110 * static_cast<int>(translation.groups.size()));
  translation.width_px = rotation.width_px = std::min(width, 2400);
  translation.log_y = plots::OutliersDwarfTheBoxes(translation);
  rotation.log_y = plots::OutliersDwarfTheBoxes(rotation);
  const std::filesystem::path t_png = folder / (prefix + "_translation.png");
  const std::filesystem::path r_png = folder / (prefix + "_rotation.png");
  plots::WriteBoxPlot(translation, t_png);
  plots::WriteBoxPlot(rotation, r_png);
  return {t_png, r_png};
}

std::optional<std::vector<double>> GroupOffsetSizes(const std::vector<RunGroup>& groups) {
  // The CSV's 9 significant digits of one size read back within 1e-8 of it.
  constexpr double kSame = 1e-7;
  std::vector<double> sizes;
  for (const RunGroup& group : groups) {
    if (group.runs.empty()) return std::nullopt;
    const double size = group.runs.front().offset.head<3>().norm();
    for (const RunRecord& run : group.runs) {
      if (std::abs(run.offset.head<3>().norm() - size) > kSame) return std::nullopt;
    }
    for (double other : sizes) {
      if (std::abs(other - size) <= kSame) return std::nullopt;
    }
    sizes.push_back(size);
  }
  if (sizes.empty()) return std::nullopt;
  return sizes;
}

std::filesystem::path WriteSuccessRatePlot(const std::vector<RunGroup>& groups,
                                           const std::vector<double>& sizes,
                                           const SuccessCriterion& success,
                                           const std::filesystem::path& folder,
                                           const std::string& prefix) {
  plots::LinePlot rate;
  rate.title = "Basin of convergence";
  // The rotation grows with the translation (OffsetsOfSize): its ratio, from the largest size.
  const std::size_t largest =
      static_cast<std::size_t>(std::max_element(sizes.begin(), sizes.end()) - sizes.begin());
  const Vector6d& offset = groups.at(largest).runs.at(0).offset;
  rate.x_label = "initial offset [m]";
  if (sizes[largest] > 0.0) {
    rate.x_label += fmt::format(" (and {:.3g} deg per m)",
                                offset.tail<3>().norm() * kRadToDeg / sizes[largest]);
  }
  rate.y_label = "success rate";
  plots::Series series;
  series.markers = true;
  for (std::size_t g = 0; g < groups.size(); ++g) {
    int successes = 0;
    for (const RunRecord& run : groups[g].runs) successes += success.Accepts(run.error) ? 1 : 0;
    series.x.push_back(sizes.at(g));
    series.y.push_back(static_cast<double>(successes) / static_cast<double>(groups[g].runs.size()));
  }
  // A rate reads against the whole of 0..1, with a margin so that a rate of 0 or 1 is not drawn
  // on the frame.
  rate.y_range = std::make_pair(-0.05, 1.05);
  // And the first and last sizes' markers clear of the frame.
  const auto [smallest, biggest] = std::minmax_element(sizes.begin(), sizes.end());
  const double margin = 0.05 * (*biggest - *smallest);
  if (margin > 0.0) rate.x_range = std::make_pair(*smallest - margin, *biggest + margin);
  rate.show_legend = false;
  rate.series = {series};
  const std::filesystem::path png = folder / (prefix + "_success.png");
  plots::WriteLinePlot(rate, png);
  return png;
}

void AddSuccessRateSection(const std::filesystem::path& png, ExperimentPage* page) {
  page->Section("Success rate");
  page->Figure(png.filename().string(), "Success rate against the initial offset");
}

std::vector<std::filesystem::path> WriteRunCsvs(const std::vector<RunGroup>& groups,
                                                const SuccessCriterion& success,
                                                const std::filesystem::path& folder,
                                                const std::string& prefix) {
  std::filesystem::create_directories(folder);
  const std::vector<std::filesystem::path> csv = {folder / (prefix + "_runs.csv"),
                                                  folder / (prefix + "_summary.csv")};
  RunsCsv(groups).Write(csv[0]);
  SummaryCsv(groups, success).Write(csv[1]);
  return csv;
}

void AddRunSections(const std::vector<RunGroup>& groups, const SuccessCriterion& success,
                    const std::vector<std::filesystem::path>& box_pngs, const std::string& per,
                    const std::vector<std::filesystem::path>& csv, ExperimentPage* page) {
  page->Section("Errors");
  page->Figure(box_pngs.at(0).filename().string(), "Translation error per " + per);
  page->Figure(box_pngs.at(1).filename().string(), "Rotation error per " + per);
  page->Section("Summary");
  page->Paragraph(fmt::format("Success: within {:g} m and {:g} deg of the reference.",
                              success.translation_m, success.rotation_rad * kRadToDeg));
  AddSummaryTable(groups, success, per, page);
  page->DataFiles(csv);
}

void AddSummaryTable(const std::vector<RunGroup>& groups, const SuccessCriterion& success,
                     const std::string& per, ExperimentPage* page) {
  std::vector<std::vector<std::string>> rows;
  for (const RunGroup& group : groups) {
    if (group.runs.empty()) continue;
    const GroupStats s = StatsOf(group, success);
    rows.push_back({group.label, fmt::format("{}/{}", s.successes, s.runs),
                    ErrorPair(s.translation.median, s.rotation.median),
                    ErrorPair(s.translation.q3, s.rotation.q3),
                    ErrorPair(s.translation_max, s.rotation_max),
                    fmt::format("{:.0f} s", s.mean_seconds)});
  }
  page->Table({per, "success", "median error", "75th percentile", "worst error", "mean time"},
              rows);
}

}  // namespace roadcalib::experiments
