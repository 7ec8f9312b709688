#include "calib/app/select_command.h"

#include <fmt/core.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <set>
#include <string>

#include "calib/app/cli_checks.h"
#include "calib/app/drive_options.h"
#include "calib/app/terminal_progress.h"
#include "calib/io/input_error.h"
#include "calib/io/output_folder.h"
#include "calib/stereo/stereo_analysis.h"
#include "calib/stereo/stereo_drawing.h"
#include "report/figure_file.h"
#include "report/html.h"

namespace roadcalib::app {
namespace {

struct SelectArguments {
  DriveArguments drive;
  std::string out;
  bool overwrite = false;
  SelectionOptions options;
};

// The four diagnostic pictures of one frame; returns their file names.
std::vector<std::string> WriteDiagnostics(const Drive& drive, const ImageAnalysis& analysis,
                                          const StereoAnalysisOptions& options,
                                          const std::filesystem::path& folder) {
  const StereoFrame* frame = nullptr;
  for (const StereoFrame& f : drive.frames) {
    if (f.frame_index == analysis.frame_index) frame = &f;
  }
  if (!frame) return {};
  StereoImages images;
  const ImageAnalysis again = AnalyseImage(drive, *frame, options, &images);
  const std::string stem = fmt::format("{:06d}", analysis.frame_index);
  const std::vector<std::string> names = {PhotoName(stem + "_vanishing_point"),
                                          PhotoName(stem + "_road_mask"), stem + "_v_disparity.png",
                                          stem + "_disparity.png"};
  SaveFigure(folder / names[0], DrawVanishingPoint(images.image, again, options.vanishing.rho1_deg));
  SaveFigure(folder / names[1], DrawRoadMask(images.image, images.road_mask, again.profile));
  SaveFigure(folder / names[2], DrawVDisparity(images.v_disparity, again.profile));
  SaveFigure(folder / names[3],
           DrawDisparity(images.disparity, static_cast<float>(options.road.max_disparity)));
  return names;
}

std::string CsvField(const std::string& text) {
  std::string quoted = "\"";
  for (char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

void WriteCsv(const ImageSelection& selection, const std::filesystem::path& path) {
  std::ofstream out(path);
  if (!out) throw InputError(path, "cannot write the table");
  out << "frame_index,timestamp_s,distance_m,rank,utility,u_van,voting_lines,segments,"
         "road_fraction,horizon_v,vp_u,vp_v,plane_nx,plane_ny,plane_nz,plane_d_m,few_markings,"
         "total_ms,message\n";
  std::vector<int> rank(selection.images.size(), 0);
  for (std::size_t r = 0; r < selection.selected.size(); ++r) rank[selection.selected[r]] = int(r) + 1;
  for (std::size_t i = 0; i < selection.images.size(); ++i) {
    const ImageAnalysis& a = selection.images[i];
    out << fmt::format("{},{:.6f},{:.3f},{},{:.3f},{:.3f},{},{},{:.4f},{:.2f},{:.2f},{:.2f},"
                       "{:.6f},{:.6f},{:.6f},{:.4f},{},{:.1f},{}\n",
                       a.frame_index, a.timestamp_s, a.distance_m, rank[i], a.utility,
                       a.vanishing.confidence, a.vanishing.voting_lines, a.segments.size(),
                       a.road_fraction, a.profile.horizon_v, a.vanishing.point.x(),
                       a.vanishing.point.y(), a.plane.normal.x(), a.plane.normal.y(),
                       a.plane.normal.z(), a.plane.distance_m, a.few_markings ? 1 : 0,
                       a.timings.total_ms, CsvField(a.message));
  }
}

void WriteIndex(const Drive& drive, const ImageSelection& selection,
                const std::vector<std::vector<std::string>>& pictures,
                const std::filesystem::path& path) {
  std::ofstream out(path);
  if (!out) throw InputError(path, "cannot write the page");
  out << "<!DOCTYPE html>\n<html>\n" << HtmlHead("Image selection: " + drive.name) << "<body>\n";
  out << "<h1>Image selection: " << HtmlEscape(drive.name) << "</h1>\n";
  out << fmt::format("<p>{} frames analysed in {:.1f} s; {} selected {}.</p>\n",
                     selection.images.size(), selection.seconds, selection.selected.size(),
                     selection.random ? "at random (ablation)" : "by utility U<sub>I</sub> (eq. 7)");
  if (!selection.message.empty()) {
    out << "<p class=\"warning\"><b>Note:</b> " << HtmlEscape(selection.message) << "</p>\n";
  }
  out << "<p><a href=\"utilities.csv\">utilities.csv</a> has every frame.</p>\n";
  for (std::size_t r = 0; r < selection.selected.size(); ++r) {
    const ImageAnalysis& a = selection.images[selection.selected[r]];
    out << fmt::format("<h2>{}. frame {} (U_I {:.1f}, U_van {:.1f}, {} voting lines, road {:.0f} %, "
                       "plane d {:.3f} m)</h2>\n",
                       r + 1, a.frame_index, a.utility, a.vanishing.confidence,
                       a.vanishing.voting_lines, 100.0 * a.road_fraction, a.plane.distance_m);
    if (!a.message.empty()) out << "<p>" << HtmlEscape(a.message) << "</p>\n";
    for (const std::string& name : pictures[r]) {
      out << "<img src=\"" << HtmlEscape(name) << "\" alt=\"" << HtmlEscape(name)
          << "\" style=\"max-width:100%\">\n";
    }
  }
  out << "<h2>All frames</h2>\n<table>\n<tr><th>frame</th><th>t (s)</th><th>rank</th>"
         "<th>U_I</th><th>U_van</th><th>voting lines</th><th>road %</th><th>plane d (m)</th>"
         "<th>note</th></tr>\n";
  std::vector<int> rank(selection.images.size(), 0);
  for (std::size_t r = 0; r < selection.selected.size(); ++r) rank[selection.selected[r]] = int(r) + 1;
  for (std::size_t i = 0; i < selection.images.size(); ++i) {
    const ImageAnalysis& a = selection.images[i];
    out << fmt::format("<tr><td>{}</td><td>{:.2f}</td><td>{}</td><td>{:.1f}</td><td>{:.1f}</td>"
                       "<td>{}</td><td>{:.0f}</td><td>{:.3f}</td><td>{}</td></tr>\n",
                       a.frame_index, a.timestamp_s, rank[i] ? std::to_string(rank[i]) : "",
                       a.utility, a.vanishing.confidence, a.vanishing.voting_lines,
                       100.0 * a.road_fraction, a.plane.distance_m, HtmlEscape(a.message));
  }
  out << "</table>\n</body>\n</html>\n";
}

void RunSelect(const SelectArguments& arguments) {
  // The output folder before any work (docs/output-rule.md); the files are staged in it and
  // moved into place at the end, index.html last.
  OutputFolderOptions rule;
  rule.command = "select";
  rule.overwrite = arguments.overwrite;
  rule.inputs = {arguments.drive.folder};
  OutputFolder out(arguments.out, rule);
  const Drive drive = LoadDriveFromArguments(arguments.drive);
  const std::filesystem::path folder = out.Stage();
  TerminalProgress progress;
  const ImageSelection selection = SelectImages(drive, arguments.options, progress.Callback());
  progress.Finish();
  std::vector<std::vector<std::string>> pictures;
  for (std::size_t i : selection.selected) {
    pictures.push_back(
        WriteDiagnostics(drive, selection.images[i], arguments.options.analysis, folder));
  }
  WriteCsv(selection, folder / "utilities.csv");
  WriteIndex(drive, selection, pictures, folder / "index.html");
  out.Commit("select", {"index.html"});
  fmt::print("select: {} frames analysed in {:.1f} s, selected:", selection.images.size(),
             selection.seconds);
  for (std::size_t i : selection.selected) {
    fmt::print(" {} (U_I {:.1f})", selection.images[i].frame_index, selection.images[i].utility);
  }
  fmt::print("\n");
  if (!selection.message.empty()) fmt::print("note: {}\n", selection.message);
  fmt::print("wrote {}\n", (out.dir() / "index.html").string());
}

}  // namespace

void AddSelectCommand(CLI::App* app) {
  auto arguments = std::make_shared<SelectArguments>();
  CLI::App* command = app->add_subcommand(
      "select", "Detect the road, vote the vanishing point and choose the informative images");
  AddDriveArguments(command, &arguments->drive);
  SelectionOptions& options = arguments->options;
  command->add_option("--out", arguments->out, "output folder (index.html, utilities.csv, PNGs)")
      ->required();
  command->add_flag("--overwrite", arguments->overwrite,
                    "write into an --out that holds a drive or files roadcalib did not write "
                    "(only the files it writes are replaced; never the input drive)");
  command->add_option("--count", options.choice.count, "images to select (K)")
      ->capture_default_str()
      ->check(Count());
  command->add_option("--min-spacing-s", options.choice.min_spacing_s,
                      "minimum time between selected images, s (0: the paper's top K)")
      ->capture_default_str();
  command->add_option("--min-spacing-m", options.choice.min_spacing_m,
                      "minimum path distance between selected images, m")
      ->capture_default_str();
  command->add_flag("--random", options.choice.random, "choose at random (the paper's ablation)");
  command->add_option("--seed", options.choice.seed, "seed of --random")->check(Seed())->capture_default_str();
  command->add_option("--downscale", options.analysis.disparity.downscale,
                      "match the stereo pair at 1/N resolution (speed)")
      ->capture_default_str()
      ->check(CLI::Range(1, 8));
  command->add_option("--frame-step", options.frame_step, "analyse every N-th frame")
      ->capture_default_str()
      ->check(Count());
  command->callback([arguments]() {
    if (!arguments->options.Check()) throw std::invalid_argument("select: invalid options");
    RunSelect(*arguments);
  });
}

}  // namespace roadcalib::app
