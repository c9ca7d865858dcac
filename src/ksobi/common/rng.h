#pragma once
/// Explicitly seeded random generator (xoshiro256**), with a serializable state.
/// There is no global generator: every user gets one passed in.

#include <array>
#include <cstdint>
#include <string>

namespace ksobi {

class Rng {
 public:
  using result_type = uint64_t;
  /// Seeds the state with SplitMix64 from `seed`.
  explicit Rng(uint64_t seed = 0);

  uint64_t operator()();
  static constexpr uint64_t min() { return 0; }
  static constexpr uint64_t max() { return ~uint64_t{0}; }

  /// Uniform in [0, 1).
  double Uniform();
  /// Uniform in [lo, hi).
  double Uniform(double lo, double hi) { return lo + (hi - lo) * Uniform(); }
  /// Standard normal (Box-Muller, no cached second value so the state is the whole story).
  double Normal();

  uint64_t seed() const { return seed_; }
  /// The state as text ("s0 s1 s2 s3", decimal) and back; FromString returns false if malformed.
  std::string ToString() const;
  bool FromString(const std::string& text);
  const std::array<uint64_t, 4>& state() const { return s_; }

 private:
  uint64_t seed_;
  std::array<uint64_t, 4> s_;
};

}  // namespace ksobi
