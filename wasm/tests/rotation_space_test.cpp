// The space of rotations (rot/rotation_space.hpp): the stereographic projection of S³, the angle of
// a point of S³ read by acos and by atan2, and the seeded samplers, each against a computation of
// its own (the half-angle identity tan(θ/4), long double, the Haar density of |w|).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "reference.hpp"
#include "rot/batch.hpp"
#include "rot/rot.hpp"

namespace {

using ref::kPi;

// The projection of (cos θ/2, sin θ/2 u) is tan(θ/4) u: 1 + cos(θ/2) = 2 cos²(θ/4) and
// sin(θ/2) = 2 sin(θ/4) cos(θ/4). An identity of trigonometry, not the formula under test.
ref::V3 projectionByQuarterAngle(const ref::V3& u, double theta) {
  const double t = std::tan(theta / 4);
  return {t * u[0], t * u[1], t * u[2]};
}

TEST(Stereographic, IsTanOfAQuarterAngleAlongTheAxisOverTheWholeSphere) {
  ref::Random rng(15);
  for (int i = 0; i < 500; ++i) {
    const ref::V3 u = rng.unitVector();
    // θ in (0, 2π): past π the point is −q of a rotation of angle 2π − θ, w < 0, outside the unit ball.
    const double theta = rng.uniform(1e-3, 2 * kPi - 1e-2);
    const rot::Vec3 p = rot::stereographicFromQuat(ref::toCore(ref::qaxis(u, theta)));
    const ref::V3 want = projectionByQuarterAngle(u, theta);
    // 1 + w carries an absolute error of about ε, so far out (near the pole) p keeps ε(1 + |p|²) of
    // relative precision.
    const double size = 1 + std::sqrt(want[0] * want[0] + want[1] * want[1] + want[2] * want[2]);
    EXPECT_LT(ref::maxDiff(ref::fromCore(p), want), 4e-15 * size * size * size) << "theta " << theta;
  }
}

TEST(Stereographic, IdentityAtTheCentreHalfTurnsOnTheUnitSphereAntipodesInverted) {
  EXPECT_EQ(ref::fromCore(rot::stereographicFromQuat(rot::quat(1, 0, 0, 0))), (ref::V3{0, 0, 0}));
  ref::Random rng(16);
  for (int i = 0; i < 200; ++i) {
    const ref::V3 u = rng.unitVector();
    EXPECT_NEAR(glm::length(rot::stereographicFromQuat(ref::toCore(ref::qaxis(u, kPi)))), 1.0, 1e-15);
    // q and −q: p and −p/|p|² (both the same rotation).
    const ref::Q4 q = rng.quaternion();
    if (std::abs(q[0]) > 0.999) continue;
    const rot::Vec3 p = rot::stereographicFromQuat(ref::toCore(q));
    const rot::Vec3 m = rot::stereographicFromQuat(rot::quat(-q[0], -q[1], -q[2], -q[3]));
    const rot::Vec3 inverted = -p / glm::dot(p, p);
    EXPECT_LT(glm::length(m - inverted), 1e-12 * (1 + glm::length(m)));
  }
}

TEST(Stereographic, RefusesThePoleAndWhatIsNotAUnitQuaternion) {
  try {
    rot::stereographicFromQuat(rot::quat(-1, 0, 0, 0));
    FAIL() << "the pole was projected";
  } catch (const rot::InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("pole"), std::string::npos) << e.what();
  }
  EXPECT_THROW(rot::stereographicFromQuat(rot::quat(2, 0, 0, 0)), rot::InvalidInput);
  EXPECT_THROW(rot::stereographicFromQuat(rot::quat(std::nan(""), 0, 0, 0)), rot::InvalidInput);
  EXPECT_THROW(rot::quatFromStereographic(rot::Vec3(std::numeric_limits<double>::infinity(), 0, 0)),
               rot::InvalidInput);
  EXPECT_THROW(rot::quatFromStereographic(rot::Vec3(1e200, 0, 0)), rot::InvalidInput);
  // Near the pole but not at it: a far point, in the right direction.
  const rot::Vec3 far = rot::stereographicFromQuat(ref::toCore(ref::qaxis({0, 0, 1}, 2 * kPi - 1e-3)));
  // tan((2π − 1e-3)/4) = cot(2.5e-4): about 4000 along +z, to ε(1 + |p|²) ≈ 4e-9 relative.
  EXPECT_NEAR(far.z / (1.0 / std::tan(1e-3 / 4)), 1.0, 1e-8);
}

