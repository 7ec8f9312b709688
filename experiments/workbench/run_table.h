// Runs of the calibrator grouped by a setting (number of images, ablation variant, offset size):
// the CSV of every run, the per-group summary, and the box plots of their errors (Fig. 9).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "experiments/workbench/output.h"
#include "experiments/workbench/workbench.h"

namespace roadcalib::experiments {

struct RunGroup {
  std::string label;  // e.g. "3 images", "edge alone"
  std::vector<RunRecord> runs;
};

// Every run: group, seed, initial offset, status, errors (total and per axis), evaluations, time.
CsvTable RunsCsv(const std::vector<RunGroup>& groups);
// Per group: runs, success rate, median / quartiles / maximum of both errors, mean time.
CsvTable SummaryCsv(const std::vector<RunGroup>& groups, const SuccessCriterion& success);
// The same summary as page rows.
std::vector<std::vector<std::string>> SummaryRows(const std::vector<RunGroup>& groups,
                                                  const SuccessCriterion& success);
std::vector<std::string> SummaryHeader();

// Box plots of the translation (m) and rotation (deg) errors, one box per group; returns the two
// files written into `folder` as PREFIX_translation.png and PREFIX_rotation.png.
std::vector<std::filesystem::path> WriteErrorBoxPlots(const std::vector<RunGroup>& groups,
                                                      const std::string& x_label,
                                                      const std::string& title,
                                                      const std::filesystem::path& folder,
                                                      const std::string& prefix);

}  // namespace roadcalib::experiments
