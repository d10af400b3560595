// Lesson 6's interpolation paths: the naive textbook SLERP (its long way and its precision collapse
// against an exact value in long double), slerpByPower at large |t|, and interpolationPath against the
// axis–angle form of SLERP, the plain LERP sum and Euler matrices written from the convention.
#include <gtest/gtest.h>

#include <cmath>

#include "reference.hpp"

using namespace rot;

namespace {
double dot4(const ref::Q4& a, const ref::Q4& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
}

// q0 followed by the fraction t of the relative rotation q0* q1 about its own axis (q0* q1 taken as given:
// its angle is in [0, 2π), so this is the path to q1 itself, long or short).
ref::Q4 axisAngleSlerp(const ref::Q4& q0, const ref::Q4& q1, double t) {
  const ref::Q4 r = ref::qmul(ref::qconj(q0), q1);
  const double s = std::sqrt(r[1] * r[1] + r[2] * r[2] + r[3] * r[3]);
  const double angle = 2 * std::atan2(s, r[0]);  // in [0, 2π)
  return ref::qmul(q0, ref::qaxis({r[1] / s, r[2] / s, r[3] / s}, t * angle));
}

// The pair q0 = identity, q1 = [cos Ω, sin Ω u] for a unit u, and the exact SLERP between them at t,
// [cos tΩ, sin tΩ u], all in long double: the naive formula's error is measured against it.
struct ExactPair {
  long double omega;
  long double u[3];
  Quat q0, q1;
  long double exact(long double t, int i) const {
    return i == 0 ? std::cos(t * omega) : std::sin(t * omega) * u[i - 1];
  }
};
ExactPair pairAt(long double omega) {
  ExactPair p{omega, {0.48L, -0.6L, 0.64L}, quat(1, 0, 0, 0), {}};
  const long double s = std::sin(omega);
  p.q1 = quat(static_cast<double>(std::cos(omega)), static_cast<double>(s * p.u[0]),
              static_cast<double>(s * p.u[1]), static_cast<double>(s * p.u[2]));
  return p;
}
// The largest error of the vector part of slerp-like `f` at t = 0.3, relative to the distance travelled
// (sin tΩ), against the exact value.
template <typename F>
double relativeError(long double omega, const F& f) {
  const ExactPair p = pairAt(omega);
  const Quat q = f(p.q0, p.q1, 0.3);
  const double got[4] = {q.w, q.x, q.y, q.z};
  long double worst = 0;
  for (int i = 1; i < 4; ++i) worst = std::fmax(worst, std::fabs(got[i] - p.exact(0.3L, i)));
  return static_cast<double>(worst / std::sin(0.3L * omega));
}
}  // namespace

TEST(SlerpNaive, IsTheTextbookFormulaAwayFromZero) {
  ref::Random rng(61);
  for (int n = 0; n < 500; ++n) {
    const ref::Q4 a = rng.quaternion(), b = rng.quaternion();
    const double t = rng.uniform();
    const Quat got = slerpNaive(ref::toCore(a), ref::toCore(b), t);
    // No sign check: it follows b as given, the long way when a·b < 0.
    const ref::Q4 expected = axisAngleSlerp(a, b, t);
    for (int i = 0; i < 4; ++i) EXPECT_NEAR(ref::fromCore(got)[i], expected[i], 1e-9) << n;
  }
}

TEST(SlerpNaive, GoesTheLongWayWhenTheDotProductIsNegative) {
  const Quat q0 = quat(1, 0, 0, 0);
  const Quat q1 = quatFromAxisAngle(Vec3(0, 0, 1), 1.0);
  const Quat minusQ1 = quat(-q1.w, -q1.x, -q1.y, -q1.z);
  // Towards q1 the midpoint is 0.5 rad from q0; towards −q1 (the same rotation) it is (2π − 1)/2.
  EXPECT_NEAR(geodesicAngle(q0, slerpNaive(q0, q1, 0.5)), 0.5, 1e-12);
  EXPECT_NEAR(geodesicAngle(q0, slerpNaive(q0, minusQ1, 0.5)), ref::kPi - 0.5, 1e-12);
  EXPECT_NEAR(geodesicAngle(q0, slerp(q0, minusQ1, 0.5, Path::Short)), 0.5, 1e-12);
}

TEST(SlerpNaive, IsPreciseUntilCosOmegaRoundsToOneThenFails) {
  // What the naive formula loses is Ω: acos near 1 keeps about √ε of it (Ω below 1e-8 reads 0). Its
  // coefficients sin((1 − t)Ω)/sin Ω and sin(tΩ)/sin Ω are 1 − t and t to first order whatever the error
  // in Ω, so the result stays precise, until cos Ω rounds to 1, Ω = 0 and the formula is 0/0. Hence the
  // small-angle fallback of slerp. (A measured fact the lesson states; the exact value is in long double.)
  const auto naive = [](const Quat& a, const Quat& b, double t) { return slerpNaive(a, b, t); };
  const auto robust = [](const Quat& a, const Quat& b, double t) { return slerp(a, b, t, Path::Short); };
  for (long double omega : {0.5L, 1e-3L, 1e-6L, 3e-8L}) EXPECT_LT(relativeError(omega, naive), 1e-14);
  for (long double omega : {1e-9L, 1e-12L}) {
    const ExactPair p = pairAt(omega);
    EXPECT_EQ(p.q1.w, 1.0);  // cos Ω rounds to 1
    try {
      slerpNaive(p.q0, p.q1, 0.3);
      FAIL() << "slerpNaive should refuse the 0/0 at Ω = " << static_cast<double>(omega);
    } catch (const InvalidInput& e) {
      EXPECT_NE(std::string(e.what()).find("0/0"), std::string::npos);
    }
    EXPECT_LT(relativeError(omega, robust), 1e-14);
  }
}

