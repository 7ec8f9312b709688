// `roadcalib experiment` as a user runs it: the list, bad input (a malformed --config among it),
// and one quick experiment on a drive given on the command line.
#include <gtest/gtest.h>

#include <fstream>

#include "tests/app/run_roadcalib.h"
#include "tests/experiments/experiment_outputs.h"
#include "tests/render/sim/sim_test_drive.h"
#include "tests/test_support.h"

namespace roadcalib {
namespace {

using test::RunRoadcalib;

TEST(ExperimentCommand, ListsTheExperiments) {
  const auto result = RunRoadcalib("experiment --list");
  EXPECT_EQ(result.exit_code, 0) << result.output;
  for (const char* name : {"sensitivity", "repeatability", "stereo", "ablation-costs",
                           "ablation-optimiser", "ablation-renderer", "ablation-images", "basin"}) {
    EXPECT_NE(result.output.find(name), std::string::npos) << name;
  }
}

TEST(ExperimentCommand, AnUnknownExperimentNamesTheKnownOnesAndExitsTwo) {
  const auto out = test::ScratchDir("experiment_command_unknown");
  const auto result = RunRoadcalib("experiment fig10 --out " + out.string());
  EXPECT_EQ(result.exit_code, 2) << result.output;
  EXPECT_NE(result.output.find("unknown experiment 'fig10'; expected one of: accuracy, sensitivity"),
            std::string::npos)
      << result.output;
}

TEST(ExperimentCommand, AMalformedConfigStopsItAtOnceNamingTheFileAndField) {
  const auto out = test::ScratchDir("experiment_command_config");
  const auto config = out / "config.yaml";
  std::ofstream(config) << "costs: {edges: sobel}\n";
  const auto result =
      RunRoadcalib("experiment accuracy --out " + (out / "run").string() + " --config " + config.string());
  EXPECT_EQ(result.exit_code, 2) << result.output;
  EXPECT_NE(result.output.find(config.string()), std::string::npos) << result.output;
  EXPECT_NE(result.output.find("field 'costs.edges': expected gradient, canny or paint"), std::string::npos)
      << result.output;
  // Nothing was simulated or written for the run.
  EXPECT_FALSE(std::filesystem::exists(out / "run"));
}

TEST(ExperimentCommand, AMissingDriveOrSizeExitsTwo) {
  const auto out = test::ScratchDir("experiment_command_missing");
  auto result = RunRoadcalib("experiment repeatability --out " + out.string() + " --drive " +
                             (out / "no_such_drive").string());
  EXPECT_EQ(result.exit_code, 2) << result.output;
  EXPECT_NE(result.output.find("no_such_drive"), std::string::npos) << result.output;
  result = RunRoadcalib("experiment repeatability --out " + out.string() + " --size huge");
  EXPECT_EQ(result.exit_code, 2) << result.output;
  EXPECT_NE(result.output.find("size 'huge' is not quick or full"), std::string::npos)
      << result.output;
}

TEST(ExperimentCommand, VariantsOutOfRangeOrForAnExperimentWithoutThemStopItAtOnce) {
  const auto out = test::ScratchDir("experiment_command_variants");
  auto result = RunRoadcalib("experiment ablation-renderer --out " + (out / "run").string() +
                             " --variants 2-4");
  EXPECT_EQ(result.exit_code, 2) << result.output;
  EXPECT_NE(result.output.find("ablation-renderer has 3 variants: 1 nearest-centre splat"),
            std::string::npos)
      << result.output;
  result = RunRoadcalib("experiment stereo --out " + (out / "run").string() + " --variants 1");
  EXPECT_EQ(result.exit_code, 2) << result.output;
  EXPECT_NE(result.output.find("stereo has none"), std::string::npos) << result.output;
  result = RunRoadcalib("experiment basin --out " + (out / "run").string() + " --variants 3");
  EXPECT_EQ(result.exit_code, 2) << result.output;
  EXPECT_NE(result.output.find("basin has 2 variants: 1 0.1 m 1 deg, 2 0.5 m 5 deg"),
            std::string::npos)
      << result.output;
  result =
      RunRoadcalib("experiment repeatability --out " + (out / "run").string() + " --variants 1,3");
  EXPECT_EQ(result.exit_code, 2) << result.output;
  EXPECT_NE(result.output.find("repeatability has 2 variants: 1 1 image, 2 2 images"),
            std::string::npos)
      << result.output;
  result =
      RunRoadcalib("experiment ablation-costs --out " + (out / "run").string() + " --variants 3-1");
  EXPECT_EQ(result.exit_code, 2) << result.output;
  EXPECT_NE(result.output.find("--variants '3-1' is not a list"), std::string::npos)
      << result.output;
  // Nothing was simulated or written.
  EXPECT_FALSE(std::filesystem::exists(out / "run"));
}

TEST(ExperimentCommand, ListsEachAblationsVariantsWithTheirNumbers) {
  const auto result = RunRoadcalib("experiment --list");
  EXPECT_EQ(result.exit_code, 0) << result.output;
  EXPECT_NE(result.output.find("   3  ray cast\n"), std::string::npos) << result.output;
  EXPECT_NE(result.output.find("  16  k_plane x5\n"), std::string::npos) << result.output;
  EXPECT_NE(result.output.find("  18  k_geometry x5\n"), std::string::npos) << result.output;
  EXPECT_NE(result.output.find("  10  1.0 m 10 deg\n"), std::string::npos) << result.output;
}

// Only the variants asked for run (the splat's other rule and the ray caster), and the page says
// that the others were left out.
TEST(ExperimentCommand, RunsTheRendererAblationsVariantsAskedForAndMergesThemWithAnotherPart) {
  const auto& drive = sim::test::CalibrationTestDrive();
  const auto out = test::ScratchDir("experiment_command_renderer");
  const auto result =
      RunRoadcalib("experiment ablation-renderer --threads 2 --variants 2-3 --drive " +
                   drive.result.folder.string() + " --out " + out.string());
  EXPECT_EQ(result.exit_code, 0) << result.output;
  EXPECT_EQ(result.output.find("variant 1 of 3"), std::string::npos) << result.output;
  EXPECT_NE(result.output.find("ablation_renderer, variant 2 of 3 (blended splat)"),
            std::string::npos)
      << result.output;
  EXPECT_NE(result.output.find("ablation_renderer, variant 3 of 3 (ray cast)"), std::string::npos)
      << result.output;
  EXPECT_NE(result.output.find("page           "), std::string::npos) << result.output;
  const experiments::test::Csv runs =
      experiments::test::ReadCsv(out / "ablation_renderer_runs.csv");
  ASSERT_EQ(runs.rows.size(), 2u);
  EXPECT_EQ(runs.rows[0][runs.Column("group")], "blended splat");
  EXPECT_EQ(runs.rows[1][runs.Column("group")], "ray cast");
  EXPECT_NE(experiments::test::ReadText(out / "ablation_renderer.html")
                .find("Only variants 2, 3 of its 3 are run here"),
            std::string::npos);
  EXPECT_TRUE(std::filesystem::is_regular_file(out / "ablation_renderer_translation.png"));

  // A second part from the same offsets (this one's runs under other labels), merged with it
  // into one page.
  const auto part = test::ScratchDir("experiment_command_renderer_part");
  std::string text = experiments::test::ReadText(out / "ablation_renderer_runs.csv");
  for (const std::string label : {"blended splat,", "ray cast,"}) {
    text.replace(text.find(label), label.size() - 1, label.substr(0, label.size() - 1) + " again");
  }
  std::ofstream(part / "ablation_renderer_runs.csv") << text;
  const auto merged = test::ScratchDir("experiment_command_renderer_merged");
  const auto merge = RunRoadcalib("experiment --merge " + out.string() + " " + part.string() +
                                  " --out " + merged.string());
  EXPECT_EQ(merge.exit_code, 0) << merge.output;
  EXPECT_NE(merge.output.find("merged         2 parts"), std::string::npos) << merge.output;
  EXPECT_NE(merge.output.find("ray cast again: median error"), std::string::npos) << merge.output;
  const experiments::test::Csv all =
      experiments::test::ReadCsv(merged / "ablation_renderer_runs.csv");
  ASSERT_EQ(all.rows.size(), 4u);
  EXPECT_EQ(all.rows[1][all.Column("group")], "ray cast");
  EXPECT_EQ(all.rows[3][all.Column("group")], "ray cast again");
  EXPECT_EQ(all.rows[3][all.Column("translation_error_m")],
            all.rows[1][all.Column("translation_error_m")]);
  EXPECT_TRUE(std::filesystem::is_regular_file(merged / "ablation_renderer.html"));
  // Merging reads finished runs: an experiment's name (or --drive, --config, --variants) with it
  // is refused, and so is a part twice.
  const auto twice = RunRoadcalib("experiment ablation-costs --merge " + out.string() + " " +
                                  part.string() + " --out " + (merged / "x").string());
  EXPECT_EQ(twice.exit_code, 2) << twice.output;
  EXPECT_NE(twice.output.find("it takes no experiment NAME"), std::string::npos) << twice.output;
  const auto same = RunRoadcalib("experiment --merge " + out.string() + " " + out.string() +
                                 " --out " + (merged / "x").string());
  EXPECT_EQ(same.exit_code, 2) << same.output;
  EXPECT_NE(same.output.find("group 'blended splat' is also in"), std::string::npos) << same.output;
  EXPECT_FALSE(std::filesystem::exists(merged / "x"));
}

}  // namespace
}  // namespace roadcalib
