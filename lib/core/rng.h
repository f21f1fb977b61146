// Seeded, local random numbers. No global generator exists anywhere in the
// project: every draw comes from an Rng seeded from a master seed and a run key,
// so results do not depend on thread count, order or sharding.
//
// The distributions are implemented here (not std::uniform_real_distribution,
// whose output differs between standard libraries) so that a seed gives the
// same numbers on every platform.
#pragma once

#include <cstdint>
#include <string_view>

namespace pgb {

/// 64-bit FNV-1a hash of a string: stable across platforms and runs.
std::uint64_t stableHash(std::string_view s);

/// SplitMix64 step: a good 64-bit mixer for deriving seeds.
std::uint64_t splitmix64(std::uint64_t x);

/// Seed for a sub-stream: mixes a master seed with a key (e.g. a run key).
std::uint64_t deriveSeed(std::uint64_t master, std::string_view key);

/// xoshiro256** generator with portable uniform and normal draws.
class Rng {
 public:
  explicit Rng(std::uint64_t seed);
  std::uint64_t next();
  /// Uniform in [0, 1) with 53 random bits.
  double uniform();
  /// Uniform in [lo, hi).
  double uniform(double lo, double hi);
  /// Uniform integer in [0, n); n > 0.
  std::uint64_t below(std::uint64_t n);
  /// Standard normal (Box–Muller, no cached second value, so draws stay independent of call
  /// history).
  double normal();

 private:
  std::uint64_t s_[4];
};

}  // namespace pgb
