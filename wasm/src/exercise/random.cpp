#include "rot/exercise/random.hpp"

#include <cmath>
#include <cstdio>

#include "rot/checks.hpp"

namespace rot::exercise {

namespace {
uint64_t splitmix(uint64_t& x) {
  uint64_t z = (x += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}
uint64_t rotl(uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
}  // namespace

uint64_t deriveSeed(const std::string& courseId, const std::string& studentId, const std::string& exerciseId,
                    int attempt) {
  if (attempt < 0) throw InvalidInput("attempt must not be negative");
  uint64_t h = 0xcbf29ce484222325ULL;
  auto feed = [&](const std::string& s) {
    for (unsigned char c : s) h = (h ^ c) * 0x100000001b3ULL;
    h = (h ^ 0) * 0x100000001b3ULL;
  };
  feed(courseId);
  feed(studentId);
  feed(exerciseId);
  feed(std::to_string(attempt));
  return splitmix(h);
}

std::string seedToHex(uint64_t seed) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(seed));
  return buf;
}

uint64_t seedFromHex(const std::string& hex) {
  if (hex.size() != 16) throw InvalidInput("a seed is 16 hexadecimal digits, got \"" + hex + "\"");
  uint64_t v = 0;
  for (char c : hex) {
    int d = (c >= '0' && c <= '9')   ? c - '0'
            : (c >= 'a' && c <= 'f') ? c - 'a' + 10
            : (c >= 'A' && c <= 'F') ? c - 'A' + 10
                                     : -1;
    if (d < 0) throw InvalidInput("a seed is 16 hexadecimal digits, got \"" + hex + "\"");
    v = (v << 4) | static_cast<uint64_t>(d);
  }
  return v;
}

Rng::Rng(uint64_t seed) {
  for (uint64_t& s : s_) s = splitmix(seed);
}

uint64_t Rng::next() {
  const uint64_t result = rotl(s_[1] * 5, 7) * 9;
  const uint64_t t = s_[1] << 17;
  s_[2] ^= s_[0];
  s_[3] ^= s_[1];
  s_[1] ^= s_[2];
  s_[0] ^= s_[3];
  s_[2] ^= t;
  s_[3] = rotl(s_[3], 45);
  return result;
}

double Rng::uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

int Rng::integer(int lo, int hi) {
  if (hi < lo) throw InvalidInput("empty integer range");
  const uint64_t range = static_cast<uint64_t>(static_cast<int64_t>(hi) - lo) + 1;
  // Lemire: multiply a 32-bit draw by the range; reject the few low products that would bias.
  uint64_t x = next() >> 32;
  uint64_t m = x * range;
  uint32_t low = static_cast<uint32_t>(m);
  if (low < range) {
    const uint32_t threshold = static_cast<uint32_t>((0x100000000ULL - range) % range);
    while (low < threshold) {
      x = next() >> 32;
      m = x * range;
      low = static_cast<uint32_t>(m);
    }
  }
  return lo + static_cast<int>(m >> 32);
}

Quat Rng::rotation() {
  const double u1 = uniform(), u2 = 2 * kPi * uniform(), u3 = 2 * kPi * uniform();
  const double a = std::sqrt(1 - u1), b = std::sqrt(u1);
  return quat(b * std::cos(u3), a * std::sin(u2), a * std::cos(u2), b * std::sin(u3));
}

}  // namespace rot::exercise
