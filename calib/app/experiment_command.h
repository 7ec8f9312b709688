// `roadcalib experiment NAME --out DIR [--drive DRIVE]`: one experiment of the workbench
// (experiments/workbench, docs/experiments.md) on a simulated drive, or on the drive given.
// Writes DIR/NAME.html with its plots and CSV; exits 2 on bad input (unknown NAME, missing
// drive, a drive that cannot be calibrated).
#pragma once

#include <CLI/CLI.hpp>

namespace roadcalib::app {

void AddExperimentCommand(CLI::App* app);

}  // namespace roadcalib::app
