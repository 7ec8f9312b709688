// `roadcalib report DIR`: the report rebuilt from DIR's files, with the drive and without it.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>

#include "report/calibration_report.h"
#include "tests/report/browser.h"
#include "tests/report/report_test_fixture.h"
#include "tests/test_support.h"

namespace roadcalib::test {
namespace {

namespace fs = std::filesystem;

int RunCommand(const std::string& arguments, std::string* output) {
  const std::string command = std::string(ROADCALIB_EXECUTABLE) + " " + arguments + " 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return -1;
  char buffer[4096];
  while (std::fgets(buffer, sizeof(buffer), pipe)) *output += buffer;
  const int status = pclose(pipe);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(ReportCommand, RebuildsTheReportFromItsFolderWithAndWithoutTheDrive) {
  const CalibratedDrive& c = CalibratedTestDrive();
  const fs::path dir = ScratchDir("report_command");
  // As `roadcalib calibrate` leaves it: the report (which marks the folder as roadcalib's), the JSON.
  const CalibrationReportSummary first = WriteCalibrationReport(*c.drive, c.result, c.record, {}, dir);
  WriteJsonFile(CalibrationToJson(c.result, c.record), dir / "calibration.json");
  const std::string original = ReadText(dir / "report.html");
  fs::remove(dir / "report.html");
  fs::remove_all(dir / "report_files");

  // From the JSON and the recorded drive: every figure drawn again; with --single-file, also one
  // page with every picture inside it, which loads in chromium with no folder beside it.
  std::string output;
  ASSERT_EQ(RunCommand("report " + dir.string() + " --single-file", &output), 0) << output;
  const std::string rebuilt = ReadText(dir / "report.html");
  EXPECT_NE(output.find("report_single_file.html"), std::string::npos) << output;
  const std::string single = ReadText(dir / "report_single_file.html");
  // (Counted with find: std::regex recurses per character and overflows the stack on a picture
  // of a megabyte.)
  const int pictures = Count(rebuilt, "<img ");
  EXPECT_GT(pictures, 0);
  EXPECT_EQ(Count(single, "<img "), pictures);
  EXPECT_EQ(Count(single, "src=\"data:image/jpeg;base64,") + Count(single, "src=\"data:image/png;base64,"),
            pictures);
  EXPECT_EQ(single.find("report_files/"), std::string::npos);
  const fs::path alone = ScratchDir("report_command_single_alone");
  fs::copy_file(dir / "report_single_file.html", alone / "page.html", fs::copy_options::overwrite_existing);
  const BrowserResult page = LoadPage(alone / "page.html");
  EXPECT_TRUE(page.Ok()) << page.Summary();
  EXPECT_TRUE(UnresolvedImages(rebuilt, dir).empty());
  EXPECT_EQ(ImageSources(rebuilt), ImageSources(original));
  EXPECT_NE(rebuilt.find("data-verdict=\"" + ToString(first.verdict.level) + "\""), std::string::npos);
  // The numbers come from the JSON: the same estimate is shown.
  const std::size_t at = original.find("<b>xyz</b>");
  ASSERT_NE(at, std::string::npos);
  EXPECT_NE(rebuilt.find(original.substr(at, 60)), std::string::npos);

  // The drive is gone: the report is rebuilt, keeping the pictures that need it, and says so.
  nlohmann::json json = nlohmann::json::parse(ReadText(dir / "calibration.json"));
  json["drive"]["source"] = (dir / "no_such_drive").string();
  WriteJsonFile(json, dir / "calibration.json");
  output.clear();
  ASSERT_EQ(RunCommand("report " + dir.string(), &output), 0) << output;
  const std::string kept = ReadText(dir / "report.html");
  EXPECT_NE(kept.find("the drive could not be read"), std::string::npos);
  EXPECT_NE(kept.find("kept from the earlier report"), std::string::npos);
  EXPECT_TRUE(UnresolvedImages(kept, dir).empty());
  EXPECT_EQ(ImageSources(kept), ImageSources(original));
  EXPECT_FALSE(fs::exists(dir / "report_single_file.html")) << "a single-file page of the earlier report stays";

  // Nothing to keep either: the page still renders, naming what is missing instead of broken links.
  fs::remove_all(dir / "report_files");
  output.clear();
  ASSERT_EQ(RunCommand("report " + dir.string() + " --no-drive", &output), 0) << output;
  const std::string bare = ReadText(dir / "report.html");
  EXPECT_TRUE(UnresolvedImages(bare, dir).empty());
  EXPECT_NE(bare.find("report_files/cost_curves.png"), std::string::npos);
  EXPECT_EQ(bare.find("report_files/map_view.jpg"), std::string::npos);
  EXPECT_NE(bare.find("3D view of the local map: the drive could not be read"), std::string::npos);
}

TEST(ReportCommand, AFolderRoadcalibDidNotWriteIsRefusedUnlessOverwrite) {
  const CalibratedDrive& c = CalibratedTestDrive();
  const fs::path dir = ScratchDir("report_command_foreign");
  WriteJsonFile(CalibrationToJson(c.result, c.record), dir / "calibration.json");
  std::ofstream(dir / "report.html") << "a page of mine";
  std::string output;
  EXPECT_EQ(RunCommand("report " + dir.string() + " --no-drive", &output), 2) << output;
  EXPECT_NE(output.find(dir.string() + ": holds files roadcalib did not write"), std::string::npos)
      << output;
  EXPECT_EQ(ReadText(dir / "report.html"), "a page of mine");
  output.clear();
  ASSERT_EQ(RunCommand("report " + dir.string() + " --no-drive --overwrite", &output), 0) << output;
  EXPECT_NE(ReadText(dir / "report.html").find("Calibration report"), std::string::npos);
}

TEST(ReportCommand, AFolderWithoutCalibrationIsBadInput) {
  std::string output;
  EXPECT_EQ(RunCommand("report " + ScratchDir("report_command_empty").string(), &output), 2) << output;
  EXPECT_NE(output.find("calibration.json"), std::string::npos) << output;
}

}  // namespace
}  // namespace roadcalib::test
