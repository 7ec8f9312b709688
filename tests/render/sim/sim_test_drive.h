// The short synthetic drives the simulator tests share: each is generated once per test program
// (function-static) so that the suite stays fast.
#pragma once

#include <filesystem>

#include "calib/io/drive.h"
#include "render/sim/simulate.h"

namespace roadcalib::sim::test {

// The assets/scenes folder of the source tree.
std::filesystem::path SceneFile(const std::string& name);

struct TestDrive {
  SimulationOptions options;
  SimulationResult result;
  Drive drive;  // loaded back through the native loader
};

// 2.5 s of the straight scene approaching the crosswalk, at half resolution (640x280), with the
// simulator's ideal sensors (MakeIdeal: no traffic, no per-laser gains, exact odometry): for the
// tests of what the simulator and the map make, which the realistic effects would blur.
const TestDrive& StraightTestDrive();
// 2 s of the curved scene through the bend, at quarter resolution (320x140).
const TestDrive& CurvedTestDrive();
// 6 s of the straight scene through the crosswalk, at half resolution: long enough to map the
// road ahead of its images, for calibration tests. With ideal sensors, as the search's tests set
// up their premises on its costs.
const TestDrive& CalibrationTestDrive();
// The same drive as hard as the simulator makes one by default (the scene's traffic, per-laser
// gains, an INS's odometry error, auto-exposure, vignetting): for the tests of what handles them.
const TestDrive& RealisticTestDrive();

}  // namespace roadcalib::sim::test