TEST(Stereographic, ItsInverseGivesBackTheQuaternionWithItsSign) {
  ref::Random rng(17);
  for (int i = 0; i < 500; ++i) {
    const ref::V3 u = rng.unitVector();
    const double theta = rng.uniform(0, 2 * kPi - 1e-2);
    const ref::V3 p = projectionByQuarterAngle(u, theta);
    const ref::Q4 want = ref::qaxis(u, theta);
    const ref::Q4 got = ref::fromCore(rot::quatFromStereographic(ref::toCore(p)));
    for (int k = 0; k < 4; ++k) EXPECT_NEAR(got[k], want[k], 1e-13) << "theta " << theta;
  }
  for (const auto& f : ref::propertyRotations(200)) {
    if (f.q[0] < -0.999) continue;
    const rot::Quat q = ref::toCore(f.q);
    const ref::Q4 back = ref::fromCore(rot::quatFromStereographic(rot::stereographicFromQuat(q)));
    for (int k = 0; k < 4; ++k) EXPECT_NEAR(back[k], f.q[k], 1e-14) << f.name;
  }
}

TEST(Stereographic, TheBatchGivesTheBitsOfTheSingleCallAndNamesABadItem) {
  std::vector<double> q, out;
  for (const auto& f : ref::propertyRotations(100))
    if (f.q[0] > -0.999) q.insert(q.end(), f.q.begin(), f.q.end());
  const int n = static_cast<int>(q.size() / 4);
  out.assign(3 * n, 0);
  rot::batch::stereographicFromQuats(q.data(), out.data(), n);
  for (int i = 0; i < n; ++i) {
    const rot::Vec3 p =
        rot::stereographicFromQuat(rot::quat(q[4 * i], q[4 * i + 1], q[4 * i + 2], q[4 * i + 3]));
    EXPECT_EQ(out[3 * i], p.x);
    EXPECT_EQ(out[3 * i + 1], p.y);
    EXPECT_EQ(out[3 * i + 2], p.z);
  }
  std::vector<double> bad = {1, 0, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0};
  std::vector<double> o(9);
  try {
    rot::batch::stereographicFromQuats(bad.data(), o.data(), 3);
    FAIL() << "the pole was projected";
  } catch (const rot::InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("item 2"), std::string::npos) << e.what();
  }
  bad = {1, 0, 0, 0, 0, 2, 0, 0};
  EXPECT_THROW(rot::batch::stereographicFromQuats(bad.data(), o.data(), 2), rot::InvalidInput);
}

// The angle of (cos t/2, sin t/2 u), in long double: 2 atan2(|v|, w) with every step in extended
// precision, from the double quaternion the core receives.
long double angleInLongDouble(const ref::Q4& q) {
  const long double v =
      std::sqrt(static_cast<long double>(q[1]) * q[1] + static_cast<long double>(q[2]) * q[2] +
                static_cast<long double>(q[3]) * q[3]);
  return 2 * std::atan2(v, static_cast<long double>(q[0]));
}

