// Random numbers that are the same on every standard library: std::mt19937_64 bits turned into
// uniform and Gaussian values by our own arithmetic (the std distributions differ between libraries).
#pragma once

#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <numbers>
#include <random>

namespace showme::dataset {

// One seed from several numbers (splitmix64 over each in turn), so that streams seeded from
// neighbouring numbers are unrelated.
[[nodiscard]] inline std::uint64_t mix_seed(std::initializer_list<std::uint64_t> values) {
  std::uint64_t state = 0x243F6A8885A308D3ULL;
  for (const auto value : values) {
    state += value + 0x9E3779B97F4A7C15ULL;
    std::uint64_t z = state;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    state = z ^ (z >> 31);
  }
  return state;
}

class RandomStream {
 public:
  explicit RandomStream(std::uint64_t seed) : engine_(seed) {}

  // [0, 1) with 53 random bits.
  [[nodiscard]] double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  [[nodiscard]] double uniform(double low, double high) { return low + (high - low) * uniform(); }
  // low..high inclusive.
  [[nodiscard]] int integer(int low, int high) {
    return low + static_cast<int>(uniform() * static_cast<double>(high - low + 1));
  }
  [[nodiscard]] bool chance(double probability) { return uniform() < probability; }
  [[nodiscard]] double sign() { return chance(0.5) ? 1.0 : -1.0; }
  // Standard normal by Box–Muller; one value per call keeps the stream's use easy to follow.
  [[nodiscard]] double normal() {
    const double u1 = 1.0 - uniform();  // (0, 1]: the logarithm stays finite
    const double u2 = uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
  }

 private:
  std::mt19937_64 engine_;
};

}  // namespace showme::dataset
