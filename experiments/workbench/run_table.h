// Runs of the calibrator grouped by a setting (number of images, ablation variant, offset size):
// the CSV of every run, the per-group summary, and the box plots of their errors (Fig. 9).
#pragma once

#include <filesystem>
#include <optional>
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
// The groups of a file RunsCsv wrote, in the file's order (the angles back in radians). Throws
// roadcalib::InputError naming the file and line when the header is not RunsCsv's or a cell is
// not a number or a status where RunsCsv writes one.
std::vector<RunGroup> ReadRunsCsv(const std::filesystem::path& file);
// Per group: runs, success rate, median / quartiles / maximum of both errors, mean time.
CsvTable SummaryCsv(const std::vector<RunGroup>& groups, const SuccessCriterion& success);
// The same summary as rows of the CSV (every digit).
std::vector<std::vector<std::string>> SummaryRows(const std::vector<RunGroup>& groups,
                                                  const SuccessCriterion& success);
std::vector<std::string> SummaryHeader();

// What an experiment's groups differ by, named from the file prefix of its runs (the box plots'
// axis and the captions' "per ..."), so a page merged from its parts names it as its parts do.
std::string GroupAxisName(const std::string& prefix);

// Box plots of the translation (m) and rotation (deg) errors, one box per group; returns the two
// files written into `folder` as PREFIX_translation.png and PREFIX_rotation.png.
std::vector<std::filesystem::path> WriteErrorBoxPlots(const std::vector<RunGroup>& groups,
                                                      const std::string& x_label,
                                                      const std::string& title,
                                                      const std::filesystem::path& folder,
                                                      const std::string& prefix);

// The size of each group's initial offsets (the norm of their translation) when every group's
// runs share one and no two groups share theirs, as the basin's sizes do; otherwise nullopt.
std::optional<std::vector<double>> GroupOffsetSizes(const std::vector<RunGroup>& groups);
// The success rate of each group against its offset size (`sizes`, from GroupOffsetSizes), the
// basin's curve: writes PREFIX_success.png into `folder` and returns it.
std::filesystem::path WriteSuccessRatePlot(const std::vector<RunGroup>& groups,
                                           const std::vector<double>& sizes,
                                           const SuccessCriterion& success,
                                           const std::filesystem::path& folder,
                                           const std::string& prefix);
// The page's "Success rate" section with that plot.
void AddSuccessRateSection(const std::filesystem::path& png, ExperimentPage* page);

// Writes PREFIX_runs.csv and PREFIX_summary.csv into `folder` (created if missing); returns them
// in that order.
std::vector<std::filesystem::path> WriteRunCsvs(const std::vector<RunGroup>& groups,
                                                const SuccessCriterion& success,
                                                const std::filesystem::path& folder,
                                                const std::string& prefix);

// The summary as a page table people read, a row per group (its first column headed `per`, what
// the groups differ by): successes of runs, the median, 75th percentile and worst of both errors
// (cm, deg; the worst translation and rotation may be two runs'), mean time.
void AddSummaryTable(const std::vector<RunGroup>& groups, const SuccessCriterion& success,
                     const std::string& per, ExperimentPage* page);

// The page of grouped runs: "Errors" with the two box plots (box_pngs from WriteErrorBoxPlots,
// captioned "... error per PER"), then "Summary" with the success criterion, the per-group
// table and links to the CSV files.
void AddRunSections(const std::vector<RunGroup>& groups, const SuccessCriterion& success,
                    const std::vector<std::filesystem::path>& box_pngs, const std::string& per,
                    const std::vector<std::filesystem::path>& csv, ExperimentPage* page);

}  // namespace roadcalib::experiments
