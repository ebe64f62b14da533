// The random numbers of one run of a campaign: a SplitMix64 sequence seeded by the campaign's seed
// and the run's index, so that run i draws the same parameters wherever and whenever it runs, on
// any standard library (the normal draws are Box–Muller on its own uniforms, not std::
// distributions, whose algorithms the standard leaves open).
#pragma once

#include <cmath>
#include <cstdint>

namespace cograsp::campaign {

class RunRandom {
 public:
  RunRandom(std::uint64_t campaign_seed, std::uint64_t run) : state_(mix(campaign_seed) ^ mix(run + kGolden)) {}

  std::uint64_t bits() { return mix(state_ += kGolden); }
  double uniform01() { return static_cast<double>(bits() >> 11) * 0x1p-53; }  // [0, 1)
  double normal() {                                                           // mean 0, sd 1
    const double u = 1.0 - uniform01(), v = uniform01();                      // u in (0, 1]
    return std::sqrt(-2.0 * std::log(u)) * std::cos(2.0 * M_PI * v);
  }

 private:
  static constexpr std::uint64_t kGolden = 0x9E3779B97F4A7C15ULL;
  static std::uint64_t mix(std::uint64_t z) {
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
  }
  std::uint64_t state_;
};

}  // namespace cograsp::campaign
