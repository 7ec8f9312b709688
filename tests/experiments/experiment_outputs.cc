#include "tests/experiments/experiment_outputs.h"

#include <cmath>
#include <fstream>
#include <regex>
#include <sstream>

namespace roadcalib::experiments::test {
namespace {

std::vector<std::string> Split(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, ',')) cells.push_back(cell);
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}

}  // namespace

std::string ReadText(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

std::size_t Csv::Column(const std::string& name) const {
  for (std::size_t i = 0; i < header.size(); ++i) {
    if (header[i] == name) return i;
  }
  ADD_FAILURE() << "no column " << name;
  return 0;
}

Csv ReadCsv(const std::filesystem::path& file) {
  Csv csv;
  std::ifstream in(file);
  EXPECT_TRUE(in) << "cannot read " << file;
  std::string line;
  if (std::getline(in, line)) csv.header = Split(line);
  while (std::getline(in, line)) {
    csv.rows.push_back(Split(line));
    EXPECT_EQ(csv.rows.back().size(), csv.header.size()) << file << ": " << line;
  }
  return csv;
}

testing::AssertionResult NumbersAreFinite(const Csv& csv, const std::vector<std::string>& columns,
                                          bool allow_empty) {
  for (const std::string& name : columns) {
    std::size_t column = csv.header.size();
    for (std::size_t i = 0; i < csv.header.size(); ++i) {
      if (csv.header[i] == name) column = i;
    }
    if (column == csv.header.size()) return testing::AssertionFailure() << "no column " << name;
    for (const auto& row : csv.rows) {
      const std::string& cell = row.at(column);
      if (cell.empty() && allow_empty) continue;
      char* end = nullptr;
      const double value = std::strtod(cell.c_str(), &end);
      if (cell.empty() || *end != '\0' || !std::isfinite(value)) {
        return testing::AssertionFailure() << name << " holds '" << cell << "'";
      }
    }
  }
  return testing::AssertionSuccess();
}

testing::AssertionResult PageShowsOutputs(const ExperimentOutput& output) {
  if (!std::filesystem::is_regular_file(output.html)) {
    return testing::AssertionFailure() << "no page " << output.html;
  }
  const std::string html = ReadText(output.html);
  // Numbers are written for people: a binary round-off such as 3.0000000000000004 deg (a value
  // formatted at full precision after a unit conversion) is a formatting bug.
  std::smatch round_off;
  if (std::regex_search(html, round_off, std::regex(R"(\d\.\d*(0{6,}|9{6,})\d)"))) {
    return testing::AssertionFailure() << "the page writes " << round_off.str();
  }
  if (output.png.empty()) return testing::AssertionFailure() << "no plots";
  for (const auto& png : output.png) {
    if (!std::filesystem::is_regular_file(png) || std::filesystem::file_size(png) == 0) {
      return testing::AssertionFailure() << "missing or empty " << png;
    }
    if (png.parent_path() != output.html.parent_path() ||
        html.find("<img src=\"" + png.filename().string() + "\"") == std::string::npos) {
      return testing::AssertionFailure() << "the page does not show " << png;
    }
  }
  for (const auto& csv : output.csv) {
    if (!std::filesystem::is_regular_file(csv)) return testing::AssertionFailure() << "no " << csv;
    if (html.find("href=\"" + csv.filename().string() + "\"") == std::string::npos) {
      return testing::AssertionFailure() << "the page does not link " << csv;
    }
  }
  return testing::AssertionSuccess();
}

}  // namespace roadcalib::experiments::test
