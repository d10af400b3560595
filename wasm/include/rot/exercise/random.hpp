// The exercises' own randomness: a seed derived from who is answering what, and a PRNG with its
// own distributions. Not the C++ standard library's: its distributions differ across platforms,
// and a student's variant must be the same natively, in the browser and in the grader.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "rot/types.hpp"

namespace rot::exercise {

/// 64-bit FNV-1a of the parts, each followed by a 0 byte (so ("ab","c") ≠ ("a","bc")), then
/// SplitMix64's finalizer to spread the bits.
uint64_t deriveSeed(const std::string& courseId, const std::string& studentId, const std::string& exerciseId,
                    int attempt);

/// The seed as 16 lower-case hex digits (how it crosses to JS without losing bits), and back.
std::string seedToHex(uint64_t seed);
uint64_t seedFromHex(const std::string& hex);

/// xoshiro256** (Blackman & Vigna), seeded through SplitMix64.
/// \warning Draw in separate statements: C++ leaves the order in which a call's arguments (or an
/// operator's operands) are evaluated unspecified, and GCC and clang choose differently, so
/// f(rng.next(), rng.next()) gives one variant natively and another in WebAssembly
/// (tests/core/native-wasm.test.js catches it).
class Rng {
 public:
  explicit Rng(uint64_t seed);
  uint64_t next();
  /// Uniform in [0, 1) with 53 random bits.
  double uniform();
  /// Uniform integer in [lo, hi] (Lemire's nearly-divisionless method, unbiased).
  int integer(int lo, int hi);
  /// One of the items, uniformly.
  template <typename T>
  const T& pick(const std::vector<T>& items) {
    return items[static_cast<size_t>(integer(0, static_cast<int>(items.size()) - 1))];
  }
  /// A uniformly distributed unit quaternion (Shoemake's method).
  Quat rotation();

 private:
  uint64_t s_[4];
};

}  // namespace rot::exercise
