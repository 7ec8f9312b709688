// `roadcalib calibrate DRIVE --out DIR`: the main job. Writes DIR/calibration.json and prints a
// summary; exits 0 when the calibration converged, 3 when it did not or could not work (the
// result file says why), 2 on bad input.
#pragma once

#include <CLI/CLI.hpp>

namespace roadcalib::app {

void AddCalibrateCommand(CLI::App* app);

}  // namespace roadcalib::app
