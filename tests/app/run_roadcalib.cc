#include "tests/app/run_roadcalib.h"

#include <sys/wait.h>

#include <array>
#include <cstdio>

namespace roadcalib::test {

CommandResult RunRoadcalib(const std::string& arguments) {
  const std::string command = std::string(ROADCALIB_EXECUTABLE) + " " + arguments + " 2>&1";
  CommandResult result;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return result;
  std::array<char, 4096> buffer{};
  while (std::fgets(buffer.data(), buffer.size(), pipe)) result.output += buffer.data();
  const int status = pclose(pipe);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

}  // namespace roadcalib::test
