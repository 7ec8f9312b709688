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

}  // namespace roadcalib::test
