// One page from the parts of an experiment run apart (`roadcalib experiment NAME --variants`
// in several sessions): their runs CSVs read back and written as one table, one summary and
// one pair of box plots, as if the groups had run together.
#pragma once

#include <filesystem>
#include <vector>

#include "experiments/workbench/experiment.h"

namespace roadcalib::experiments {

// Reads the one PREFIX_runs.csv of each folder (an experiment's output folder) and writes
// PREFIX_runs.csv, PREFIX_summary.csv, the box plots and PREFIX.html into `out` (PREFIX is the
// folders' own when they share it, else "merged"), and PREFIX_success.png when the groups differ
// by the size of their offsets (GroupOffsetSizes); the groups keep the folders' order. Parts
// compare run by run only when they started from the same offsets, or (the basin's sizes) each
// group from those offsets scaled by one factor, so a run whose seed another part started from a
// different offset, not so scaled, is refused, as is a group label in two parts. Every
// folder is read and checked before anything is written; throws roadcalib::InputError naming
// the folder or file. The page links each part's page relative to `page_folder` (default: out),
// the folder the page will be read from when `out` is a staging folder (OutputFolder::Stage).
ExperimentOutput MergeRuns(const std::vector<std::filesystem::path>& folders,
                           const std::filesystem::path& out,
                           const std::filesystem::path& page_folder = {});

}  // namespace roadcalib::experiments