TEST(AngleOfAPoint, Atan2IsPreciseEverywhereAcosLosesTheDigitsNearTheIdentity) {
  const ref::V3 u = {2.0 / 3, -1.0 / 3, 2.0 / 3};
  for (double t : {1e-12, 1e-9, 1e-7, 1e-5, 1e-3, 0.1, 1.0, 2.0, 3.0, kPi, 4.0, 6.0}) {
    const ref::Q4 q = ref::qaxis(u, t);
    const long double want = angleInLongDouble(q);
    const double byAtan2 = rot::angleFromQuatByAtan2(ref::toCore(q));
    EXPECT_LT(std::abs(byAtan2 - want), 4e-16L * want) << "t " << t;
  }
  // θ = 1e-9: cos(θ/2) rounds to 1, so the slide's formula reads no rotation at all.
  const ref::Q4 tiny = ref::qaxis(u, 1e-9);
  EXPECT_EQ(tiny[0], 1.0);
  EXPECT_EQ(rot::angleFromQuatByAcos(ref::toCore(tiny)), 0.0);
  // θ = 1e-6: acos keeps only a few digits (w = 1 − 1.25e-13 is known to 1.1e-16).
  const ref::Q4 small = ref::qaxis(u, 1e-6);
  const double errAcos = std::abs(rot::angleFromQuatByAcos(ref::toCore(small)) - 1e-6) / 1e-6;
  EXPECT_GT(errAcos, 1e-6);
  EXPECT_LT(errAcos, 1e-2);
  // Far from the identity both agree to the last digits; past π (w < 0) both give 2π − the angle of −q.
  for (double t : {0.5, 2.0, 4.0, 5.5}) {
    const rot::Quat q = ref::toCore(ref::qaxis(u, t));
    EXPECT_NEAR(rot::angleFromQuatByAcos(q), t, 1e-14);
    EXPECT_NEAR(rot::angleFromQuatByAtan2(q), t, 1e-14);
  }
  EXPECT_THROW(rot::angleFromQuatByAcos(rot::quat(1, 1, 0, 0)), rot::InvalidInput);
  EXPECT_THROW(rot::angleFromQuatByAtan2(rot::quat(0, 0, 0, 0)), rot::InvalidInput);
}

// The Haar measure on S³ in the coordinate w: density (2/π)√(1 − w²) on [−1, 1] (the 2-sphere of
// radius √(1 − w²) at height w, of area 4π(1 − w²), over the volume 2π² of S³, times the
// 1/√(1 − w²) of the slope). For |w| on [0, 1]: F(a) = (2/π)(a√(1 − a²) + asin a).
double absWCdf(double a) { return 2 / kPi * (a * std::sqrt(1 - a * a) + std::asin(a)); }

// Pearson's χ² of the |w| of n quaternions against that law, in `bins` equal-width bins.
double chiSquareOfAbsW(const std::vector<double>& q, int bins) {
  const int n = static_cast<int>(q.size() / 4);
  std::vector<int> count(bins, 0);
  for (int i = 0; i < n; ++i) count[std::min(bins - 1, static_cast<int>(std::abs(q[4 * i]) * bins))]++;
  double chi2 = 0;
  for (int b = 0; b < bins; ++b) {
    const double expected = n * (absWCdf((b + 1.0) / bins) - absWCdf(static_cast<double>(b) / bins));
    chi2 += (count[b] - expected) * (count[b] - expected) / expected;
  }
  return chi2;
}

// χ² with 19 degrees of freedom exceeds 43.82 with probability 0.001.
constexpr double kChi2Df19At001 = 43.82;

TEST(Sampling, UniformQuaternionsFollowTheHaarLawOfW) {
  const int n = 20000;
  std::vector<double> q(4 * n);
  rot::batch::randomQuatsUniform(2026, q.data(), n);
  for (int i = 0; i < n; ++i)
    EXPECT_NEAR(std::hypot(std::hypot(q[4 * i], q[4 * i + 1]), std::hypot(q[4 * i + 2], q[4 * i + 3])), 1.0,
                1e-15);
  EXPECT_LT(chiSquareOfAbsW(q, 20), kChi2Df19At001);
  // The sign is as drawn: about half the points have w < 0.
  int negative = 0;
  for (int i = 0; i < n; ++i) negative += q[4 * i] < 0;
  EXPECT_NEAR(negative, n / 2, 4 * std::sqrt(n / 4.0));
  // Each of x, y, z is as likely as w: the same law for |x| (the measure has no favourite axis).
  std::vector<double> swapped(q);
  for (int i = 0; i < n; ++i) std::swap(swapped[4 * i], swapped[4 * i + 3]);
  EXPECT_LT(chiSquareOfAbsW(swapped, 20), kChi2Df19At001);
}

