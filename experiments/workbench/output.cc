#include "experiments/workbench/output.h"

#include <fmt/core.h>

#include <algorithm>

#include <fstream>
#include <sstream>
#include <stdexcept>

#include "calib/io/input_error.h"
#include "report/html.h"

namespace roadcalib::experiments {
namespace {

// CSV quoting (RFC 4180): only cells with a comma, a quote or a line break.
std::string CsvCell(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (const char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

void WriteText(const std::string& text, const std::filesystem::path& file) {
  std::ofstream out(file);
  out << text;
  out.close();
  if (!out) throw std::runtime_error("cannot write " + file.string());
}

}  // namespace

// value + 0.0 turns -0 (a negated zero) into 0, which reads better in a table.
std::string Number(double value) { return fmt::format("{:.9g}", value + 0.0); }

double Quantile(std::vector<double> values, double fraction) {
  if (values.empty()) return 0.0;
  const auto k = static_cast<std::size_t>(fraction * static_cast<double>(values.size() - 1));
  std::nth_element(values.begin(), values.begin() + static_cast<long>(k), values.end());
  return values[k];
}

std::string Fixed(double value, int decimals) {
  return fmt::format("{:.{}f}", value + 0.0, decimals);
}

CsvTable::CsvTable(std::vector<std::string> header) : header_(std::move(header)) {}

void CsvTable::AddRow(std::vector<std::string> row) {
  if (row.size() != header_.size()) {
    throw std::invalid_argument("CsvTable: a row of " + std::to_string(row.size()) +
                                " cells for " + std::to_string(header_.size()) + " columns");
  }
  rows_.push_back(std::move(row));
}

void CsvTable::Write(const std::filesystem::path& file) const {
  std::string text;
  const auto line = [&](const std::vector<std::string>& cells) {
    for (std::size_t i = 0; i < cells.size(); ++i) text += (i ? "," : "") + CsvCell(cells[i]);
    text += "\n";
  };
  line(header_);
  for (const auto& row : rows_) line(row);
  WriteText(text, file);
}

std::vector<std::vector<std::string>> ReadCsvRows(const std::filesystem::path& file,
                                                  std::vector<std::size_t>* lines) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file, "cannot be read");
  std::ostringstream whole;
  whole << in.rdbuf();
  const std::string text = whole.str();
  std::vector<std::vector<std::string>> rows;
  std::vector<std::string> row;
  std::string cell;
  bool quoted = false;
  bool row_started = false;
  std::size_t line = 1;      // of the character read
  std::size_t row_line = 1;  // where the row being read started
  if (lines) lines->clear();
  const auto end_row = [&]() {
    row.push_back(std::move(cell));
    rows.push_back(std::move(row));
    if (lines) lines->push_back(row_line);
  };
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (!row_started && cell.empty()) row_line = line;
    // A line ends at "\n", "\r\n" or a lone "\r".
    if (c == '\n' || (c == '\r' && (i + 1 == text.size() || text[i + 1] != '\n'))) ++line;
    if (quoted) {
      if (c != '"') {
        cell += c;
      } else if (i + 1 < text.size() && text[i + 1] == '"') {
        cell += '"';
        ++i;
      } else {
        quoted = false;
      }
    } else if (c == '"') {
      quoted = row_started = true;
    } else if (c == ',') {
      row.push_back(std::move(cell));
      cell.clear();
      row_started = true;
    } else if (c == '\n' || c == '\r') {  // of "\r\n", the '\n' then ends an empty row
      if (row_started || !cell.empty()) end_row();
      cell.clear();
      row.clear();
      row_started = false;
    } else {
      cell += c;
      row_started = true;
    }
  }
  if (quoted) throw InputError(file, "a quoted cell is not closed before the end of the file");
  if (row_started || !cell.empty()) end_row();
  return rows;
}

ExperimentPage::ExperimentPage(const std::string& title, const std::string& introduction)
    : title_(title) {
  body_ += "<h1>" + HtmlEscape(title) + "</h1>\n";
  Paragraph(introduction);
}

void ExperimentPage::Section(const std::string& heading) {
  body_ += "<h2>" + HtmlEscape(heading) + "</h2>\n";
}

void ExperimentPage::Paragraph(const std::string& text) {
  body_ += "<p>" + HtmlEscape(text) + "</p>\n";
}

void ExperimentPage::Links(const std::vector<std::pair<std::string, std::string>>& text_and_href) {
  body_ += "<ul>\n";
  for (const auto& [text, href] : text_and_href) {
    body_ += "<li><a href=\"" + HtmlEscape(href) + "\">" + HtmlEscape(text) + "</a></li>\n";
  }
  body_ += "</ul>\n";
}

void ExperimentPage::Figure(const std::string& png, const std::string& caption) {
  body_ += "<figure><img src=\"" + HtmlEscape(png) + "\" alt=\"" + HtmlEscape(caption) +
           "\"><figcaption>" + HtmlEscape(caption) + "</figcaption></figure>\n";
}

void ExperimentPage::Table(const std::vector<std::string>& header,
                           const std::vector<std::vector<std::string>>& rows) {
  body_ += "<table>\n<tr>";
  for (const std::string& cell : header) body_ += "<th>" + HtmlEscape(cell) + "</th>";
  body_ += "</tr>\n";
  for (const auto& row : rows) {
    body_ += "<tr>";
    for (const std::string& cell : row) body_ += "<td>" + HtmlEscape(cell) + "</td>";
    body_ += "</tr>\n";
  }
  body_ += "</table>\n";
}

void ExperimentPage::DataFiles(const std::vector<std::filesystem::path>& csv) {
  Section("Data");
  std::vector<std::pair<std::string, std::string>> links;
  for (const std::filesystem::path& file : csv) {
    links.emplace_back(file.filename().string(), file.filename().string());
  }
  Links(links);
}

void ExperimentPage::Write(const std::filesystem::path& html) const {
  WriteText(HtmlHead(title_) + "<body>\n" + body_ + "</body>\n</html>\n", html);
}

}  // namespace roadcalib::experiments