TEST(SlerpByPower, StaysUnitForEveryFiniteT) {
  // Inputs accepted as unit (within 1e-6) and far-out t: the fuzz finding of docs/fuzzing.md.
  const Quat q0 = quat(1 + 5e-7, 0, 0, 0);
  const Quat q1 = quat(0.8 * (1 - 5e-7), 0.6 * (1 - 5e-7), 0, 0);
  for (double t : {-1e12, -3e5, -2.5, 0.0, 0.4, 1.0, 7.0, 1e6, 1e15, 1e100}) {
    const Quat q = slerpByPower(q0, q1, t);
    EXPECT_NEAR(std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z), 1.0, 1e-14) << t;
  }
  // Still the lecture's q0 (q0⁻¹q1)^t inside [0, 1]: the fraction t of the relative rotation.
  ref::Random rng(62);
  for (int n = 0; n < 200; ++n) {
    const ref::Q4 a = rng.quaternion(), b = rng.quaternion();
    const double t = rng.uniform(-3, 3);
    const ref::Q4 expected = axisAngleSlerp(a, b, t);
    const ref::Q4 got = ref::fromCore(slerpByPower(ref::toCore(a), ref::toCore(b), t));
    for (int i = 0; i < 4; ++i) EXPECT_NEAR(got[i], expected[i], 1e-9);
  }
}

TEST(Interpolate, StaysUnitForEveryFiniteT) {
  const Quat q0 = quat(1 + 5e-7, 0, 0, 0), q1 = quat(0, 0, 1 - 5e-7, 0);
  for (InterpolationMethod m : {InterpolationMethod::Lerp, InterpolationMethod::Nlerp,
                                InterpolationMethod::Slerp, InterpolationMethod::SlerpLong})
    for (double t : {-1e9, -2.0, 0.5, 3.0, 1e9}) {
      const Quat q = interpolate(m, q0, q1, t);
      EXPECT_NEAR(std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z), 1.0, 1e-14);
    }
}

namespace {
const EulerConvention kZyx{parseEulerSequence("ZYX"), EulerKind::Intrinsic};
}

TEST(InterpolationPath, SlerpFollowsTheAxisAngleFormAndSpeedsAreAngularSpeedAlongs) {
  ref::Random rng(63);
  for (int k = 0; k < 50; ++k) {
    const ref::Q4 a = rng.quaternion(), b = rng.quaternion();
    const ref::Q4 bNear = dot4(a, b) < 0 ? ref::Q4{-b[0], -b[1], -b[2], -b[3]} : b;
    const int n = 17;
    const InterpolationPath p = interpolationPath(PathMethod::Slerp, ref::toCore(a), ref::toCore(b), n, kZyx);
    ASSERT_EQ(p.quats.size(), 17u);
    for (int i = 0; i < n; ++i) {
      const ref::Q4 expected = axisAngleSlerp(a, bNear, i / 16.0);
      for (int c = 0; c < 4; ++c) EXPECT_NEAR(ref::fromCore(p.quats[i])[c], expected[c], 1e-9);
      EXPECT_NEAR(p.norms[i], 1.0, 1e-15);
    }
    for (PathMethod m : {PathMethod::Lerp, PathMethod::Nlerp, PathMethod::Slerp, PathMethod::SlerpLong}) {
      const InterpolationPath q = interpolationPath(m, ref::toCore(a), ref::toCore(b), n, kZyx);
      EXPECT_EQ(q.angularSpeed,
                angularSpeedAlong(static_cast<InterpolationMethod>(m), ref::toCore(a), ref::toCore(b), n));
    }
    // SLERP's speed is the whole rotation angle, 2Ω, at every t.
    const double theta = 2 * std::acos(std::fabs(dot4(a, b)));
    for (double s : p.angularSpeed) EXPECT_NEAR(s, theta, 1e-5);
  }
}

