#include "report/self_check_section.h"

#include <cstdio>
#include <string>

#include "render/common/angles.h"
#include "report/html.h"

namespace roadcalib {
namespace {

// Translations in cm, rotations in deg, one cell each.
std::string AxisCells(const Vector6d& v) {
  std::string cells;
  for (int axis = 0; axis < 6; ++axis) {
    cells += "<td>" + (axis < 3 ? Fixed(100.0 * v[axis], 1) : Fixed(v[axis] * kRadToDeg, 3)) + "</td>";
  }
  return cells;
}

void WriteStarts(const RepeatabilityCheck& check, std::ostream& html) {
  html << "<h3>Repeatability</h3>\n";
  if (!check.run) {
    html << "<p class=\"note\">Not run: " << HtmlEscape(check.not_run) << ".</p>\n";
    return;
  }
  html << "<p>The calibration from the initial guess and from seeded starts around it; the lowest "
          "f_sum of those that converged is the result. Offsets and distances per axis: x, y, z in cm, "
          "roll, pitch, yaw in deg.</p>\n<table class=\"numbers\" id=\"starts\">\n<tr><th>start</th>"
          "<th colspan=\"6\">start from the initial guess</th><th>f_sum</th><th>converged</th>"
          "<th colspan=\"6\">result less the kept result</th><th>kept</th></tr>\n";
  for (std::size_t k = 0; k < check.starts.size(); ++k) {
    const StartOutcome& s = check.starts[k];
    html << "<tr><td>" << k + 1 << "</td>" << AxisCells(s.start_offset) << "<td>" << Fixed(s.total, 4)
         << "</td><td>" << (s.converged ? "yes" : "no: " + HtmlEscape(s.message)) << "</td>"
         << AxisCells(s.from_kept) << "<td>" << (s.kept ? "kept" : "") << "</td></tr>\n";
  }
  html << "</table>\n";
  if (!check.not_run.empty()) {
    html << "<p class=\"note\">Not every start ran: " << HtmlEscape(check.not_run) << ".</p>\n";
  }
}

void WriteConsistency(const std::string& title, const std::string& what,
                      const ConsistencyCheck& check, std::ostream& html) {
  html << "<h3>" << HtmlEscape(title) << "</h3>\n";
  if (!check.run) {
    html << "<p class=\"note\">Not run: " << HtmlEscape(check.not_run) << ".</p>\n";
    return;
  }
  html << "<p>" << HtmlEscape(what) << " " << HtmlEscape(check.first) << " against "
       << HtmlEscape(check.second) << (check.converged ? "" : " (" + HtmlEscape(check.message) + ")")
       << ": " << Fixed(100.0 * check.mismatch_m, 1) << " cm and " << Fixed(check.mismatch_deg, 3)
       << " deg apart (" << Fixed(check.seconds, 0) << " s).</p>\n<table class=\"numbers\"><tr>"
       << "<th>x cm</th><th>y cm</th><th>z cm</th><th>roll deg</th><th>pitch deg</th><th>yaw deg</th>"
       << "</tr>\n<tr>" << AxisCells(check.mismatch) << "</tr></table>\n";
}

}  // namespace

void WriteSelfCheckSection(const CalibrationResult& result, std::ostream& html) {
  html << "<h2 id=\"checks\">Self-checks</h2>\n<p>Calibrations beyond the first that measure, "
          "without a ground truth, how far the result can be trusted (the verdict's repeatability, "
          "stereo and split checks).</p>\n";
  WriteStarts(result.checks.repeatability, html);
  WriteConsistency("Stereo", "The partner camera calibrated on its own, turned back by the known "
                   "baseline:", result.checks.stereo, html);
  WriteConsistency("Split", "Every other image (in time) and the rest, each half calibrated on its own:",
                   result.checks.split, html);
}

}  // namespace roadcalib