TEST(Sampling, TheTestCanFailAndEulerAnglesDrawnUniformlyFailIt) {
  const int n = 20000;
  std::vector<double> q(4 * n);
  // A law the test must reject: w uniform in [−1, 1] (then normalised with an arbitrary vector part).
  ref::Random rng(3);
  for (int i = 0; i < n; ++i) {
    const double w = rng.uniform(-1, 1), r = std::sqrt(1 - w * w);
    const ref::V3 u = rng.unitVector();
    q[4 * i] = w, q[4 * i + 1] = r * u[0], q[4 * i + 2] = r * u[1], q[4 * i + 3] = r * u[2];
  }
  EXPECT_GT(chiSquareOfAbsW(q, 20), 10 * kChi2Df19At001);
  for (const std::string seq : {"ZYZ", "XYZ", "ZXY"}) {
    rot::batch::randomQuatsEulerUniform(2026, seq, q.data(), n);
    EXPECT_GT(chiSquareOfAbsW(q, 20), 10 * kChi2Df19At001) << seq;
    // Each item is the rotation of some triple of the sequence: a unit quaternion.
    for (int i = 0; i < n; i += 97)
      EXPECT_NEAR(std::sqrt(q[4 * i] * q[4 * i] + q[4 * i + 1] * q[4 * i + 1] + q[4 * i + 2] * q[4 * i + 2] +
                            q[4 * i + 3] * q[4 * i + 3]),
                  1.0, 1e-15);
  }
}

TEST(Sampling, EulerSamplesAreTheRotationsOfTriplesInTheirRanges) {
  const int n = 2000;
  std::vector<double> q(4 * n);
  for (const std::string seq : {"ZYZ", "XYZ"}) {
    rot::batch::randomQuatsEulerUniform(99, seq, q.data(), n);
    const bool proper = seq[0] == seq[2];
    double lowest = 10, highest = -10;
    for (int i = 0; i < n; ++i) {
      const rot::Quat u = rot::quat(q[4 * i], q[4 * i + 1], q[4 * i + 2], q[4 * i + 3]);
      // The middle angle read back (it is unique at every point away from the lock).
      const double b =
          rot::eulerFromQuat(rot::parseEulerSequence(seq), rot::EulerKind::Intrinsic, u).angles.y;
      lowest = std::min(lowest, b), highest = std::max(highest, b);
    }
    EXPECT_NEAR(lowest, proper ? 0 : -kPi / 2, 0.01) << seq;
    EXPECT_NEAR(highest, proper ? kPi : kPi / 2, 0.01) << seq;
  }
  EXPECT_THROW(rot::batch::randomQuatsEulerUniform(1, "ABC", q.data(), 1), rot::InvalidInput);
}

TEST(Sampling, ASeedGivesTheSameDrawAnotherSeedAnother) {
  std::vector<double> a(400), b(400), c(400);
  rot::batch::randomQuatsUniform(7, a.data(), 100);
  rot::batch::randomQuatsUniform(7, b.data(), 100);
  rot::batch::randomQuatsUniform(8, c.data(), 100);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
  // The first n of a longer draw are the draw of n.
  std::vector<double> longer(800);
  rot::batch::randomQuatsUniform(7, longer.data(), 200);
  EXPECT_TRUE(std::equal(a.begin(), a.end(), longer.begin()));
  EXPECT_THROW(rot::batch::randomQuatsUniform(7, a.data(), -1), rot::InvalidInput);
}

}  // namespace
