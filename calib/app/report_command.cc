#include "calib/app/report_command.h"

#include <fmt/core.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <optional>

#include "calib/app/drive_options.h"
#include "calib/app/terminal_progress.h"
#include "calib/calibration_json.h"
#include "calib/io/input_error.h"
#include "calib/io/output_folder.h"
#include "report/calibration_report.h"
#include "report/single_file.h"

namespace roadcalib::app {
namespace {

struct ReportArguments {
  std::string dir;
  std::string drive;  // overrides the recorded drive folder
  bool no_drive = false;
  bool overwrite = false;
  bool single_file = false;  // also one self-contained page with the pictures inlined
};

void PrintSummary(const CalibrationReportSummary& summary) {
  fmt::print("verdict        {}{}\n", ToString(summary.verdict.level),
             summary.verdict.reasons.empty() ? "" : ": " + summary.verdict.reasons.front());
  if (!summary.missing_figures.empty()) {
    fmt::print("missing        {} figures (they need the drive)\n", summary.missing_figures.size());
  }
  fmt::print("took           {:.1f} s\nwrote          {}\n", summary.seconds, summary.html.string());
}

// DIR/report_single_file.html: the report just written with its pictures inlined, staged and
// committed under the output rule like the report itself.
void WriteSingleFile(const std::filesystem::path& report_html, OutputFolder& out) {
  std::ifstream in(report_html, std::ios::binary);
  if (!in) throw InputError(report_html, "cannot be read to make the single-file report");
  const std::string html((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string page = InlinePictures(html, out.dir(), ReportFilesFolder());
  const std::filesystem::path staged = out.Stage() / SingleFileReportName();
  {
    std::ofstream file(staged, std::ios::binary | std::ios::trunc);
    file << page;
    file.close();
    if (!file) throw InputError(out.dir() / SingleFileReportName(), "could not be written");
  }
  out.Commit(kSingleFileReportGroup);
  fmt::print("single file    {} ({:.1f} MB)\n", (out.dir() / SingleFileReportName()).string(),
             static_cast<double>(page.size()) / 1e6);
}

void RunReport(const ReportArguments& arguments) {
  const std::filesystem::path dir = arguments.dir;
  const CalibrationFile file = ReadCalibrationJson(dir / "calibration.json");
  // DIR under the output rule (docs/output-rule.md), before the drive is read: a folder
  // `roadcalib calibrate` wrote carries its marker; any other is refused unless --overwrite.
  OutputFolderOptions rule;
  rule.command = "report";
  rule.overwrite = arguments.overwrite;
  rule.inputs = {arguments.drive.empty() ? file.record.drive_source
                                         : std::filesystem::path(arguments.drive)};
  OutputFolder out(dir, rule);
  CalibrationReportOptions options;
  options.calibration = file.options;
  TerminalProgress progress;

  std::optional<Drive> drive;
  std::string why;
  if (arguments.no_drive) {
    why = "--no-drive";
  } else {
    DriveArguments loader;
    loader.folder = arguments.drive.empty() ? file.record.drive_source.string() : arguments.drive;
    loader.format = file.record.loader.format;
    loader.camera = file.record.loader.camera;
    loader.frames = file.record.loader.frames;
    loader.lidar_azimuth = file.record.loader.lidar_azimuth;
    loader.poses = file.record.loader.poses;
    loader.kitti_elevation_correction_deg = file.record.loader.kitti_elevation_correction_deg;
    loader.kitti_oxts_positions = file.record.loader.kitti_oxts_positions;
    try {
      drive = LoadDriveFromArguments(loader);
    } catch (const std::exception& error) {
      why = error.what();
      fmt::print(stderr, "roadcalib: the drive cannot be read ({}); keeping the earlier figures\n", why);
    }
  }
  const CalibrationReportSummary summary =
      drive ? WriteCalibrationReport(*drive, file.result, file.record, options, out, progress.Callback())
            : WriteCalibrationReportWithoutDrive(file.result, file.record, options, out, why,
                                                 progress.Callback());
  progress.Finish();
  PrintSummary(summary);
  if (arguments.single_file) {
    WriteSingleFile(summary.html, out);
  } else {
    out.Forget(kSingleFileReportGroup);  // it would show the earlier report
  }
}

}  // namespace

void AddReportCommand(CLI::App* app) {
  auto arguments = std::make_shared<ReportArguments>();
  CLI::App* command = app->add_subcommand(
      "report", "Rebuild DIR/report.html from DIR/calibration.json (and the recorded drive)");
  command->add_option("DIR", arguments->dir, "a folder `roadcalib calibrate --out` wrote")->required();
  auto* drive = command->add_option("--drive", arguments->drive,
                                    "the drive folder, when it moved (default: the recorded one)");
  command->add_flag("--no-drive", arguments->no_drive,
                    "do not read the drive: keep the earlier report's drive figures")
      ->excludes(drive);
  command->add_flag("--overwrite", arguments->overwrite,
                    "write into a DIR that roadcalib's marker does not mark as its output (only "
                    "report.html and report_files/ are replaced)");
  command->add_flag("--single-file", arguments->single_file,
                    "also write DIR/report_single_file.html: one page with every picture inside it");
  command->callback([arguments]() { RunReport(*arguments); });
}

}  // namespace roadcalib::app
