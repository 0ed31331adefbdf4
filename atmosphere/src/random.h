// A counter-based random number generator for the path tracer: the numbers of a
// path depend only on its key (a hash of the seed, the view ray, the wavelength,
// the sample and the branch) and their index along the path, never on which
// thread draws them or in which order paths run. The k-th number of a stream is
// SplitMix64's output function applied to key + k * gamma (Steele, Lea and
// Flood 2014: the state of SplitMix64 after k steps is exactly that), so a
// stream is SplitMix64 started at its key.
#pragma once

#include <cstdint>
#include <initializer_list>

namespace atmosphere::detail {

// SplitMix64's output function (a bijective 64-bit mix; Stafford's Mix13).
constexpr std::uint64_t mix64(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

constexpr std::uint64_t kGoldenGamma = 0x9e3779b97f4a7c15ULL;

// A key from a list of integers: each is folded in through the mix, so that
// (1, 2) and (2, 1) give unrelated keys.
inline std::uint64_t hash_key(std::initializer_list<std::uint64_t> values) {
  std::uint64_t h = 0x6a09e667f3bcc909ULL;  // any fixed start
  for (const std::uint64_t v : values) h = mix64(h ^ mix64(v + kGoldenGamma));
  return h;
}

class CounterRng {
 public:
  explicit CounterRng(std::uint64_t key) : key_(key) {}
  std::uint64_t next_u64() { return mix64(key_ + (++counter_) * kGoldenGamma); }
  // Uniform in [0, 1): the top 53 bits, so 1 is never returned.
  double uniform() { return static_cast<double>(next_u64() >> 11) * 0x1.0p-53; }
  std::uint64_t drawn() const { return counter_; }

 private:
  std::uint64_t key_;
  std::uint64_t counter_ = 0;
};

}  // namespace atmosphere::detail
