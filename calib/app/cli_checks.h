// Checks of command-line values whose failure reads as the rest of the messages do
// ("--images: expected a whole number, 1 or more, not '0'"); CLI11's own range checks print their
// bounds as 300-digit numbers and let a negative seed wrap around.
#pragma once

#include <CLI/CLI.hpp>

#include <cstdint>
#include <limits>
#include <string>

namespace roadcalib::app {

// A whole number of at least `at_least` that fits `limit`.
inline CLI::Validator WholeNumber(long long at_least, long long limit, const std::string& name) {
  return CLI::Validator(
      [at_least, limit](std::string& text) -> std::string {
        std::size_t used = 0;
        long long value = 0;
        try {
          value = std::stoll(text, &used);
        } catch (const std::logic_error&) {
          used = 0;
        }
        if (used == 0 || used != text.size() || value < at_least || value > limit) {
          return "expected a whole number, " + std::to_string(at_least) + " or more, not '" +
                 text + "'";
        }
        return "";
      },
      name);
}

// Counts: images, threads, starts, frames.
inline CLI::Validator Count() {
  return WholeNumber(1, std::numeric_limits<int>::max(), "COUNT >= 1");
}
// Seeds of the random offsets and choices.
inline CLI::Validator Seed() {
  return WholeNumber(0, std::numeric_limits<long long>::max(), "SEED >= 0");
}

}  // namespace roadcalib::app
