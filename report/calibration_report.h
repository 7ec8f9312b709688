// The calibration report (DIR/report.html), how a person judges a calibration in a minute: the
// verdict (calib/verdict.h) in colour at the top, the result (transforms, costs, uncertainty,
// error against a known ground truth), the image selection, overlays per chosen image, the cost
// curves around the optimum (the paper's Fig. 8), the convergence, a 3D view of the map and the
// provenance. Every figure is a PNG in DIR/report_files/ (charts and the 3D view drawn by VTK
// off-screen, report/plots), linked relatively: the page works offline from its folder.
//
// Writing follows the output rule (calib/io/output_folder.h): the page and its figures are drawn
// into this run's staging folder, then the figures move into DIR/report_files/ and report.html
// last (its old version removed first), so a half-written report never looks complete; figures
// of an earlier report that this one does not draw are removed, nothing else.
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "calib/calibration_json.h"
#include "calib/calibrator.h"
#include "calib/io/drive.h"
#include "calib/io/output_folder.h"
#include "render/common/progress.h"
#include "report/drive_figures.h"
#include "calib/verdict.h"

namespace roadcalib {

struct CalibrationReportOptions {
  DriveFigureOptions figures;
  VerdictOptions verdict;
  // The options the calibration ran with (map window, schedule, costs, bounds); default: the
  // record's, else CalibrationOptions{}.
  std::optional<CalibrationOptions> calibration;
  bool Check() const { return figures.Check() && verdict.Check(); }
};

struct CalibrationReportSummary {
  std::filesystem::path html;             // DIR/report.html
  std::vector<std::string> figures;       // every PNG the page shows, relative to DIR
  bool drive_figures_rendered = false;    // false: kept from an earlier report (no drive)
  std::vector<std::string> missing_figures;  // needed the drive, which is absent, and not kept
  Verdict verdict;
  double seconds = 0.0;                   // wall time of writing the report
};

inline const char* ReportHtmlName() { return "report.html"; }
inline const char* ReportFilesFolder() { return "report_files"; }
// The group (OutputFolder::Commit) of report.html and its figures in the folder's marker.
inline constexpr const char* kReportGroup = "report";

// Draws every figure and writes DIR/report.html. Throws InputError when DIR cannot be written
// (or is refused: the forms taking a path open DIR as `roadcalib report` does), std::runtime_error
// when a figure cannot be drawn.
CalibrationReportSummary WriteCalibrationReport(const Drive& drive, const CalibrationResult& result,
                                                const CalibrationRecord& record,
                                                const CalibrationReportOptions& options,
                                                const std::filesystem::path& dir,
                                                const ProgressCallback& progress = nullptr);

// The same without the drive (it moved or was deleted): the figures that need it are kept from
// DIR's earlier report when they are there, and the page says which are kept or missing.
CalibrationReportSummary WriteCalibrationReportWithoutDrive(const CalibrationResult& result,
                                                            const CalibrationRecord& record,
                                                            const CalibrationReportOptions& options,
                                                            const std::filesystem::path& dir,
                                                            const std::string& why_no_drive,
                                                            const ProgressCallback& progress = nullptr);

// The same into a folder the caller opened (and holds locked), e.g. `roadcalib calibrate`'s --out.
CalibrationReportSummary WriteCalibrationReport(const Drive& drive, const CalibrationResult& result,
                                                const CalibrationRecord& record,
                                                const CalibrationReportOptions& options,
                                                OutputFolder& out,
                                                const ProgressCallback& progress = nullptr);
// The report drawn into out.Stage() and not committed, for a caller that commits it together
// with other files (`roadcalib calibrate`: the calibration and its report replace the earlier
// ones in one commit, so a run killed while drawing leaves both as they were). Commit with
// ReportGroupsByTop() so that the marker lists the report's files under kReportGroup;
// UnstageCalibrationReport takes back what a failed StageCalibrationReport left in the stage.
CalibrationReportSummary StageCalibrationReport(const Drive& drive, const CalibrationResult& result,
                                                const CalibrationRecord& record,
                                                const CalibrationReportOptions& options,
                                                OutputFolder& out,
                                                const ProgressCallback& progress = nullptr);
void UnstageCalibrationReport(OutputFolder& out);
std::map<std::string, std::string> ReportGroupsByTop();
CalibrationReportSummary WriteCalibrationReportWithoutDrive(const CalibrationResult& result,
                                                            const CalibrationRecord& record,
                                                            const CalibrationReportOptions& options,
                                                            OutputFolder& out,
                                                            const std::string& why_no_drive,
                                                            const ProgressCallback& progress = nullptr);

}  // namespace roadcalib
