// Rng: the one seeded random source of els.
//
// std::mt19937_64 is specified bit for bit by the standard; the conversions
// to doubles and integers are written here so that the same seed gives the
// same numbers with any standard library. Not thread-safe; one per task.
#pragma once

#include <cmath>
#include <cstdint>
#include <random>

namespace els {

class Rng {
 public:
  explicit Rng(uint64_t seed) : engine_(seed) {}

  /// Uniform in [0, 1), 53 random bits.
  double Uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  double Uniform(double lo, double hi) { return lo + (hi - lo) * Uniform(); }
  /// Uniform integer in [0, n), n > 0.
  int Index(int n) { return static_cast<int>(Uniform() * n); }
  /// Standard normal (Box-Muller; one of each pair is used).
  double Normal() {
    const double u = 1.0 - Uniform(), v = Uniform();
    return std::sqrt(-2.0 * std::log(u)) * std::cos(6.283185307179586 * v);
  }

 private:
  std::mt19937_64 engine_;
};

}  // namespace els
