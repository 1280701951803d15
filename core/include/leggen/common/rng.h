// The project's random number generator: xoshiro256** seeded through SplitMix64.
//
// Every random draw in the engine goes through an Rng that the caller owns and seeds; there is no
// global generator. The algorithm and the conversions below are written out here (not taken from
// <random>'s distributions, whose output differs between standard libraries), so a seed gives the
// same stream on every platform. The whole state can be saved and restored (checkpoints).
#pragma once

#include <array>
#include <cstdint>

namespace leggen {

class Rng {
 public:
  using State = std::array<std::uint64_t, 4>;

  /// Seeds the four state words from `seed` with SplitMix64 (as the xoshiro authors recommend).
  explicit Rng(std::uint64_t seed = 0);

  /// Next raw 64-bit output.
  std::uint64_t next();
  /// Uniform double in [0, 1), 53 random bits.
  double uniform();
  /// Uniform double in [lo, hi). Precondition lo <= hi.
  double uniform(double lo, double hi);
  /// Uniform integer in [0, n). Precondition n > 0. Unbiased (rejection sampling).
  std::uint64_t below(std::uint64_t n);
  /// true with probability p (p <= 0: never, p >= 1: always).
  bool bernoulli(double p);
  /// Standard normal N(0, 1) by the Marsaglia polar method (no cached spare: stateless besides
  /// the generator, so save/restore of state() is exact).
  double gaussian();

  const State& state() const { return m_state; }
  void setState(const State& state) { m_state = state; }

  /// A seed for a sub-stream identified by (seed, a, b, c): used to give each individual,
  /// generation or walk its own independent generator, whatever thread runs it.
  static std::uint64_t deriveSeed(std::uint64_t seed, std::uint64_t a, std::uint64_t b = 0,
                                  std::uint64_t c = 0);

 private:
  State m_state;
};

}  // namespace leggen
