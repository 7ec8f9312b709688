// `roadcalib report DIR`: rebuilds DIR/report.html from DIR/calibration.json. The figures that
// need the drive (stereo diagnostics, overlays, the 3D map) are drawn again from the drive
// recorded in the JSON, read with the recorded loader options, when it can still be read;
// otherwise the earlier report's pictures are kept and the page says so.
#pragma once

#include <CLI/CLI.hpp>

namespace roadcalib::app {

void AddReportCommand(CLI::App* app);

}  // namespace roadcalib::app
