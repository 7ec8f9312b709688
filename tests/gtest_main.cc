// Shared main of every test program: seeds the random generator that tests draw from, so a
// failure can be reproduced with the seed it prints (ROADCALIB_TEST_SEED overrides it).
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>

#include "tests/test_support.h"

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  unsigned seed = 20261214;
  if (const char* text = std::getenv("ROADCALIB_TEST_SEED")) {
    seed = static_cast<unsigned>(std::strtoul(text, nullptr, 10));
  }
  roadcalib::test::SeedRandom(seed);
  std::printf("random seed %u (set ROADCALIB_TEST_SEED to change it)\n", seed);
  return RUN_ALL_TESTS();
}
