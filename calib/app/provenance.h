// What a run records of itself (calibration.json's provenance, the report's): the command line as
// main() received it, roadcalib's commit and libraries as the build was configured, when and where.
#pragma once

#include "calib/calibration_json.h"

namespace roadcalib::app {

// Keeps the command line for ThisRun(); main() calls it first.
void RememberCommandLine(int argc, const char* const* argv);

RunProvenance ThisRun();

}  // namespace roadcalib::app
