// `--config FILE` of `calibrate` and `experiment`: the calibration options a user tunes, as YAML,
// every field optional (README, Commands).
#pragma once

#include <string>

#include "calib/calibration_options.h"

namespace roadcalib::app {

// Sets the fields FILE names on top of `options`; throws InputError naming FILE and the field
// when a value is malformed or the options are not valid together.
void ApplyOptionsFile(const std::string& file, CalibrationOptions* options);

}  // namespace roadcalib::app
