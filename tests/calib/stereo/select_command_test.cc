// `roadcalib select` run as a user runs it: the files it writes and how it fails.
#include <gtest/gtest.h>

#include <algorithm>

#include <array>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <sys/wait.h>

#include "tests/calib/stereo/stereo_fixtures.h"
#include "tests/test_support.h"

namespace roadcalib {
namespace {

std::pair<int, std::string> RunRoadcalib(const std::string& arguments) {
  const std::string command = std::string(ROADCALIB_EXECUTABLE) + " " + arguments + " 2>&1";
  std::string output;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return {-1, output};
  std::array<char, 4096> buffer{};
  while (std::fgets(buffer.data(), buffer.size(), pipe)) output += buffer.data();
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, output};
}

std::string Read(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(SelectCommand, WritesTableIndexAndDiagnostics) {
  const Drive& drive = test::StraightDrive();
  const std::filesystem::path out = test::ScratchDir("select_command") / "out";
  const auto [code, output] = RunRoadcalib("select " + drive.source.string() + " --out " + out.string() +
                                  " --count 3 --frame-step 2");
  ASSERT_EQ(code, 0) << output;
  EXPECT_NE(output.find("select: 13 frames analysed"), std::string::npos) << output;
  const std::string csv = Read(out / "utilities.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 14);  // header and 13 frames
  EXPECT_EQ(csv.rfind("frame_index,timestamp_s,distance_m,rank,utility,u_van,voting_lines", 0), 0u);
  const std::string html = Read(out / "index.html");
  EXPECT_NE(html.find("<table>"), std::string::npos);
  int pictures = 0;
  for (const auto& entry : std::filesystem::directory_iterator(out)) {
    const bool picture = entry.path().extension() == ".png" || entry.path().extension() == ".jpg";
    pictures += picture;
    if (picture) {
      EXPECT_NE(html.find(entry.path().filename().string()), std::string::npos);
      EXPECT_GT(std::filesystem::file_size(entry.path()), 1000u);
    }
  }
  EXPECT_EQ(pictures, 3 * 4);  // vanishing point and road mask (JPEG), v-disparity, disparity
}

TEST(SelectCommand, BadInputExitsWithStatusTwo) {
  const auto [code, output] = RunRoadcalib("select /no/such/drive --out /tmp/unused");
  EXPECT_EQ(code, 2);
  EXPECT_NE(output.find("roadcalib: error: /no/such/drive"), std::string::npos) << output;
}

}  // namespace
}  // namespace roadcalib
