// `roadcalib experiment` run as a user runs it: its --config is read before any work.
#include <gtest/gtest.h>

#include <fstream>

#include "tests/app/run_roadcalib.h"
#include "tests/test_support.h"

namespace roadcalib {
namespace {

using test::RunRoadcalib;

TEST(ExperimentCommand, AMalformedConfigStopsItAtOnceNamingTheFileAndField) {
  const auto out = test::ScratchDir("experiment_command_config");
  const auto config = out / "config.yaml";
  std::ofstream(config) << "costs: {edges: sobel}\n";
  const auto result =
      RunRoadcalib("experiment accuracy --out " + (out / "run").string() + " --config " + config.string());
  EXPECT_EQ(result.exit_code, 2) << result.output;
  EXPECT_NE(result.output.find(config.string()), std::string::npos) << result.output;
  EXPECT_NE(result.output.find("field 'costs.edges': expected gradient or canny"), std::string::npos)
      << result.output;
  // Nothing was simulated or written for the run.
  EXPECT_FALSE(std::filesystem::exists(out / "run"));
}

}  // namespace
}  // namespace roadcalib
