#include "calib/app/provenance.h"

#include <unistd.h>

#include <ctime>
#include <string>
#include <thread>

#include "roadcalib_version.h"

namespace roadcalib::app {
namespace {

std::string& CommandLine() {
  static std::string line;
  return line;
}

// An argument as a shell would need it typed: quoted when it holds anything but plain characters.
std::string ShellQuoted(const std::string& argument) {
  if (!argument.empty() &&
      argument.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789"
                                 "_-./:,=+@%") == std::string::npos) {
    return argument;
  }
  std::string quoted = "'";
  for (const char c : argument) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

}  // namespace

void RememberCommandLine(int argc, const char* const* argv) {
  std::string line;
  for (int i = 0; i < argc; ++i) line += (i > 0 ? " " : "") + ShellQuoted(argv[i]);
  CommandLine() = line;
}

RunProvenance ThisRun() {
  RunProvenance run;
  run.command_line = CommandLine();
  run.commit = kGitCommit;
  run.dependencies = kDependencies;
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  char date[32];
  std::strftime(date, sizeof(date), "%Y-%m-%dT%H:%M:%SZ", &utc);
  run.date_utc = date;
  char host[256] = {};
  if (gethostname(host, sizeof(host) - 1) != 0) host[0] = '\0';
  run.machine = std::string(host[0] ? host : "unknown host") + ", " +
                std::to_string(std::thread::hardware_concurrency()) + " cores";
  return run;
}

}  // namespace roadcalib::app
