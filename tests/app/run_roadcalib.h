// Runs the built `roadcalib` executable as a user would, for the command-line tests.
#pragma once

#include <string>

namespace roadcalib::test {

struct CommandResult {
  int exit_code = -1;
  std::string output;  // stdout and stderr together
};

// Runs `roadcalib ARGUMENTS` through the shell and collects its output.
CommandResult RunRoadcalib(const std::string& arguments);

// Runs `roadcalib ARGUMENTS` and kills it with SIGKILL as soon as its output shows `cue`, as a
// user's kill -9 or a power cut would; exit_code is -1 when it was killed, its status when it
// ended before the cue.
CommandResult RunRoadcalibAndKillAt(const std::string& arguments, const std::string& cue);

}  // namespace roadcalib::test