TEST(InterpolationPath, LerpIsThePlainSumAndItsNormSags) {
  const ref::Q4 a = ref::qaxis({0, 0, 1}, 0.3), b = ref::qaxis({0.6, 0.8, 0}, 2.2);
  const int n = 11;
  const InterpolationPath p = interpolationPath(PathMethod::Lerp, ref::toCore(a), ref::toCore(b), n, kZyx);
  for (int i = 0; i < n; ++i) {
    const double t = i / 10.0;
    double norm2 = 0;
    for (int c = 0; c < 4; ++c) {
      const double expected = (1 - t) * a[c] + t * b[c];
      EXPECT_NEAR(ref::fromCore(p.quats[i])[c], expected, 1e-15);
      norm2 += expected * expected;
    }
    EXPECT_NEAR(p.norms[i], std::sqrt(norm2), 1e-15);
  }
  // At t = ½ the norm is cos(Ω/2) = √((1 + cos Ω)/2), its minimum.
  EXPECT_NEAR(p.norms[5], std::sqrt((1 + dot4(a, b)) / 2), 1e-15);
  for (double v : p.norms) EXPECT_GE(v, p.norms[5]);
}

TEST(InterpolationPath, EulerInterpolatesTheAnglesAndStartsAtQ0) {
  const std::vector<std::string> seqs = {"ZYX", "ZYZ", "XYZ"};
  ref::Random rng(64);
  for (const std::string& name : seqs)
    for (bool intrinsic : {true, false}) {
      const EulerConvention e{parseEulerSequence(name),
                              intrinsic ? EulerKind::Intrinsic : EulerKind::Extrinsic};
      const ref::Q4 a = rng.quaternion(), b = rng.quaternion();
      const Vec3 a0 = eulerFromQuat(e.seq, e.kind, ref::toCore(a)).angles;
      const Vec3 a1 = eulerFromQuat(e.seq, e.kind, ref::toCore(b)).angles;
      const int n = 9;
      const InterpolationPath p = interpolationPath(PathMethod::Euler, ref::toCore(a), ref::toCore(b), n, e);
      for (int c = 0; c < 4; ++c) EXPECT_NEAR(ref::fromCore(p.quats[0])[c], a[c], 1e-12);  // q0 itself
      EXPECT_LT(ref::diffUpToSign(ref::fromCore(p.quats[n - 1]), b), 1e-12);
      for (int i = 0; i < n; ++i) {
        const double t = i / 8.0;
        const Vec3 at = (1 - t) * a0 + t * a1;
        const ref::M3 expected = ref::eulerMatrix(name, intrinsic, {at.x, at.y, at.z});
        EXPECT_LT(ref::maxDiff(ref::matrixOfQuat(ref::fromCore(p.quats[i])), expected), 1e-12);
        EXPECT_NEAR(p.norms[i], 1.0, 1e-15);
        if (i > 0) {
          EXPECT_GT(dot4(ref::fromCore(p.quats[i - 1]), ref::fromCore(p.quats[i])), 0);  // continuous
        }
      }
    }
}

TEST(InterpolationPath, EulerIsSlerpAboutOneAxisAndADetourOtherwise) {
  const Quat a = quatFromAxisAngle(Vec3(0, 0, 1), 0.2), b = quatFromAxisAngle(Vec3(0, 0, 1), 1.4);
  const InterpolationPath one = interpolationPath(PathMethod::Euler, a, b, 21, kZyx);
  for (double s : one.angularSpeed) EXPECT_NEAR(s, 1.2, 1e-6);
  // Yaw, pitch and roll all changing: the angles' straight line is not the great arc, and its speed varies.
  const Quat c = quatFromEuler(kZyx.seq, kZyx.kind, Vec3(0.1, 0.2, 0.1));
  const Quat d = quatFromEuler(kZyx.seq, kZyx.kind, Vec3(2.5, 1.2, -2.0));
  const InterpolationPath euler = interpolationPath(PathMethod::Euler, c, d, 41, kZyx);
  const InterpolationPath arc = interpolationPath(PathMethod::Slerp, c, d, 41, kZyx);
  double farthest = 0, lo = 1e9, hi = 0;
  for (int i = 0; i < 41; ++i) {
    farthest = std::fmax(farthest, geodesicAngle(euler.quats[i], arc.quats[i]));
    lo = std::fmin(lo, euler.angularSpeed[i]);
    hi = std::fmax(hi, euler.angularSpeed[i]);
  }
  EXPECT_GT(farthest, 0.2);
  EXPECT_GT(hi - lo, 0.5);
  // It is longer than the arc: its total angle exceeds the geodesic angle.
  double length = 0;
  for (int i = 1; i < 41; ++i) length += geodesicAngle(euler.quats[i - 1], euler.quats[i]);
  EXPECT_GT(length, geodesicAngle(c, d) + 0.1);
}

TEST(InterpolationPath, RefusesBadInput) {
  const Quat a = quat(1, 0, 0, 0), b = quat(0, 1, 0, 0);
  EXPECT_THROW(interpolationPath(PathMethod::Slerp, a, b, 1, kZyx), InvalidInput);
  EXPECT_THROW(interpolationPath(PathMethod::Slerp, a, quat(2, 0, 0, 0), 5, kZyx), InvalidInput);
  EXPECT_THROW(parsePathMethod("cubic"), InvalidInput);
  EXPECT_EQ(parsePathMethod("euler"), PathMethod::Euler);
  EXPECT_EQ(parsePathMethod("slerp-long"), PathMethod::SlerpLong);
}
