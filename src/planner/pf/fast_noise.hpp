#pragma once
// Fast, seeded noise for the PF proposal: xoshiro256** and an approximately standard normal variate.
//
// The normal is the Irwin-Hall sum of four 16-bit uniforms of one 64-bit draw, centred and scaled to unit
// variance: bounded at +-sqrt(12) ~ 3.46 sigma, which the input limits (2) cut anyway. It is 5-10x
// cheaper than std::normal_distribution, and seeded from the planner's engine once per call, so runs
// repeat bit for bit.
#include <cstdint>
#include <random>

namespace pfdrive::planner {

class FastNoise {
 public:
  explicit FastNoise(std::uint64_t seed) { reseed(seed); }
  void reseed(std::uint64_t seed) {
    // splitmix64 fills the state, as the xoshiro authors recommend.
    for (auto& w : s_) {
      seed += 0x9e3779b97f4a7c15ULL;
      std::uint64_t z = seed;
      z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
      z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
      w = z ^ (z >> 31);
    }
  }
  std::uint64_t next() {
    const std::uint64_t result = rotl(s_[1] * 5, 7) * 9;
    const std::uint64_t t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = rotl(s_[3], 45);
    return result;
  }
  // Approximately N(0, 1), see above.
  double normal() {
    const std::uint64_t r = next();
    const double sum = static_cast<double>((r & 0xffff) + ((r >> 16) & 0xffff) + ((r >> 32) & 0xffff) + (r >> 48));
    // Each 16-bit uniform has mean 32767.5 and variance (65536^2 - 1) / 12; the sum of four: mean
    // 131070, standard deviation 65536 / sqrt(3) (to 1e-10).
    constexpr double kMean = 131070.0;
    constexpr double kInvStd = 1.7320508075688772 / 65536.0;
    return (sum - kMean) * kInvStd;
  }

 private:
  std::uint64_t s_[4];
  static std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
};

}  // namespace pfdrive::planner
