// `roadcalib qa DRIVE --out DIR`: the map rendered into chosen frames under any extrinsic.
#pragma once

#include <CLI/CLI.hpp>

namespace roadcalib::app {

void AddQaCommand(CLI::App* app);

}  // namespace roadcalib::app
