#pragma once
// Explicit, portable randomness: every trial owns one engine derived from
// (scenario seed, trial index), so results never depend on thread scheduling
// or on the standard library's distribution implementations.
#include <cstdint>
#include <random>

namespace oac {

// SplitMix64 finaliser: a well-mixed 64-bit hash used to derive seeds.
constexpr std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

// Seed of trial `index` in a run with scenario seed `seed`.
constexpr std::uint64_t trial_seed(std::uint64_t seed, std::uint64_t index) {
  return splitmix64(splitmix64(seed) ^ (index + 0x632be59bd9b4e019ULL));
}

// A sub-stream for one purpose inside a trial (scene layout, sensor noise, ...),
// so adding draws in one place does not shift the numbers of another.
constexpr std::uint64_t stream_seed(std::uint64_t seed, std::uint64_t stream) {
  return splitmix64(seed ^ splitmix64(stream + 0x1234567ULL));
}

// Hash of a short label, for naming streams ("noise", "layout").
constexpr std::uint64_t label_hash(const char* s) {
  std::uint64_t h = 1469598103934665603ULL;  // FNV-1a
  while (*s) { h ^= static_cast<unsigned char>(*s++); h *= 1099511628211ULL; }
  return h;
}

class Rng {
 public:
  explicit Rng(std::uint64_t seed) : engine_(seed) {}
  Rng(std::uint64_t seed, const char* stream) : engine_(stream_seed(seed, label_hash(stream))) {}

  std::uint64_t next_u64() { return engine_(); }
  // Uniform in [0, 1) with 53 random bits.
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  // Uniform integer in [0, n).
  std::uint64_t below(std::uint64_t n);
  // Standard normal by Box-Muller (one value per call; portable, unlike std::normal_distribution).
  double normal();
  double normal(double mean, double stddev) { return mean + stddev * normal(); }

 private:
  std::mt19937_64 engine_;
};

}  // namespace oac
