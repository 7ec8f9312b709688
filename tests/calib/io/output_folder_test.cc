// The output rule (calib/io/output_folder.h, docs/output-rule.md): what an OutputFolder refuses,
// what it writes, what it removes (only files it listed) and how it locks.
#include "calib/io/output_folder.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <set>
#include <string>

#include "calib/io/input_error.h"
#include "tests/test_support.h"

namespace roadcalib {
namespace {

namespace fs = std::filesystem;

std::string ReadText(const fs::path& file) {
  std::ifstream in(file);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

void WriteText(const fs::path& file, const std::string& text) {
  fs::create_directories(file.parent_path());
  std::ofstream(file) << text;
}

// Every entry under a folder, relative, with the contents of the files.
std::map<std::string, std::string> Tree(const fs::path& folder) {
  std::map<std::string, std::string> tree;
  for (const auto& entry : fs::recursive_directory_iterator(folder)) {
    tree[entry.path().lexically_relative(folder).generic_string()] =
        entry.is_regular_file() ? ReadText(entry.path()) : std::string("<folder>");
  }
  return tree;
}

OutputFolderOptions Rule(const std::string& command = "test", bool overwrite = false,
                         std::vector<fs::path> inputs = {}) {
  OutputFolderOptions rule;
  rule.command = command;
  rule.overwrite = overwrite;
  rule.inputs = std::move(inputs);
  return rule;
}

// The InputError message of opening `dir`, or "" when it opens.
std::string Refusal(const fs::path& dir, const OutputFolderOptions& rule) {
  try {
    OutputFolder out(dir, rule);
  } catch (const InputError& error) {
    return error.what();
  }
  return "";
}

TEST(OutputFolder, ANewFolderIsMarkedAndCommittedFilesMoveIntoPlace) {
  const fs::path dir = test::ScratchDir("output_folder_new") / "out";
  {
    OutputFolder out(dir, Rule("qa"));
    EXPECT_TRUE(fs::is_regular_file(dir / kOutputMarkerName));  // marked before any output
    EXPECT_TRUE(fs::is_regular_file(dir / kOutputLockName));
    const fs::path staging = out.Stage();
    EXPECT_EQ(staging.parent_path(), dir);
    EXPECT_EQ(staging.filename().string().rfind(kStagingPrefix, 0), 0u);
    EXPECT_NE(staging.filename().string().find(std::to_string(::getpid())), std::string::npos);
    WriteText(staging / "index.html", "page");
    WriteText(staging / "figures" / "a.png", "a");
    EXPECT_FALSE(fs::exists(dir / "index.html"));  // nothing in place before the commit
    const std::vector<fs::path> moved = out.Commit("qa", {"index.html"});
    ASSERT_EQ(moved.size(), 2u);
    EXPECT_EQ(moved.back(), dir / "index.html");  // the page last
    EXPECT_FALSE(fs::exists(staging));
    EXPECT_EQ(out.Files("qa"), (std::set<std::string>{"figures/a.png", "index.html"}));
  }
  EXPECT_FALSE(fs::exists(dir / kOutputLockName));  // let go of and removed
  const std::string marker = ReadText(dir / kOutputMarkerName);
  EXPECT_NE(marker.find("command qa\n"), std::string::npos) << marker;
  EXPECT_NE(marker.find("file qa figures/a.png\n"), std::string::npos) << marker;
  EXPECT_NE(marker.find("file qa index.html\n"), std::string::npos) << marker;
  EXPECT_EQ(Tree(dir), (std::map<std::string, std::string>{{kOutputMarkerName, marker},
                                                           {"figures", "<folder>"},
                                                           {"figures/a.png", "a"},
                                                           {"index.html", "page"}}));
}

TEST(OutputFolder, AFolderOfTheUsersIsRefusedAndKeptAsItWas) {
  const fs::path dir = test::ScratchDir("output_folder_user");
  WriteText(dir / "thesis.tex", "\\chapter{Results}");
  WriteText(dir / "photos" / "holiday.jpg", "jpeg");
  WriteText(dir / "index.html", "my own page");
  const auto before = Tree(dir);
  const std::string refusal = Refusal(dir, Rule("qa"));
  EXPECT_NE(refusal.find(dir.string() + ": holds files roadcalib did not write"), std::string::npos)
      << refusal;
  EXPECT_NE(refusal.find("--overwrite"), std::string::npos) << refusal;
  EXPECT_EQ(Tree(dir), before);  // nothing written, nothing removed

  // With --overwrite roadcalib writes beside them: only the files it names are replaced.
  {
    OutputFolder out(dir, Rule("qa", true));
    WriteText(out.Stage() / "index.html", "roadcalib's page");
    WriteText(out.Stage() / "frame.png", "png");
    out.Commit("qa", {"index.html"});
  }
  EXPECT_EQ(ReadText(dir / "thesis.tex"), "\\chapter{Results}");
  EXPECT_EQ(ReadText(dir / "photos" / "holiday.jpg"), "jpeg");
  EXPECT_EQ(ReadText(dir / "index.html"), "roadcalib's page");
  // A later run of the same command removes its own earlier files, never the user's.
  {
    OutputFolder out(dir, Rule("qa"));  // marked now: no --overwrite needed
    WriteText(out.Stage() / "index.html", "again");
    out.Commit("qa", {"index.html"});
  }
  EXPECT_FALSE(fs::exists(dir / "frame.png"));
  EXPECT_EQ(ReadText(dir / "thesis.tex"), "\\chapter{Results}");
  EXPECT_EQ(ReadText(dir / "photos" / "holiday.jpg"), "jpeg");
}

TEST(OutputFolder, ADriveFolderIsRefusedUnlessOverwrite) {
  const fs::path scratch = test::ScratchDir("output_folder_drives");
  WriteText(scratch / "native" / "drive.yaml", "roadcalib_drive: 1\n");
  fs::create_directories(scratch / "kitti" / "image_00" / "data");
  fs::create_directories(scratch / "kitti" / "velodyne_points" / "data");
  WriteText(scratch / "odometry" / "calib.txt", "P0: 1\n");
  WriteText(scratch / "odometry" / "times.txt", "0\n");
  for (const char* name : {"native", "kitti", "odometry"}) {
    const fs::path drive = scratch / name;
    const auto before = Tree(drive);
    const std::string refusal = Refusal(drive, Rule());
    EXPECT_NE(refusal.find(drive.string() + ": holds a drive ("), std::string::npos) << refusal;
    EXPECT_EQ(Tree(drive), before) << name;
  }
  // The KITTI sample drives themselves (read-only data: only refused, never written).
  const std::string kitti = Refusal(test::KittiRawDrive("0002"), Rule());
  EXPECT_NE(kitti.find("a KITTI raw drive"), std::string::npos) << kitti;
  // With --overwrite a drive that is not an input may be written into (the simulator's rerun).
  EXPECT_EQ(Refusal(scratch / "native", Rule("simulate", true)), "");
  EXPECT_TRUE(fs::exists(scratch / "native" / "drive.yaml"));
}

TEST(OutputFolder, TheInputDriveIsRefusedEvenWithOverwrite) {
  const fs::path scratch = test::ScratchDir("output_folder_input");
  const fs::path drive = scratch / "data" / "drive";
  WriteText(drive / "drive.yaml", "roadcalib_drive: 1\n");
  const auto before = Tree(scratch);
  for (const bool overwrite : {false, true}) {
    const std::string same = Refusal(drive, Rule("qa", overwrite, {drive}));
    EXPECT_NE(same.find("is the input drive"), std::string::npos) << same;
    // Named otherwise (a relative path, a trailing separator), it is still the input.
    const std::string other = Refusal(drive / "", Rule("qa", overwrite, {scratch / "data" / ".." / "data" / "drive"}));
    EXPECT_NE(other.find("is the input drive"), std::string::npos) << other;
    const std::string around = Refusal(scratch / "data", Rule("qa", overwrite, {drive}));
    EXPECT_NE(around.find("contains the input"), std::string::npos) << around;
    const std::string inside = Refusal(drive / "qa", Rule("qa", overwrite, {drive}));
    EXPECT_NE(inside.find("lies inside the input"), std::string::npos) << inside;
  }
  EXPECT_EQ(Tree(scratch), before);
  // A sibling of the drive is fine.
  EXPECT_EQ(Refusal(scratch / "data" / "qa", Rule("qa", false, {drive})), "");
}

TEST(OutputFolder, ASecondHolderOfTheLockIsRefusedAtOnce) {
  const fs::path dir = test::ScratchDir("output_folder_lock") / "out";
  {
    OutputFolder first(dir, Rule("calibrate"));
    const auto start = std::chrono::steady_clock::now();
    const std::string refusal = Refusal(dir, Rule("qa"));
    EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(1));
    EXPECT_NE(refusal.find(dir.string() + ": is in use by another roadcalib run (pid " +
                           std::to_string(::getpid()) + ", roadcalib calibrate)"),
              std::string::npos)
        << refusal;
    EXPECT_TRUE(fs::exists(dir / kOutputMarkerName));  // the refused run took nothing away
    WriteText(first.Stage() / "calibration.json", "{}");
    first.Commit("calibration");
  }
  // Once the first has ended the folder is free again.
  EXPECT_EQ(Refusal(dir, Rule("qa")), "");
  EXPECT_TRUE(fs::exists(dir / "calibration.json"));
}

TEST(OutputFolder, AnUnwritableFolderFailsBeforeAnything) {
  const fs::path scratch = test::ScratchDir("output_folder_unwritable");
  WriteText(scratch / "a_file", "not a folder");
  const std::string below_a_file = Refusal(scratch / "a_file" / "out", Rule());
  EXPECT_NE(below_a_file.find((scratch / "a_file" / "out").string() + ": cannot be created"),
            std::string::npos)
      << below_a_file;
  const std::string a_file = Refusal(scratch / "a_file", Rule());
  EXPECT_NE(a_file.find("exists and is not a folder"), std::string::npos) << a_file;
  EXPECT_EQ(ReadText(scratch / "a_file"), "not a folder");
}

TEST(OutputFolder, ARunThatCommitsNothingTakesBackWhatItMade) {
  const fs::path scratch = test::ScratchDir("output_folder_failed");
  {
    OutputFolder out(scratch / "new" / "deeper", Rule());
    WriteText(out.Stage() / "half.png", "half");
  }  // destroyed without a commit, as when the run fails
  EXPECT_FALSE(fs::exists(scratch / "new"));
  fs::create_directories(scratch / "empty");
  { OutputFolder out(scratch / "empty", Rule()); }
  EXPECT_TRUE(fs::is_directory(scratch / "empty"));
  EXPECT_TRUE(fs::is_empty(scratch / "empty"));
  // A folder an earlier run wrote keeps its marker and files.
  {
    OutputFolder out(scratch / "written", Rule());
    WriteText(out.Stage() / "result.txt", "good");
    out.Commit("result");
  }
  const auto before = Tree(scratch / "written");
  {
    OutputFolder out(scratch / "written", Rule());
    WriteText(out.Stage() / "result.txt", "half");
  }
  EXPECT_EQ(Tree(scratch / "written"), before);
}

TEST(OutputFolder, GroupsKeepEachOthersFilesAndForgetRemovesOnlyListedOnes) {
  const fs::path dir = test::ScratchDir("output_folder_groups") / "out";
  {
    OutputFolder out(dir, Rule("calibrate"));
    WriteText(out.Stage() / "calibration.json", "1");
    out.Commit("calibration");
    WriteText(out.Stage() / "report.html", "r");
    WriteText(out.Stage() / "report_files" / "a.png", "a");
    WriteText(out.Stage() / "report_files" / "b.png", "b");
    out.Commit("report", {"report.html"});
  }
  WriteText(dir / "report_files" / "my_notes.txt", "mine");  // the user's, in roadcalib's folder
  {
    OutputFolder out(dir, Rule("report"));
    WriteText(out.Stage() / "report.html", "r2");
    WriteText(out.Stage() / "report_files" / "a.png", "a2");
    out.Commit("report", {"report.html"});
  }
  EXPECT_EQ(ReadText(dir / "calibration.json"), "1");  // another group's
  EXPECT_EQ(ReadText(dir / "report_files" / "a.png"), "a2");
  EXPECT_FALSE(fs::exists(dir / "report_files" / "b.png"));  // stale, listed as the report's
  EXPECT_EQ(ReadText(dir / "report_files" / "my_notes.txt"), "mine");
  const std::string marker = ReadText(dir / kOutputMarkerName);
  EXPECT_NE(marker.find("command calibrate\ncommand report\n"), std::string::npos) << marker;
  {
    OutputFolder out(dir, Rule("report"));
    out.Forget("report");
  }
  EXPECT_FALSE(fs::exists(dir / "report.html"));
  EXPECT_FALSE(fs::exists(dir / "report_files" / "a.png"));
  EXPECT_EQ(ReadText(dir / "report_files" / "my_notes.txt"), "mine");  // and so its folder stays
  EXPECT_EQ(ReadText(dir / "calibration.json"), "1");
}

TEST(OutputFolder, AListedFileTheUserReplacedByAFolderOrLinkIsLeftAlone) {
  const fs::path dir = test::ScratchDir("output_folder_replaced") / "out";
  {
    OutputFolder out(dir, Rule());
    WriteText(out.Stage() / "a.png", "a");
    WriteText(out.Stage() / "b.png", "b");
    out.Commit("g");
  }
  fs::remove(dir / "a.png");
  WriteText(dir / "a.png" / "inside.txt", "the user's now");
  WriteText(dir.parent_path() / "target.txt", "elsewhere");
  fs::remove(dir / "b.png");
  fs::create_symlink(dir.parent_path() / "target.txt", dir / "b.png");
  {
    OutputFolder out(dir, Rule());
    out.Forget("g");
  }
  EXPECT_EQ(ReadText(dir / "a.png" / "inside.txt"), "the user's now");
  EXPECT_TRUE(fs::is_symlink(dir / "b.png"));
  EXPECT_EQ(ReadText(dir.parent_path() / "target.txt"), "elsewhere");
}

TEST(OutputFolder, ATamperedOrForeignMarkerDoesNotMakeAFolderRoadcalibs) {
  const fs::path dir = test::ScratchDir("output_folder_foreign");
  WriteText(dir / kOutputMarkerName, "something else\nfile g ../outside.txt\n");
  WriteText(dir / "data.csv", "1,2");
  EXPECT_NE(Refusal(dir, Rule()).find("holds files roadcalib did not write"), std::string::npos);
  // A marker listing a path outside the folder never removes it.
  const fs::path marked = test::ScratchDir("output_folder_tampered") / "out";
  WriteText(marked.parent_path() / "outside.txt", "keep");
  WriteText(marked / kOutputMarkerName, "roadcalib-output 1\nfile g ../outside.txt\nfile g /etc/hostname\n");
  {
    OutputFolder out(marked, Rule());
    EXPECT_TRUE(out.Files("g").empty());
    out.Forget("g");
  }
  EXPECT_EQ(ReadText(marked.parent_path() / "outside.txt"), "keep");
}

TEST(OutputFolder, TemporariesAreNamedPerRunAndOnlyDayOldOnesOfRoadcalibAreRemoved) {
  const fs::path file = "/tmp/x/calibration.json";
  const fs::path a = TemporaryName(file), b = TemporaryName(file);
  EXPECT_NE(a, b);
  EXPECT_EQ(a.filename().string().rfind("calibration.json.partial-" + std::to_string(::getpid()) + "-", 0), 0u);

  const fs::path dir = test::ScratchDir("output_folder_stale") / "out";
  { OutputFolder out(dir, Rule()); WriteText(out.Stage() / "x", "x"); out.Commit("g"); }
  const std::string other = std::string(kStagingPrefix) + "1-00000001";
  const std::string old = std::string(kStagingPrefix) + "2-00000002";
  const std::string foreign = std::string(kStagingPrefix) + "3-00000003";
  WriteText(dir / other / ".roadcalib-staging", "pid 1, roadcalib qa\n");  // another live run's
  WriteText(dir / other / "index.html", "half");
  WriteText(dir / old / ".roadcalib-staging", "pid 2, roadcalib qa\n");  // a run that died
  WriteText(dir / old / "index.html", "half");
  fs::last_write_time(dir / old / ".roadcalib-staging",
                      fs::file_time_type::clock::now() - std::chrono::hours(48));
  WriteText(dir / foreign / "mine.txt", "no staging sign: not roadcalib's");
  fs::last_write_time(dir / foreign, fs::file_time_type::clock::now() - std::chrono::hours(48));
  { OutputFolder out(dir, Rule()); }
  EXPECT_TRUE(fs::exists(dir / other / "index.html"));
  EXPECT_FALSE(fs::exists(dir / old));
  EXPECT_EQ(ReadText(dir / foreign / "mine.txt"), "no staging sign: not roadcalib's");
}

}  // namespace
}  // namespace roadcalib
