// The experiments workbench (issue 8): programs that reproduce the paper's evaluation (Fig. 8,
// Fig. 9, Table I) and ablations for cost design. Each experiment runs on one drive (a simulated
// one unless the user gives another), writes its data as CSV and an HTML page with its plots
// into one folder, and reports progress through a callback (the library never prints).
#pragma once

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "calib/calibration_options.h"
#include "calib/io/drive.h"
#include "render/common/progress.h"

namespace roadcalib::experiments {

// quick: a smoke test's size (seconds to a minute on 2 cores, numbers not meaningful);
// full: the paper's size (hours; docs/experiments.md gives each one's estimated run time).
enum class ExperimentSize { kQuick, kFull };
ExperimentSize ParseExperimentSize(const std::string& text);  // throws std::invalid_argument
std::string ToString(ExperimentSize size);

// The command's --variants: numbers from 1 and inclusive ranges, comma-separated ("1-4,9"),
// sorted and without repeats. Throws std::invalid_argument naming the text when malformed.
std::vector<int> ParseVariantNumbers(const std::string& text);

struct ExperimentInput {
  const Drive* drive = nullptr;  // the calibrated camera
  // The same drive with the stereo partner as the calibrated camera (Table I needs both);
  // only set for experiments whose needs_partner is true.
  const Drive* partner_drive = nullptr;
  ExperimentSize size = ExperimentSize::kQuick;
  std::filesystem::path out;  // created when missing; files in it are overwritten
  ProgressCallback progress;
  // Applied to every calibration's options after the size's (the command's --config): empty
  // keeps the defaults. Variants of an ablation change their own field on top of it.
  std::function<void(CalibrationOptions*)> tune_options;
  std::string tune_options_source;  // what tune_options applies (the --config file), for the page
  // An ablation's variants (the basin's offset sizes, repeatability's numbers of images) to run,
  // numbered from 1 in the order they run (`roadcalib experiment --list` shows them); empty: all.
  // Lets a long experiment run in parts, each from the same offsets (the basin's: the same
  // directions).
  std::vector<int> variants;
};

struct ExperimentOutput {
  std::filesystem::path html;
  std::vector<std::filesystem::path> csv;
  std::vector<std::filesystem::path> png;
  std::vector<std::string> summary;  // a few lines worth printing at the end
  double seconds = 0.0;              // wall time
};

struct ExperimentInfo {
  std::string name;  // the command's NAME
  std::string description;
  bool needs_partner = false;
  std::function<ExperimentOutput(const ExperimentInput&)> run;
  // An ablation's variants (the basin's offset sizes, repeatability's numbers of images) for this
  // input's size and options, in the order they run; empty (no function) for the other experiments.
  std::function<std::vector<std::string>(const ExperimentInput&)> variants;
};

// Every experiment, in the order of docs/experiments.md.
const std::vector<ExperimentInfo>& Experiments();
// nullptr when no experiment has that name.
const ExperimentInfo* FindExperiment(const std::string& name);

// Throws std::invalid_argument, listing the experiment's variants with their numbers, when
// `numbers` (ExperimentInput::variants) holds one outside 1..names.size().
void CheckVariantNumbers(const std::string& experiment, const std::vector<std::string>& names,
                         const std::vector<int>& numbers);
// The same for an experiment and input before any work; any number is refused for an
// experiment without variants.
void CheckVariants(const ExperimentInfo& info, const ExperimentInput& input);
// The indices (from 0) of the variants to run, in their order: all when `numbers` is empty, else
// those it numbers (from 1). Checked as CheckVariantNumbers does.
std::vector<std::size_t> ChosenVariants(const std::string& experiment,
                                        const std::vector<std::string>& names,
                                        const std::vector<int>& numbers);
// The chosen variants' numbers (from 1) as a page writes them: "2, 3".
std::string VariantNumbers(const std::vector<std::size_t>& chosen);
// For the page, when only some of `count` variants ran: " Only variants 2, 3 of its 3 are run
// here (the command's --variants)."; empty when all ran.
std::string ChosenVariantsNote(const std::vector<std::size_t>& chosen, std::size_t count);

}  // namespace roadcalib::experiments
