// `roadcalib info DRIVE`: what a drive holds (sensors, counts, time span, path, ground truth).
#pragma once

#include <CLI/CLI.hpp>

namespace roadcalib::app {

void AddInfoCommand(CLI::App* app);

}  // namespace roadcalib::app
