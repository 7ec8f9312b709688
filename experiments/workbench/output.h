// The experiments' files: CSV tables of the measured numbers and one HTML page per experiment
// with its plots, tables and links to the CSV (relative links: the folder works offline).
#pragma once

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace roadcalib::experiments {

// A number as CSV and page text: 9 significant digits ("nan"/"inf" are kept visible, so that
// the smoke tests catch them).
std::string Number(double value);
std::string Fixed(double value, int decimals);
// The value at `fraction` (0..1) of the sorted values, by rank (no interpolation); 0 when empty.
double Quantile(std::vector<double> values, double fraction);

class CsvTable {
 public:
  explicit CsvTable(std::vector<std::string> header);
  // Throws std::invalid_argument when the row's width differs from the header's.
  void AddRow(std::vector<std::string> row);
  std::size_t rows() const { return rows_.size(); }
  const std::vector<std::string>& header() const { return header_; }
  // Writes the header and the rows; throws std::runtime_error naming the file on failure.
  void Write(const std::filesystem::path& file) const;

 private:
  std::vector<std::string> header_;
  std::vector<std::vector<std::string>> rows_;
};

// Reads a CSV file as CsvTable writes it (RFC 4180 quoting): its rows, the header first, blank
// lines skipped. `lines`, when given, receives the line (from 1) each row starts on, for messages
// that point into the file (a quoted cell may span lines). Throws roadcalib::InputError naming
// the file when it is missing or a quoted cell is not closed.
std::vector<std::vector<std::string>> ReadCsvRows(const std::filesystem::path& file,
                                                  std::vector<std::size_t>* lines = nullptr);

class ExperimentPage {
 public:
  ExperimentPage(const std::string& title, const std::string& introduction);
  void Section(const std::string& heading);
  void Paragraph(const std::string& text);  // escaped
  void Links(const std::vector<std::pair<std::string, std::string>>& text_and_href);  // a list
  // `png` is a file name in the page's folder.
  void Figure(const std::string& png, const std::string& caption);
  void Table(const std::vector<std::string>& header,
             const std::vector<std::vector<std::string>>& rows);
  void DataFiles(const std::vector<std::filesystem::path>& csv);  // links by file name
  void Write(const std::filesystem::path& html) const;

 private:
  std::string title_;
  std::string body_;
};

}  // namespace roadcalib::experiments
