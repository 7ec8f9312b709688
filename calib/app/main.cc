// The `roadcalib` command: parses arguments, wires the libraries, prints progress and results.
// Bad input ends with a message naming the file and exit status 2.
#include <CLI/CLI.hpp>
#include <fmt/core.h>

#include <cstdio>
#include <exception>
#include <stdexcept>

#include "calib/app/calibrate_command.h"
#include "calib/app/experiment_command.h"
#include "calib/app/info_command.h"
#include "calib/app/provenance.h"
#include "calib/app/qa_command.h"
#include "calib/app/report_command.h"
#include "calib/app/select_command.h"
#include "calib/app/simulate_command.h"
#include "calib/io/input_error.h"
#include "roadcalib_version.h"

int main(int argc, char** argv) {
  roadcalib::app::RememberCommandLine(argc, argv);
  CLI::App app{"roadcalib: calibrate a stereo camera against non-overlapping LiDARs from the road"};
  app.set_version_flag("--version", std::string("roadcalib ") + roadcalib::kVersion);
  app.require_subcommand(1);
  roadcalib::app::AddCalibrateCommand(&app);
  roadcalib::app::AddExperimentCommand(&app);
  roadcalib::app::AddInfoCommand(&app);
  roadcalib::app::AddQaCommand(&app);
  roadcalib::app::AddReportCommand(&app);
  roadcalib::app::AddSelectCommand(&app);
  roadcalib::app::AddSimulateCommand(&app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::RuntimeError& error) {
    return error.get_exit_code();  // a command's own status (3: the calibration did not work)
  } catch (const CLI::ParseError& error) {
    // --help and --version end well; a bad flag or value is bad input, exit status 2 like any.
    return app.exit(error) == 0 ? 0 : 2;
  } catch (const roadcalib::InputError& error) {
    fmt::print(stderr, "roadcalib: error: {}\n", error.what());
    return 2;
  } catch (const std::invalid_argument& error) {
    fmt::print(stderr, "roadcalib: error: {}\n", error.what());
    return 2;
  } catch (const std::exception& error) {
    fmt::print(stderr, "roadcalib: internal error: {}\n", error.what());
    return 1;
  }
  return 0;
}
