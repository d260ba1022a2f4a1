#pragma once
// Fast, seeded noise for the PF proposal: kStreams interleaved xoshiro256** streams, particle i drawing from
// stream i mod kStreams, and an approximately standard normal variate of each 64-bit draw.
//
// The normal is the Irwin-Hall sum of the draw's four 16-bit uniforms, centred and scaled to unit variance:
// bounded at +-sqrt(12) ~ 3.46 sigma, which the input limits (2) cut anyway. The streams are as many as the
// widest SIMD batch has lanes (pf_lanes.hpp), so that every build draws the same numbers for the same particle
// (a batch of the narrower builds advances some of the streams), the scalar reference too. Seeded from the
// planner's engine once per call, so runs repeat bit for bit.
#include <array>
#include <cstdint>
#include <cstring>

namespace pfdrive::planner {

struct NoiseStreams {
  static constexpr int kStreams = 8;
  // Word w of stream l at [w * kStreams + l].
  std::array<std::uint64_t, 4 * kStreams> state{};

  // splitmix64 fills the states, as the xoshiro authors recommend.
  void reseed(std::uint64_t seed) {
    for (int l = 0; l < kStreams; ++l) {
      for (int w = 0; w < 4; ++w) {
        seed += 0x9e3779b97f4a7c15ULL;
        std::uint64_t z = seed;
        z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
        z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
        state[static_cast<std::size_t>(w * kStreams + l)] = z ^ (z >> 31);
      }
    }
  }
};

// One xoshiro256** step of the streams in s[0..3], over std::uint64_t or a SIMD batch of them: the draw.
template <typename U>
U xoshiroNext(U* s) {
  const auto rotl = [](const U& x, int k) { return (x << k) | (x >> (64 - k)); };
  const U s1_times_5 = (s[1] << 2) + s[1];
  const U r = rotl(s1_times_5, 7);
  const U result = (r << 3) + r;  // times 9
  const U t = s[1] << 17;
  s[2] = s[2] ^ s[0];
  s[3] = s[3] ^ s[1];
  s[1] = s[1] ^ s[2];
  s[0] = s[0] ^ s[3];
  s[2] = s[2] ^ t;
  s[3] = rotl(s[3], 45);
  return result;
}

// The sum of the draw's four 16-bit uniforms, an integer below 2^18, as the bits of 2^52 + sum.
template <typename U>
U irwinHallBits(const U& r) {
  const U mask(0xffffULL);
  return ((r & mask) + ((r >> 16) & mask) + ((r >> 32) & mask) + (r >> 48)) | U(0x4330000000000000ULL);
}
// The normal variate of irwinHallBits' `bits` read as a double (2^52 + sum): each 16-bit uniform has mean
// 32767.5 and variance (65536^2 - 1) / 12; the sum of four has mean 131070 and standard deviation 65536 / sqrt(3)
// (to 1e-10).
template <typename V>
V irwinHallNormal(const V& two52_plus_sum) {
  constexpr double kTwo52 = 4503599627370496.0;
  constexpr double kMean = 131070.0;
  constexpr double kInvStd = 1.7320508075688772 / 65536.0;
  return ((two52_plus_sum - kTwo52) - kMean) * kInvStd;
}
inline double asDouble(std::uint64_t bits) {
  double x = 0.0;
  std::memcpy(&x, &bits, sizeof x);
  return x;
}

}  // namespace pfdrive::planner
