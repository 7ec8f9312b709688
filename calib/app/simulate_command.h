// `roadcalib simulate --scene FILE --out DIR`: writes a synthetic drive with ground truth.
#pragma once

#include <CLI/CLI.hpp>

namespace roadcalib::app {

void AddSimulateCommand(CLI::App* app);

}  // namespace roadcalib::app
