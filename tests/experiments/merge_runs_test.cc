// Reading runs back from their CSV and merging the parts of an experiment run apart: what is
// merged is what was written, in the parts' order, and parts that do not compare run by run
// (another offset for a seed, a group twice) are refused before anything is written.
#include "experiments/workbench/merge_runs.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "calib/io/input_error.h"
#include "experiments/workbench/run_table.h"
#include "tests/experiments/experiment_outputs.h"
#include "tests/test_support.h"

namespace roadcalib::experiments {
namespace {

using test::PageShowsOutputs;
using test::ReadText;

// A run as an experiment records it, its numbers all different, from seed's offset.
RunRecord SyntheticRun(std::uint64_t seed, double error_m, CalibrationResult::Status status) {
  RunRecord run;
  run.seed = seed;
  run.offset << 0.01 * seed, -0.02 * seed, 0.03, 0.001 * seed, -0.002, 0.003 * seed;
  run.status = status;
  run.initial_error = {0.3 + 0.01 * seed, 0.05, Vector6d::Constant(0.1)};
  run.error = {error_m, 0.0007 * seed, Vector6d::LinSpaced(6, -error_m, error_m)};
  run.evaluations = 100 + static_cast<int>(seed);
  run.final_cost = 1.5 / static_cast<double>(seed);
  run.seconds = 40.0 + static_cast<double>(seed);
  return run;
}

RunGroup SyntheticGroup(const std::string& label, double error_m, int runs = 3) {
  RunGroup group{label, {}};
  for (int i = 1; i <= runs; ++i) {
    group.runs.push_back(SyntheticRun(
        static_cast<std::uint64_t>(i), error_m * i,
        i == 2 ? CalibrationResult::Status::kNotConverged : CalibrationResult::Status::kConverged));
  }
  return group;
}

// An experiment's output folder holding these groups' runs CSV (and summary) as PREFIX.
std::filesystem::path WritePart(const std::string& name, const std::vector<RunGroup>& groups,
                                const std::string& prefix = "ablation_costs") {
  const std::filesystem::path folder = roadcalib::test::ScratchDir(name);
  WriteRunCsvs(groups, SuccessCriterion{}, folder, prefix);
  return folder;
}

// The basin's groups: the same seeded directions, every offset of a group of one size (`tenths`
// tenths of a metre and degrees).
RunGroup ScaledGroup(const std::string& label, double tenths) {
  RunGroup group = SyntheticGroup(label, 0.01);
  for (RunRecord& run : group.runs) {
    run.offset.head<3>() = run.offset.head<3>().normalized() * 0.1 * tenths;
    run.offset.tail<3>() = run.offset.tail<3>().normalized() * tenths * M_PI / 180.0;
  }
  return group;
}

void ExpectSameRuns(const RunGroup& expected, const RunGroup& actual) {
  EXPECT_EQ(actual.label, expected.label);
  ASSERT_EQ(actual.runs.size(), expected.runs.size());
  for (std::size_t i = 0; i < expected.runs.size(); ++i) {
    const RunRecord& e = expected.runs[i];
    const RunRecord& a = actual.runs[i];
    EXPECT_EQ(a.seed, e.seed);
    EXPECT_EQ(a.status, e.status);
    EXPECT_TRUE(a.offset.isApprox(e.offset, 1e-8));
    EXPECT_NEAR(a.initial_error.translation_m, e.initial_error.translation_m, 1e-9);
    EXPECT_NEAR(a.error.translation_m, e.error.translation_m, 1e-9);
    EXPECT_NEAR(a.error.rotation_rad, e.error.rotation_rad, 1e-10);
    EXPECT_TRUE(a.error.per_axis.isApprox(e.error.per_axis, 1e-8));
    EXPECT_EQ(a.evaluations, e.evaluations);
    EXPECT_NEAR(a.final_cost, e.final_cost, 1e-8);
    EXPECT_NEAR(a.seconds, e.seconds, 1e-7);
  }
}

void ExpectInputError(const std::function<void()>& run, const std::string& file,
                      const std::string& problem) {
  try {
    run();
    ADD_FAILURE() << "no error; expected one naming " << file;
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find(file), std::string::npos) << error.what();
    EXPECT_NE(std::string(error.what()).find(problem), std::string::npos) << error.what();
  }
}

TEST(CsvRows, ReadsBackWhatCsvTableWroteQuotesAndAll) {
  CsvTable table({"name", "value"});
  table.AddRow({"b,c \"d\"", "1"});
  table.AddRow({"two\nlines", ""});
  const auto file = roadcalib::test::ScratchDir("csv_rows") / "t.csv";
  table.Write(file);
  const std::vector<std::vector<std::string>> expected = {
      {"name", "value"}, {"b,c \"d\"", "1"}, {"two\nlines", ""}};
  std::vector<std::size_t> lines;
  EXPECT_EQ(ReadCsvRows(file, &lines), expected);
  EXPECT_EQ(lines, (std::vector<std::size_t>{1, 2, 3}));
  // Rows keep the lines they start on past a blank line and a quoted cell of two lines, with
  // "\r\n" line ends as with "\n".
  std::ofstream(file, std::ios::binary) << "h\r\n\r\n\"x\r\ny\"\r\nz\r\n";
  EXPECT_EQ(ReadCsvRows(file, &lines),
            (std::vector<std::vector<std::string>>{{"h"}, {"x\r\ny"}, {"z"}}));
  EXPECT_EQ(lines, (std::vector<std::size_t>{1, 3, 5}));
  std::ofstream(file) << "a,\"open\n";
  ExpectInputError([&] { ReadCsvRows(file); }, file.string(), "quoted cell is not closed");
  ExpectInputError([&] { ReadCsvRows(file.parent_path() / "missing.csv"); }, "missing.csv",
                   "cannot be read");
}

TEST(RunsCsv, ReadsBackTheGroupsItWroteInTheirOrder) {
  const std::vector<RunGroup> groups = {SyntheticGroup("edge+NID", 0.01),
                                        SyntheticGroup("all (default)", 0.002, 2)};
  const auto folder = WritePart("runs_csv_round_trip", groups);
  const std::vector<RunGroup> read = ReadRunsCsv(folder / "ablation_costs_runs.csv");
  ASSERT_EQ(read.size(), 2u);
  ExpectSameRuns(groups[0], read[0]);
  ExpectSameRuns(groups[1], read[1]);
}

TEST(RunsCsv, AMalformedRowNamesTheFileLineAndCell) {
  const auto folder = WritePart("runs_csv_malformed", {SyntheticGroup("edge", 0.01)});
  const auto file = folder / "ablation_costs_runs.csv";
  const std::string good = ReadText(file);
  const auto rewrite = [&](const std::string& from, const std::string& to) {
    std::string text = good;
    text.replace(text.find(from), from.size(), to);
    std::ofstream(file) << text;
  };
  rewrite("not converged", "stuck");
  ExpectInputError([&] { ReadRunsCsv(file); }, file.string(), "line 3: status 'stuck'");
  rewrite(",101,", ",10x1,");  // the first run's evaluations
  ExpectInputError([&] { ReadRunsCsv(file); }, file.string(),
                   "line 2, column evaluations: '10x1' is not a number");
  std::ofstream(file) << good.substr(0, good.rfind(','));  // the last run loses its time
  ExpectInputError([&] { ReadRunsCsv(file); }, file.string(), "line 4: 22 cells for 23 columns");
  // After a blank line the run of the second row is on the file's fourth line.
  std::string spaced = good;
  spaced.insert(spaced.find('\n') + 1, "\n");
  spaced.replace(spaced.find("not converged"), std::string("not converged").size(), "stuck");
  std::ofstream(file) << spaced;
  ExpectInputError([&] { ReadRunsCsv(file); }, file.string(), "line 4: status 'stuck'");
  std::ofstream(file) << "group,run\nedge,1\n";
  ExpectInputError([&] { ReadRunsCsv(file); }, file.string(), "line 1: not the header");
  std::ofstream(file) << good.substr(0, good.find('\n') + 1);
  ExpectInputError([&] { ReadRunsCsv(file); }, file.string(), "holds no runs");
}

TEST(MergeRuns, WritesThePartsGroupsInOrderAsOnePage) {
  const std::vector<RunGroup> first = {SyntheticGroup("all (default)", 0.003)};
  const std::vector<RunGroup> second = {SyntheticGroup("edge", 0.2), SyntheticGroup("NID", 0.01)};
  const auto a = WritePart("merge_part_a", first);
  const auto b = WritePart("merge_part_b", second);
  const auto out = roadcalib::test::ScratchDir("merge_out");
  const ExperimentOutput output = MergeRuns({a, b}, out);
  EXPECT_EQ(output.html, out / "ablation_costs.html");
  EXPECT_TRUE(PageShowsOutputs(output));
  EXPECT_FALSE(std::filesystem::exists(out / "ablation_costs_success.png"));  // one offset set
  const std::vector<RunGroup> merged = ReadRunsCsv(out / "ablation_costs_runs.csv");
  ASSERT_EQ(merged.size(), 3u);
  ExpectSameRuns(first[0], merged[0]);
  ExpectSameRuns(second[0], merged[1]);
  ExpectSameRuns(second[1], merged[2]);
  // The summary is the merged groups', as if they had run together: edge's errors are
  // 0.2, 0.4, 0.6 m, so its median is 0.4 m and none succeeds.
  const auto summary = ReadCsvRows(out / "ablation_costs_summary.csv");
  ASSERT_EQ(summary.size(), 4u);
  EXPECT_EQ(summary[2][0], "edge");
  EXPECT_EQ(summary[2][2], "0");
  EXPECT_NEAR(std::stod(summary[2][3]), 0.4, 1e-9);
  const std::string page = ReadText(output.html);
  EXPECT_NE(page.find("merged from 2 parts"), std::string::npos);
  EXPECT_NE(page.find("from the same seeded offsets;"), std::string::npos);
  EXPECT_NE(page.find("(edge, NID)"), std::string::npos);  // each part's groups, linked
  EXPECT_NE(page.find("merge_part_b/ablation_costs_runs.csv"), std::string::npos);
  EXPECT_NE(page.find("<td>edge</td><td>0/3</td>"), std::string::npos);
  ASSERT_EQ(output.summary.size(), 3u);
  EXPECT_EQ(output.summary[1].rfind("edge: median error 0.4 m", 0), 0u) << output.summary[1];
}

TEST(MergeRuns, PartsOfDifferentExperimentsAreMergedUnderAPlainName) {
  const auto a = WritePart("merge_named_a", {SyntheticGroup("default", 0.003)}, "accuracy");
  const auto b = WritePart("merge_named_b", {SyntheticGroup("edge", 0.2)});
  const auto out = roadcalib::test::ScratchDir("merge_named_out");
  EXPECT_EQ(MergeRuns({a, b}, out).html, out / "merged.html");
  EXPECT_TRUE(std::filesystem::exists(out / "merged_runs.csv"));
}

// The basin's sizes run apart (--variants) start from one set of directions at their sizes: they
// merge, but a group whose runs are not all scaled by the same factor does not.
TEST(MergeRuns, GroupsFromTheSameOffsetsScaledByOneFactorEachMerge) {
  const auto a = WritePart("merge_scaled_a", {ScaledGroup("0.4 m 4 deg", 4.0)}, "basin");
  const auto b =
      WritePart("merge_scaled_b",
                {ScaledGroup("0.8 m 8 deg", 8.0), ScaledGroup("1.0 m 10 deg", 10.0)}, "basin");
  const auto out = roadcalib::test::ScratchDir("merge_scaled_out");
  EXPECT_EQ(MergeRuns({a, b}, out).html, out / "basin.html");
  const std::vector<RunGroup> merged = ReadRunsCsv(out / "basin_runs.csv");
  ASSERT_EQ(merged.size(), 3u);
  EXPECT_EQ(merged[2].label, "1.0 m 10 deg");
  EXPECT_TRUE(std::filesystem::is_regular_file(out / "basin_success.png"));
  const std::string page = ReadText(out / "basin.html");
  EXPECT_NE(page.find("Success rate against the initial offset"), std::string::npos);
  EXPECT_NE(page.find("from the same seeded directions, each group at its size"),
            std::string::npos);
  // Its summary names what the groups differ by, as the basin's own page does.
  EXPECT_NE(page.find("<th>offset size</th><th>success</th>"), std::string::npos);

  RunGroup uneven = ScaledGroup("0.6 m 6 deg", 6.0);
  uneven.runs[2].offset *= 1.01;  // seed 3 a little farther out than the group's other runs
  const auto c = WritePart("merge_scaled_uneven", {uneven}, "basin");
  ExpectInputError(
      [&] {
        MergeRuns({a, c}, roadcalib::test::ScratchDir("merge_scaled_refused"));
      },
      "merge_scaled_uneven", "the run of seed 3 started from another offset");
}

TEST(MergeRuns, PartsThatDoNotCompareRunByRunAreRefusedAndNothingIsWritten) {
  const auto a = WritePart("merge_refused_a", {SyntheticGroup("edge", 0.2)});
  const auto twice = WritePart("merge_refused_twice", {SyntheticGroup("edge", 0.1)});
  RunGroup moved = SyntheticGroup("NID", 0.01);
  moved.runs[1].offset[2] += 0.05;  // seed 2 started elsewhere
  const auto elsewhere = WritePart("merge_refused_elsewhere", {moved});
  const auto empty = roadcalib::test::ScratchDir("merge_refused_empty");
  const auto out = roadcalib::test::ScratchDir("merge_refused_out") / "merged";

  ExpectInputError(
      [&] {
        MergeRuns({a, twice}, out);
      },
      "merge_refused_twice", "group 'edge' is also in");
  ExpectInputError(
      [&] {
        MergeRuns({a, elsewhere}, out);
      },
      "merge_refused_elsewhere", "the run of seed 2 started from another offset");
  ExpectInputError(
      [&] {
        MergeRuns({a, empty}, out);
      },
      "merge_refused_empty", "holds 0 files named PREFIX_runs.csv");
  ExpectInputError(
      [&] {
        MergeRuns({a, out.parent_path() / "nothing"}, out);
      },
      "nothing", "is not a folder");
  EXPECT_THROW(MergeRuns({a}, out), std::invalid_argument);
  EXPECT_FALSE(std::filesystem::exists(out));
}

}  // namespace
}  // namespace roadcalib::experiments
