// `roadcalib select DRIVE --out DIR`: the stereo analysis of every frame and the choice of the
// informative images (paper section IV-A), written as diagnostics: utilities.csv, index.html and,
// per selected image, the v-disparity with pi, the road mask, the disparity and the voting lines
// with the vanishing point.
#pragma once

#include <CLI/CLI.hpp>

namespace roadcalib::app {

void AddSelectCommand(CLI::App* app);

}  // namespace roadcalib::app
