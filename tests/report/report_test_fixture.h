// What the calibration report tests share: one fast calibration of the simulated drive per test
// process (function-static), the record calibrate writes for it, and checks of a report folder.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "calib/calibration_json.h"
#include "calib/calibrator.h"
#include "calib/io/drive.h"

namespace roadcalib::test {

// Three sweep steps per side and one restart per level: the suite stays fast.
CalibrationOptions FastReportOptions();

struct CalibratedDrive {
  const Drive* drive = nullptr;
  CalibrationOptions options;
  CalibrationResult result;
  CalibrationRecord record;
};

// The 6 s drive, calibrated once per process from the drive's initial guess.
const CalibratedDrive& CalibratedTestDrive();
// The 2.5 s drive, whose calibration fails ("too short"), once per process.
const CalibratedDrive& FailedTestDrive();

// The record `roadcalib calibrate` writes for a drive (native format, default loader options).
CalibrationRecord RecordFor(const Drive& drive, const CalibrationOptions& options);

std::string ReadText(const std::filesystem::path& file);
// The src of every <img> of a page.
std::vector<std::string> ImageSources(const std::string& html);
// Sources that are not relative links to a readable, non-empty PNG under `dir`.
std::vector<std::string> UnresolvedImages(const std::string& html, const std::filesystem::path& dir);
int Count(const std::string& text, const std::string& part);

}  // namespace roadcalib::test
