// Checks of what an experiment wrote, shared by the smoke tests: the CSV tables (read back as
// cells), that numbers are finite, and that the page shows PNGs that exist.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "experiments/workbench/experiment.h"

namespace roadcalib::experiments::test {

// The whole file as text (empty when it cannot be read).
std::string ReadText(const std::filesystem::path& file);

struct Csv {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  // The column's index; fails the test (and returns 0) when there is none.
  std::size_t Column(const std::string& name) const;
};

// Reads a CSV of unquoted cells (what the experiments write); every row as wide as the header.
Csv ReadCsv(const std::filesystem::path& file);

// Every cell of the listed columns parses as a finite number (empty cells only with allow_empty).
testing::AssertionResult NumbersAreFinite(const Csv& csv, const std::vector<std::string>& columns,
                                          bool allow_empty = false);

// The HTML exists, every PNG of the output exists, is not empty and is shown by the page
// (<img src="NAME">), every CSV exists and is linked from it, and no number on the page carries
// a binary round-off tail (3.0000000000000004).
testing::AssertionResult PageShowsOutputs(const ExperimentOutput& output);

}  // namespace roadcalib::experiments::test
