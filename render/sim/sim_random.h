// Counter-based random numbers for the simulator: every draw is a pure function of a key built
// from (seed, frame or scan index, pixel or beam index, ...), never of a shared generator, so
// results do not depend on thread scheduling and one seed always gives the same bytes.
#pragma once

#include <cmath>
#include <cstdint>

namespace roadcalib::sim {

// SplitMix64 finaliser: a bijective mix of 64 bits.
inline std::uint64_t Mix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

inline std::uint64_t HashKey(std::uint64_t a, std::uint64_t b = 0, std::uint64_t c = 0,
                             std::uint64_t d = 0) {
  return Mix64(Mix64(Mix64(Mix64(a) ^ b) ^ c) ^ d);
}

// Uniform in [0, 1) from a key.
inline double Uniform01(std::uint64_t key) {
  return static_cast<double>(Mix64(key) >> 11) * (1.0 / 9007199254740992.0);
}

// Uniform in [lo, hi) from a key.
inline double UniformIn(std::uint64_t key, double lo, double hi) {
  return lo + (hi - lo) * Uniform01(key);
}

// Standard normal from a key (Box-Muller on two derived uniforms).
inline double Gaussian(std::uint64_t key) {
  const double u1 = 1.0 - Uniform01(HashKey(key, 1));
  const double u2 = Uniform01(HashKey(key, 2));
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
}

// Smooth value noise in [0, 1) on a unit lattice of the plane; `salt` picks the pattern.
inline double ValueNoise(double x, double y, std::uint64_t salt) {
  const double fx = std::floor(x);
  const double fy = std::floor(y);
  const auto ix = static_cast<std::int64_t>(fx);
  const auto iy = static_cast<std::int64_t>(fy);
  const double tx = x - fx;
  const double ty = y - fy;
  const double sx = tx * tx * (3.0 - 2.0 * tx);
  const double sy = ty * ty * (3.0 - 2.0 * ty);
  auto at = [salt](std::int64_t i, std::int64_t j) {
    return Uniform01(HashKey(salt, static_cast<std::uint64_t>(i), static_cast<std::uint64_t>(j)));
  };
  const double a = at(ix, iy) + sx * (at(ix + 1, iy) - at(ix, iy));
  const double b = at(ix, iy + 1) + sx * (at(ix + 1, iy + 1) - at(ix, iy + 1));
  return a + sy * (b - a);
}

}  // namespace roadcalib::sim
