#include "experiments/workbench/run_table.h"

#include <fmt/format.h>

#include <algorithm>

#include "report/plots/box_plot.h"

namespace roadcalib::experiments {
namespace {

const char* const kAxes[6] = {"x", "y", "z", "roll", "pitch", "yaw"};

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

}  // namespace

CsvTable RunsCsv(const std::vector<RunGroup>& groups) {
  std::vector<std::string> header = {"group", "run", "seed"};
  for (int a = 0; a < 6; ++a) header.push_back(std::string("offset_") + kAxes[a] + AxisUnit(a));
  for (const char* column : {"status", "initial_translation_error_m", "initial_rotation_error_deg",
                             "translation_error_m", "rotation_error_deg"}) {
    header.push_back(column);
  }
  for (int a = 0; a < 6; ++a) header.push_back(std::string("error_") + kAxes[a] + AxisUnit(a));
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
    int successes = 0;
    double seconds = 0.0;
    for (const RunRecord& run : group.runs) {
      successes += success.Accepts(run.error) ? 1 : 0;
      seconds += run.seconds;
    }
    const double n = static_cast<double>(group.runs.size());
    const std::vector<double> ts = TranslationErrors(group);
    const std::vector<double> rs = RotationErrorsDeg(group);
    const plots::BoxStatistics t = plots::ComputeBoxStatistics(ts);
    const plots::BoxStatistics r = plots::ComputeBoxStatistics(rs);
    rows.push_back({group.label, std::to_string(group.runs.size()), Number(successes / n),
                    Number(t.median), Number(t.q1), Number(t.q3),
                    Number(*std::max_element(ts.begin(), ts.end())), Number(r.median),
                    Number(r.q1), Number(r.q3), Number(*std::max_element(rs.begin(), rs.end())),
                    Number(seconds / n)});
  }
  return rows;
}

CsvTable SummaryCsv(const std::vector<RunGroup>& groups, const SuccessCriterion& success) {
  CsvTable table(SummaryHeader());
  for (auto& row : SummaryRows(groups, success)) table.AddRow(std::move(row));
  return table;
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
  page->Table(SummaryHeader(), SummaryRows(groups, success));
  page->DataFiles(csv);
}

}  // namespace roadcalib::experiments
