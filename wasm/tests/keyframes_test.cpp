// Keyframes: piecewise SLERP and SQUAD through the keys, SQUAD's control points against Shoemake's formula
// written with axis–angle pieces, and the angular velocity at the inner keys: a jump for piecewise SLERP,
// continuous for SQUAD (checked numerically from both sides).
#include <gtest/gtest.h>

#include <cmath>

#include "reference.hpp"

using namespace rot;

namespace {
double dot4(const ref::Q4& a, const ref::Q4& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
}
ref::Q4 neg(const ref::Q4& q) { return {-q[0], -q[1], -q[2], -q[3]}; }

// Five keys of a camera's turn, one with the sign a quaternion source may well hand over (w < 0).
std::vector<Quat> fiveKeys() {
  return {quatFromAxisAngle(Vec3(0, 0, 1), 0.0), quatFromAxisAngle(Vec3(0, 0, 1), 0.9),
          quat(-0.70710678118654752, 0, -0.70710678118654752, 0),  // −(90° about y)
          quatFromAxisAngle(Vec3(1, 1, 0), 1.2), quatFromAxisAngle(Vec3(0.2, -1, 0.4), 2.0)};
}

// The rotation vector θu of a unit quaternion (w ≥ 0 taken), from its axis–angle pieces.
ref::V3 rotationVector(ref::Q4 q) {
  if (q[0] < 0) q = neg(q);
  const double s = std::sqrt(q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  if (s == 0) return {0, 0, 0};
  const double theta = 2 * std::atan2(s, q[0]);
  return {theta * q[1] / s, theta * q[2] / s, theta * q[3] / s};
}
}  // namespace

TEST(Keyframes, AlignKeySignsKeepsTheRotationsAndMakesEveryStepShort) {
  const std::vector<Quat> keys = fiveKeys();
  const std::vector<Quat> aligned = alignKeySigns(keys);
  ASSERT_EQ(aligned.size(), keys.size());
  for (size_t i = 0; i < keys.size(); ++i) {
    EXPECT_LT(ref::diffUpToSign(ref::fromCore(aligned[i]), ref::fromCore(keys[i])), 1e-15);
    if (i > 0) {
      EXPECT_GE(dot4(ref::fromCore(aligned[i - 1]), ref::fromCore(aligned[i])), 0);
    }
  }
  EXPECT_LT(aligned[2].w * keys[2].w, 0);  // the w < 0 key was flipped
}

TEST(Keyframes, ControlPointsAreShoemakesFormula) {
  const std::vector<Quat> keys = alignKeySigns(fiveKeys());
  const std::vector<Quat> s = squadControlPoints(fiveKeys());
  EXPECT_LT(ref::diffUpToSign(ref::fromCore(s.front()), ref::fromCore(keys.front())), 1e-15);
  EXPECT_LT(ref::diffUpToSign(ref::fromCore(s.back()), ref::fromCore(keys.back())), 1e-15);
  for (size_t i = 1; i + 1 < keys.size(); ++i) {
    const ref::Q4 q = ref::fromCore(keys[i]);
    // log(q_i⁻¹ q_{i±1}) = (θ/2) u: half the rotation vector of the relative rotation.
    const ref::V3 next = rotationVector(ref::qmul(ref::qconj(q), ref::fromCore(keys[i + 1])));
    const ref::V3 prev = rotationVector(ref::qmul(ref::qconj(q), ref::fromCore(keys[i - 1])));
    // exp(−(L+ + L−)/4) with L = v/2: the rotation by the vector −(v+ + v−)/4.
    const ref::V3 v = {-(next[0] + prev[0]) / 4, -(next[1] + prev[1]) / 4, -(next[2] + prev[2]) / 4};
    const double angle = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    const ref::Q4 expected = ref::qmul(q, ref::qaxis({v[0] / angle, v[1] / angle, v[2] / angle}, angle));
    for (int c = 0; c < 4; ++c) EXPECT_NEAR(ref::fromCore(s[i])[c], expected[c], 1e-14) << i;
  }
}

TEST(Keyframes, BothCurvesPassThroughEveryKey) {
  const std::vector<Quat> keys = fiveKeys();
  const std::vector<Quat> aligned = alignKeySigns(keys);
  const std::vector<Quat> s = squadControlPoints(keys);
  for (size_t i = 0; i < keys.size(); ++i) {
    const double t = i / 4.0;
    for (const Quat& q : {squad(keys, s, t), piecewiseSlerp(keys, t)})
      for (int c = 0; c < 4; ++c) EXPECT_NEAR(ref::fromCore(q)[c], ref::fromCore(aligned[i])[c], 1e-14) << i;
  }
}

TEST(Keyframes, PiecewiseSlerpIsSlerpOnEachSegment) {
  const std::vector<Quat> aligned = alignKeySigns(fiveKeys());
  for (int i = 0; i < 4; ++i)
    for (double h : {0.25, 0.5, 0.8}) {
      const ref::Q4 a = ref::fromCore(aligned[i]), b = ref::fromCore(aligned[i + 1]);
      // q_i followed by the fraction h of q_i⁻¹ q_{i+1} about its axis.
      const ref::Q4 r = ref::qmul(ref::qconj(a), b);
      const ref::V3 v = rotationVector(r);
      const double angle = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
      const ref::Q4 expected =
          ref::qmul(a, ref::qaxis({v[0] / angle, v[1] / angle, v[2] / angle}, h * angle));
      const Quat got = piecewiseSlerp(fiveKeys(), (i + h) / 4);
      EXPECT_LT(ref::diffUpToSign(ref::fromCore(got), expected), 1e-14);
    }
}

TEST(Keyframes, TheSignOfAKeyDoesNotChangeTheCurve) {
  std::vector<Quat> flipped = fiveKeys();
  flipped[1] = -flipped[1];
  flipped[3] = -flipped[3];
  const std::vector<Quat> s1 = squadControlPoints(fiveKeys()), s2 = squadControlPoints(flipped);
  for (double t = 0; t <= 1; t += 0.05) {
    EXPECT_LT(
        ref::diffUpToSign(ref::fromCore(squad(fiveKeys(), s1, t)), ref::fromCore(squad(flipped, s2, t))),
        1e-14);
    EXPECT_LT(ref::diffUpToSign(ref::fromCore(piecewiseSlerp(fiveKeys(), t)),
                                ref::fromCore(piecewiseSlerp(flipped, t))),
              1e-14);
  }
}

TEST(Keyframes, PiecewiseSlerpKinksAtTheKeysAndSquadDoesNot) {
  const std::vector<Quat> keys = fiveKeys();
  for (int i = 1; i <= 3; ++i) {
    const double t = i / 4.0;
    const Vec3 pl = keyframeAngularVelocity(KeyframeMethod::PiecewiseSlerp, keys, t, true);
    const Vec3 pr = keyframeAngularVelocity(KeyframeMethod::PiecewiseSlerp, keys, t, false);
    const Vec3 sl = keyframeAngularVelocity(KeyframeMethod::Squad, keys, t, true);
    const Vec3 sr = keyframeAngularVelocity(KeyframeMethod::Squad, keys, t, false);
    EXPECT_GT(glm::length(pl - pr), 0.5) << "key " << i;
    EXPECT_LT(glm::length(sl - sr), 1e-5 * glm::length(sl)) << "key " << i;
    // From the left and right of the key, evaluated just beside it with plain differences of the curve.
    const std::vector<Quat> s = squadControlPoints(keys);
    const double d = 1e-4, e = 1e-6;
    const auto omegaAt = [&](double u) {
      const ref::Q4 r =
          ref::qmul(ref::fromCore(squad(keys, s, u + e)), ref::qconj(ref::fromCore(squad(keys, s, u - e))));
      const ref::V3 v = rotationVector(r);
      return Vec3(v[0], v[1], v[2]) / (2 * e);
    };
    EXPECT_LT(glm::length(omegaAt(t - d) - omegaAt(t + d)), 1e-2 * glm::length(sl));
  }
}

TEST(Keyframes, ThePathSamplesTheCurveWithItsSpeed) {
  const std::vector<Quat> keys = fiveKeys();
  const std::vector<Quat> s = squadControlPoints(keys);
  const int n = 33;
  for (KeyframeMethod m : {KeyframeMethod::Squad, KeyframeMethod::PiecewiseSlerp}) {
    const KeyframePath p = keyframePath(m, keys, n);
    ASSERT_EQ(p.quats.size(), 33u);
    for (int k = 0; k < n; ++k) {
      const double t = k / 32.0;
      const Quat expected = m == KeyframeMethod::Squad ? squad(keys, s, t) : piecewiseSlerp(keys, t);
      EXPECT_LT(ref::diffUpToSign(ref::fromCore(p.quats[k]), ref::fromCore(expected)), 1e-15);
      EXPECT_NEAR(p.angularSpeed[k], glm::length(p.angularVelocity[k]), 1e-12);
    }
  }
  // Piecewise SLERP runs each segment at constant speed: its rotation angle times K − 1 = 4.
  const KeyframePath p = keyframePath(KeyframeMethod::PiecewiseSlerp, keys, n);
  const std::vector<Quat> a = alignKeySigns(keys);
  for (int k = 0; k < n - 1; ++k) {
    const int seg = k / 8;
    EXPECT_NEAR(p.angularSpeed[k], 4 * geodesicAngle(a[seg], a[seg + 1]), 1e-6) << k;
  }
}

TEST(Keyframes, TwoKeysMakeSquadSlerp) {
  const std::vector<Quat> keys = {quatFromAxisAngle(Vec3(1, 0, 0), 0.3),
                                  quatFromAxisAngle(Vec3(0, 1, 1), 1.9)};
  const std::vector<Quat> s = squadControlPoints(keys);
  for (double t : {0.0, 0.3, 0.5, 0.9, 1.0})
    EXPECT_LT(ref::diffUpToSign(ref::fromCore(squad(keys, s, t)),
                                ref::fromCore(slerp(keys[0], keys[1], t, Path::Short))),
              1e-14);
}

TEST(Keyframes, RefuseBadInput) {
  const std::vector<Quat> keys = fiveKeys();
  const std::vector<Quat> s = squadControlPoints(keys);
  EXPECT_THROW(alignKeySigns({quat(1, 0, 0, 0)}), InvalidInput);
  EXPECT_THROW(alignKeySigns({quat(1, 0, 0, 0), quat(2, 0, 0, 0)}), InvalidInput);
  EXPECT_THROW(squad(keys, std::vector<Quat>(s.begin(), s.end() - 1), 0.5), InvalidInput);
  EXPECT_THROW(squad(keys, s, 1.5), InvalidInput);
  EXPECT_THROW(piecewiseSlerp(keys, -0.1), InvalidInput);
  EXPECT_THROW(keyframePath(KeyframeMethod::Squad, keys, 1), InvalidInput);
  EXPECT_THROW(parseKeyframeMethod("bezier"), InvalidInput);
}
