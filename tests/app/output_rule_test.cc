// The output rule (docs/output-rule.md) as a user meets it: `roadcalib qa`, `select` and
// `calibrate` never destroy or write into a user's folder or a drive, fail at once on an --out
// they cannot write or that another run holds, and a failing run keeps a good calibration.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>

#include "calib/io/output_folder.h"
#include "tests/app/run_roadcalib.h"
#include "tests/render/sim/sim_test_drive.h"
#include "tests/test_support.h"

namespace roadcalib {
namespace {

namespace fs = std::filesystem;
using test::RunRoadcalib;

std::string ReadText(const fs::path& file) {
  std::ifstream in(file);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// Every entry under a folder, relative, with the bytes of its files.
std::map<std::string, std::string> Tree(const fs::path& folder) {
  std::map<std::string, std::string> tree;
  for (const auto& entry : fs::recursive_directory_iterator(folder)) {
    tree[entry.path().lexically_relative(folder).generic_string()] =
        entry.is_regular_file() ? ReadText(entry.path()) : std::string("<folder>");
  }
  return tree;
}

std::string Kitti() { return test::KittiRawDrive("0002").string(); }

TEST(OutputRule, QaIntoAFolderOfTheUsersIsRefusedAndEveryFileStays) {
  const fs::path dir = test::ScratchDir("output_rule_thesis");
  std::ofstream(dir / "thesis.tex") << "\\chapter{Results}\n";
  fs::create_directories(dir / "photos");
  std::ofstream(dir / "photos" / "figure1.png") << "not really a png";
  std::ofstream(dir / "index.html") << "<html>my own page</html>";  // once enough to lose it all
  const auto before = Tree(dir);
  const auto result = RunRoadcalib("qa " + Kitti() + " --frames 0:1 --out " + dir.string());
  EXPECT_EQ(result.exit_code, 2) << result.output;
  EXPECT_NE(result.output.find("roadcalib: error: " + dir.string() +
                               ": holds files roadcalib did not write"),
            std::string::npos)
      << result.output;
  EXPECT_EQ(Tree(dir), before);  // nothing removed, nothing written

  // With --overwrite it writes beside them and replaces only what it names.
  const auto again =
      RunRoadcalib("qa " + Kitti() + " --frames 0:1 --overwrite --out " + dir.string());
  ASSERT_EQ(again.exit_code, 0) << again.output;
  EXPECT_EQ(ReadText(dir / "thesis.tex"), "\\chapter{Results}\n");
  EXPECT_EQ(ReadText(dir / "photos" / "figure1.png"), "not really a png");
  EXPECT_NE(ReadText(dir / "index.html").find("Visual QA"), std::string::npos);
  EXPECT_TRUE(fs::exists(dir / "frame_000000_blend.jpg"));
  EXPECT_NE(ReadText(dir / kOutputMarkerName).find("command qa"), std::string::npos);
}

TEST(OutputRule, QaRunAgainReplacesOnlyTheFilesOfItsEarlierRun) {
  const fs::path dir = test::ScratchDir("output_rule_qa_again") / "qa";
  ASSERT_EQ(RunRoadcalib("qa " + Kitti() + " --frames 0:10 --images 2 --out " + dir.string()).exit_code, 0);
  EXPECT_TRUE(fs::exists(dir / "frame_000009_blend.jpg"));
  std::ofstream(dir / "notes.txt") << "mine";  // the user's, in roadcalib's folder
  const auto result = RunRoadcalib("qa " + Kitti() + " --frames 0:10 --images 1 --out " + dir.string());
  ASSERT_EQ(result.exit_code, 0) << result.output;
  EXPECT_TRUE(fs::exists(dir / "frame_000000_blend.jpg"));
  EXPECT_FALSE(fs::exists(dir / "frame_000009_blend.jpg"));  // its own earlier, stale file
  EXPECT_EQ(ReadText(dir / "notes.txt"), "mine");
  for (const auto& entry : fs::directory_iterator(dir)) {  // no staging or lock left behind
    EXPECT_EQ(entry.path().filename().string().find(kStagingPrefix), std::string::npos);
    EXPECT_NE(entry.path().filename(), kOutputLockName);
  }
}

TEST(OutputRule, SelectOrQaIntoTheirOwnDriveIsRefusedEvenWithOverwrite) {
  const auto& drive = sim::test::StraightTestDrive();
  const fs::path folder = drive.result.folder;
  const auto before = Tree(folder);
  for (const std::string command : {"select", "qa"}) {
    for (const std::string flag : {"", " --overwrite"}) {
      const auto result =
          RunRoadcalib(command + " " + folder.string() + " --out " + folder.string() + flag);
      EXPECT_EQ(result.exit_code, 2) << command << flag << ": " << result.output;
      EXPECT_NE(result.output.find(folder.string() + ": is the input drive"), std::string::npos)
          << result.output;
    }
  }
  // Nor around it (its parent) or inside it.
  const auto around = RunRoadcalib("qa " + folder.string() + " --overwrite --out " +
                                   folder.parent_path().string());
  EXPECT_EQ(around.exit_code, 2) << around.output;
  EXPECT_NE(around.output.find("contains the input"), std::string::npos) << around.output;
  const auto inside = RunRoadcalib("select " + folder.string() + " --out " + (folder / "qa").string());
  EXPECT_EQ(inside.exit_code, 2) << inside.output;
  EXPECT_NE(inside.output.find("lies inside the input"), std::string::npos) << inside.output;
  EXPECT_EQ(Tree(folder), before);  // the drive as it was: no index.html, no marker
}

TEST(OutputRule, AnotherDriveAsOutIsRefused) {
  const auto& drive = sim::test::StraightTestDrive();
  const auto result = RunRoadcalib("qa " + Kitti() + " --frames 0:1 --out " +
                                   drive.result.folder.string());
  EXPECT_EQ(result.exit_code, 2) << result.output;
  EXPECT_NE(result.output.find(drive.result.folder.string() + ": holds a drive (drive.yaml"),
            std::string::npos)
      << result.output;
  EXPECT_FALSE(fs::exists(drive.result.folder / "index.html"));
}

TEST(OutputRule, ASecondRunIntoAFolderInUseFailsAtOnce) {
  const fs::path dir = test::ScratchDir("output_rule_lock") / "out";
  OutputFolderOptions rule;
  rule.command = "calibrate";
  const OutputFolder held(dir, rule);  // as a calibration running into it would
  const auto start = std::chrono::steady_clock::now();
  const auto result = RunRoadcalib("calibrate " + Kitti() + " --out " + dir.string());
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(result.exit_code, 2) << result.output;
  EXPECT_NE(result.output.find(dir.string() + ": is in use by another roadcalib run (pid"),
            std::string::npos)
      << result.output;
  EXPECT_LT(seconds, 5.0);  // before loading the drive, let alone calibrating
  EXPECT_FALSE(fs::exists(dir / "calibration.json"));
}

TEST(OutputRule, AnUnwritableOutFailsBeforeAnyWork) {
  const fs::path scratch = test::ScratchDir("output_rule_unwritable");
  std::ofstream(scratch / "a_file") << "a file, not a folder";
  const fs::path out = scratch / "a_file" / "calibration";  // tests run as root: no chmod trick
  const auto start = std::chrono::steady_clock::now();
  const auto result = RunRoadcalib("calibrate " + Kitti() + " --out " + out.string());
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(result.exit_code, 2) << result.output;
  EXPECT_EQ(result.output.rfind("roadcalib: error: " + out.string() + ": cannot be created", 0), 0u)
      << result.output;
  EXPECT_EQ(std::count(result.output.begin(), result.output.end(), '\n'), 1)  // no progress at all
      << result.output;
  EXPECT_LT(seconds, 5.0);
  for (const std::string command : {"qa", "select"}) {
    const auto other = RunRoadcalib(command + " " + Kitti() + " --out " + out.string());
    EXPECT_EQ(other.exit_code, 2) << other.output;
    EXPECT_NE(other.output.find(out.string() + ": cannot be created"), std::string::npos)
        << other.output;
  }
}

TEST(OutputRule, AFailingCalibrationKeepsAGoodCalibrationJson) {
  const fs::path dir = test::ScratchDir("output_rule_keep") / "out";
  const std::string good = R"({"status": "converged", "note": "a good calibration"})";
  {
    OutputFolderOptions rule;
    rule.command = "calibrate";
    OutputFolder out(dir, rule);  // as an earlier `roadcalib calibrate` left it
    std::ofstream(out.Stage() / "calibration.json") << good;
    out.Commit("calibration");
    std::ofstream(out.Stage() / "report.html") << "the good calibration's report";
    out.Commit("report", {"report.html"});
  }
  const auto& drive = sim::test::StraightTestDrive();  // too short: the calibration fails at once
  const auto result = RunRoadcalib("calibrate " + drive.result.folder.string() + " --out " + dir.string());
  EXPECT_EQ(result.exit_code, 3) << result.output;
  EXPECT_NE(result.output.find("calibration    FAILED"), std::string::npos) << result.output;
  EXPECT_NE(result.output.find("kept           " + (dir / "calibration.json").string()),
            std::string::npos)
      << result.output;
  EXPECT_EQ(ReadText(dir / "calibration.json"), good);
  EXPECT_EQ(ReadText(dir / "report.html"), "the good calibration's report");
  const nlohmann::json failed = nlohmann::json::parse(ReadText(dir / "calibration.failed.json"));
  EXPECT_EQ(failed["status"], "failed");

  // Into a folder whose calibration failed too, a failed run replaces it as before; with
  // --no-report the earlier run's report, which describes another result, goes.
  const fs::path second = test::ScratchDir("output_rule_keep_failed") / "out";
  {
    OutputFolderOptions rule;
    rule.command = "calibrate";
    OutputFolder out(second, rule);
    std::ofstream(out.Stage() / "report.html") << "an earlier calibration's report";
    out.Commit("report", {"report.html"});
  }
  ASSERT_EQ(RunRoadcalib("calibrate " + drive.result.folder.string() + " --no-report --out " +
                         second.string()).exit_code, 3);
  EXPECT_EQ(nlohmann::json::parse(ReadText(second / "calibration.json"))["status"], "failed");
  EXPECT_FALSE(fs::exists(second / "calibration.failed.json"));
  EXPECT_FALSE(fs::exists(second / "report.html"));
}

// Every entry but the staging folders of runs that died (removed once they are a day old).
std::map<std::string, std::string> TreeWithoutStaging(const fs::path& folder) {
  std::map<std::string, std::string> tree = Tree(folder);
  for (auto it = tree.begin(); it != tree.end();) {
    it = it->first.rfind(kStagingPrefix, 0) == 0 ? tree.erase(it) : std::next(it);
  }
  return tree;
}

TEST(OutputRule, ACalibrationKilledWhileDrawingItsReportLeavesTheEarlierResultAsItWas) {
  const fs::path scratch = test::ScratchDir("output_rule_kill");
  const fs::path dir = scratch / "out";
  {
    OutputFolderOptions rule;
    rule.command = "calibrate";
    OutputFolder out(dir, rule);  // as an earlier `roadcalib calibrate` left it
    std::ofstream(out.Stage() / "calibration.json") << R"({"status": "converged"})";
    std::ofstream(out.Stage() / "extrinsic.txt") << "the earlier estimate";
    out.Commit("calibration");
    fs::create_directories(out.Stage() / "report_files");
    std::ofstream(out.Stage() / "report_files" / "overlay.png") << "the earlier overlay";
    std::ofstream(out.Stage() / "report.html") << "the earlier report";
    out.Commit("report", {"report.html"});
  }
  const auto before = TreeWithoutStaging(dir);
  // A short search on two images: what is tested is where the files are when the run dies.
  const fs::path config = scratch / "short_search.yaml";
  std::ofstream(config) << "optimizer: {max_evaluations_per_level: 10, restarts_from_cost_curves: 0,\n"
                           "            along_road_probe: false, along_road_fit: false}\n"
                           "images: 2\n";
  const std::string cue = "drawing the chosen images";
  const auto killed = test::RunRoadcalibAndKillAt(
      "calibrate " + sim::test::CalibrationTestDrive().result.folder.string() + " --config " +
          config.string() + " --no-sweep --no-checks --out " + dir.string(),
      cue);
  ASSERT_NE(killed.output.find(cue), std::string::npos) << killed.output;
  EXPECT_EQ(killed.exit_code, -1) << killed.output;
  // The new calibration was found and its report half drawn: neither replaced the earlier ones.
  // (The lock file stays; its lock went with the process.)
  auto after = TreeWithoutStaging(dir);
  after.erase(kOutputLockName);
  for (const auto& [path, bytes] : before) {
    EXPECT_TRUE(after.count(path) && after.at(path) == bytes) << path << " changed or went";
  }
  for (const auto& [path, bytes] : after) EXPECT_TRUE(before.count(path)) << path << " is new";
}

TEST(OutputRule, BadInputLeavesNoFolderBehind) {
  const fs::path dir = test::ScratchDir("output_rule_bad_input") / "out";
  const auto result = RunRoadcalib("qa /no/such/drive --out " + dir.string());
  EXPECT_EQ(result.exit_code, 2) << result.output;
  EXPECT_FALSE(fs::exists(dir));
}

}  // namespace
}  // namespace roadcalib
