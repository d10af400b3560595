// Rodrigues' formula piece by piece (rodriguesParts, rodriguesTerms) and the two ways back from a
// matrix to (θ, u) (axisAngleByTrace, axisAngleByAtan2), each against reference.hpp's vector form
// of the formula, its quaternion p' = q p q*, or the (θ, u) the matrix was built from.
#include <gtest/gtest.h>

#include "reference.hpp"

using namespace rot;

namespace {

ref::V3 cross(const ref::V3& a, const ref::V3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
double dot(const ref::V3& a, const ref::V3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
double norm(const ref::V3& a) { return std::sqrt(dot(a, a)); }
ref::V3 scaled(double k, const ref::V3& a) { return {k * a[0], k * a[1], k * a[2]}; }
// The cross-product matrix typed in from the slide, entry by entry.
ref::M3 crossMatrixTyped(const ref::V3& u) {
  return {{{0, -u[2], u[1]}, {u[2], 0, -u[0]}, {-u[1], u[0], 0}}};
}
// uuᵀ − I from the outer product.
ref::M3 outerMinusIdentity(const ref::V3& u) {
  ref::M3 m{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m[i][j] = u[i] * u[j] - (i == j ? 1.0 : 0.0);
  return m;
}
ref::M3 scaled(double k, const ref::M3& a) {
  ref::M3 m{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m[i][j] = k * a[i][j];
  return m;
}

// Seeded (axis, angle, vector) triples; the axes are NOT unit (the functions normalize).
struct Case {
  ref::V3 axis;  // some non-unit multiple of u
  ref::V3 u;
  double angle;
  ref::V3 v;
};
std::vector<Case> cases(int count) {
  ref::Random rng(20261215);
  std::vector<Case> out;
  for (int n = 0; n < count; ++n) {
    const ref::V3 u = rng.unitVector();
    const double scale = rng.uniform(0.1, 7.0);
    const ref::V3 v = {rng.uniform(-2, 2), rng.uniform(-2, 2), rng.uniform(-2, 2)};
    out.push_back({scaled(scale, u), u, rng.uniform(-2 * ref::kPi, 2 * ref::kPi), v});
  }
  return out;
}

}  // namespace

TEST(RodriguesParts, ThePiecesAreWhatTheSlideSaysAndAddUpToTheRotatedVector) {
  for (const Case& c : cases(500)) {
    const RodriguesParts p = rodriguesParts(ref::toCore(c.axis), c.angle, ref::toCore(c.v));
    const ref::V3 along = ref::fromCore(p.along), across = ref::fromCore(p.across);
    const ref::V3 turned = ref::fromCore(p.turned), image = ref::fromCore(p.image);
    EXPECT_LT(ref::maxDiff(along, scaled(dot(c.u, c.v), c.u)), 1e-14);
    // across is v minus its part on the axis: perpendicular to u, and along + across = v.
    EXPECT_NEAR(dot(across, c.u), 0, 1e-14);
    EXPECT_LT(ref::maxDiff({along[0] + across[0], along[1] + across[1], along[2] + across[2]}, c.v), 1e-14);
    // turned is across turned by 90° about u: same length, perpendicular to both u and across.
    EXPECT_LT(ref::maxDiff(turned, cross(c.u, c.v)), 1e-14);
    EXPECT_NEAR(norm(turned), norm(across), 1e-13);
    EXPECT_NEAR(dot(turned, across), 0, 1e-13);
    EXPECT_NEAR(dot(cross(across, turned), c.u), dot(across, across), 1e-13);  // +90°, not −90°
    // image is R(θ, u) v: the vector form of the formula, and the quaternion's q v q*.
    EXPECT_LT(ref::maxDiff(image, ref::rotateRodrigues(c.u, c.angle, c.v)), 1e-13);
    EXPECT_LT(ref::maxDiff(image, ref::qrotate(ref::qaxis(c.u, c.angle), c.v)), 1e-13);
  }
}

TEST(RodriguesParts, AVectorOnTheAxisDoesNotMoveAndOneAcrossItTurnsInItsPlane) {
  const ref::V3 u = {1.0 / 3, 2.0 / 3, 2.0 / 3};
  const RodriguesParts onAxis = rodriguesParts(Vec3(1, 2, 2), 2.0, Vec3(2, 4, 4));
  EXPECT_LT(ref::maxDiff(ref::fromCore(onAxis.across), {0, 0, 0}), 1e-15);
  EXPECT_LT(ref::maxDiff(ref::fromCore(onAxis.image), {2, 4, 4}), 1e-14);
  const ref::V3 w = {2, -2, 1};  // ⟂ (1, 2, 2)
  const RodriguesParts perp = rodriguesParts(Vec3(1, 2, 2), ref::kPi / 2, ref::toCore(w));
  EXPECT_LT(ref::maxDiff(ref::fromCore(perp.along), {0, 0, 0}), 1e-15);
  EXPECT_LT(ref::maxDiff(ref::fromCore(perp.image), cross(u, w)), 1e-14);  // a quarter turn: R v = u × v
}

TEST(RodriguesTerms, TheTermsAreTheSlidesMatricesAndSumToTheRotation) {
  for (const Case& c : cases(500)) {
    const RodriguesTerms t = rodriguesTerms(ref::toCore(c.axis), c.angle);
    const ref::M3 U = ref::fromCore(t.cross);
    EXPECT_LT(ref::maxDiff(U, crossMatrixTyped(c.u)), 1e-15);
    EXPECT_LT(ref::maxDiff(ref::apply(U, c.v), cross(c.u, c.v)), 1e-14);  // U v = u × v
    EXPECT_EQ(ref::maxDiff(ref::transpose(U), scaled(-1, U)), 0.0);       // Uᵀ = −U exactly
    EXPECT_LT(ref::maxDiff(ref::fromCore(t.crossSquared), outerMinusIdentity(c.u)), 1e-15);
    EXPECT_LT(ref::maxDiff(ref::fromCore(t.sinTerm), scaled(std::sin(c.angle), crossMatrixTyped(c.u))),
              1e-15);
    EXPECT_LT(ref::maxDiff(ref::fromCore(t.cosTerm), scaled(1 - std::cos(c.angle), outerMinusIdentity(c.u))),
              1e-15);
    // The sum, against the matrix whose columns are the images of the basis by the vector form.
    const ref::M3 R = ref::matrixAxisAngle(c.u, c.angle);
    EXPECT_LT(ref::maxDiff(ref::fromCore(t.matrix), R), 1e-14);
    EXPECT_LT(ref::maxDiff(ref::fromCore(t.matrix),
                           ref::fromCore(matrixFromAxisAngle(ref::toCore(c.axis), c.angle))),
              1e-15);
    // sin θ U is the antisymmetric part of R; I + (1 − cos θ) U² its symmetric part.
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        EXPECT_NEAR(ref::fromCore(t.sinTerm)[i][j], (R[i][j] - R[j][i]) / 2, 1e-14);
        EXPECT_NEAR((i == j ? 1.0 : 0.0) + ref::fromCore(t.cosTerm)[i][j], (R[i][j] + R[j][i]) / 2, 1e-14);
      }
  }
}

TEST(AxisAngleByAtan2, GivesBackTheAxisAndAngleTheMatrixWasBuiltFrom) {
  ref::Random rng(77);
  for (int n = 0; n < 2000; ++n) {
    const ref::V3 u = rng.unitVector();
    const double t = rng.uniform(1e-3, ref::kPi - 1e-3);
    const AxisAngle aa = axisAngleByAtan2(ref::toCore(ref::matrixAxisAngle(u, t)));
    EXPECT_NEAR(aa.angle, t, 1e-14) << n;
    EXPECT_LT(ref::maxDiff(ref::fromCore(aa.axis), u), 1e-12) << n;
  }
}

TEST(AxisAngleByAtan2, AgreesWithTheQuaternionRouteOnEveryTrickyRotation) {
  for (const ref::Fixture& f : ref::propertyRotations(300)) {
    const ref::M3 R = ref::matrixOfQuat(f.q);
    const AxisAngle robust = axisAngleByAtan2(ref::toCore(R));
    const AxisAngle viaQuat = axisAngleFromMatrix(ref::toCore(R));
    EXPECT_NEAR(robust.angle, viaQuat.angle, 1e-14) << f.name;
    EXPECT_NEAR(glm::length(robust.axis), 1.0, 1e-15) << f.name;
    // The same rotation back (at π the two axes may be opposite, which is the same rotation).
    EXPECT_LT(ref::maxDiff(ref::matrixAxisAngle(ref::fromCore(robust.axis), robust.angle), R), 1e-14)
        << f.name;
    if (robust.angle < ref::kPi - 1e-6)
      EXPECT_LT(ref::maxDiff(ref::fromCore(robust.axis), ref::fromCore(viaQuat.axis)), 1e-7) << f.name;
  }
}

TEST(AxisAngleByAtan2, KeepsItsDigitsNearZeroAndNearAHalfTurn) {
  const ref::V3 u = {2.0 / 7, 3.0 / 7, 6.0 / 7};
  for (double t : {1e-5, 1e-8, 1e-12}) {
    const AxisAngle aa = axisAngleByAtan2(ref::toCore(ref::matrixAxisAngle(u, t)));
    EXPECT_NEAR(aa.angle, t, t * 1e-14) << t;
    EXPECT_LT(ref::maxDiff(ref::fromCore(aa.axis), u), 1e-15 / t) << t;
  }
  for (double d : {1e-5, 1e-9, 1e-12}) {
    const double t = ref::kPi - d;
    const AxisAngle aa = axisAngleByAtan2(ref::toCore(ref::matrixAxisAngle(u, t)));
    EXPECT_NEAR(aa.angle, t, 1e-15) << d;
    // The axis from the symmetric part: every digit, and the sign still read from sin θ u.
    EXPECT_LT(ref::maxDiff(ref::fromCore(aa.axis), u), 1e-15) << d;
  }
}

TEST(AxisAngleByAtan2, TheIdentityAndTheExactHalfTurn) {
  const AxisAngle id = axisAngleByAtan2(Mat3(1.0));
  EXPECT_EQ(id.angle, 0.0);
  EXPECT_EQ(ref::fromCore(id.axis), (ref::V3{1, 0, 0}));
  // The half turn about (1, 2, 2)/3 typed in exactly: 2uuᵀ − I (no sin θ rounding in it).
  const ref::V3 u = {1.0 / 3, 2.0 / 3, 2.0 / 3};
  ref::M3 half = outerMinusIdentity(u);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) half[i][j] += u[i] * u[j];
  const AxisAngle aa = axisAngleByAtan2(ref::toCore(half));
  EXPECT_NEAR(aa.angle, ref::kPi, 1e-15);
  EXPECT_LT(std::min(ref::maxDiff(ref::fromCore(aa.axis), u), ref::maxDiff(ref::fromCore(-aa.axis), u)),
            1e-15);
}

TEST(AxisAngleByTrace, IsRightAwayFromZeroAndAHalfTurn) {
  ref::Random rng(78);
  for (int n = 0; n < 2000; ++n) {
    const ref::V3 u = rng.unitVector();
    const double t = rng.uniform(0.1, ref::kPi - 0.1);
    const AxisAngleByTrace aa = axisAngleByTrace(ref::toCore(ref::matrixAxisAngle(u, t)));
    EXPECT_TRUE(aa.axisDefined);
    EXPECT_NEAR(aa.angle, t, 1e-13) << n;
    EXPECT_LT(ref::maxDiff(ref::fromCore(aa.axis), u), 1e-13) << n;
  }
}

TEST(AxisAngleByTrace, LosesDigitsNearZeroWhereAtan2KeepsThem) {
  const ref::V3 u = {2.0 / 7, 3.0 / 7, 6.0 / 7};
  // θ = 1e-6: cos θ = 1 − 5e-13 holds θ² with an absolute error ~1e-16, so acos gives θ to only
  // ~1e-16/θ = 1e-10 — the sixteen digits of atan2 come down to about six.
  double worstTrace = 0, worstAtan2 = 0;
  for (int k = 0; k < 50; ++k) {
    const double t = 1e-6 * (1 + 0.01 * k);
    const ref::M3 R = ref::matrixAxisAngle(u, t);
    worstTrace = std::max(worstTrace, std::abs(axisAngleByTrace(ref::toCore(R)).angle - t) / t);
    worstAtan2 = std::max(worstAtan2, std::abs(axisAngleByAtan2(ref::toCore(R)).angle - t) / t);
  }
  EXPECT_GT(worstTrace, 1e-7);
  EXPECT_LT(worstAtan2, 1e-14);
  // θ = 1e-8: θ²/2 = 5e-17 is below the spacing of doubles near 1, so the trace reads exactly 3: the
  // recipe sees the identity, θ = 0, and cannot read an axis at all.
  const AxisAngleByTrace tiny = axisAngleByTrace(ref::toCore(ref::matrixAxisAngle(u, 1e-8)));
  EXPECT_EQ(tiny.angle, 0.0);
  EXPECT_FALSE(tiny.axisDefined);
  EXPECT_EQ(ref::fromCore(tiny.axis), (ref::V3{0, 0, 0}));
  EXPECT_NEAR(axisAngleByAtan2(ref::toCore(ref::matrixAxisAngle(u, 1e-8))).angle, 1e-8, 1e-22);
}

TEST(AxisAngleByTrace, LosesTheAxisLengthNearAHalfTurn) {
  const ref::V3 u = {2.0 / 7, 3.0 / 7, 6.0 / 7};
  // θ = π − 1e-6: sin θ = 1e-6 comes from √(1 − cos²θ), where cos θ = −1 + 5e-13 holds it to about
  // four digits; u = w / sin θ, with w = sin θ u precise, inherits that error in its length.
  double worstLength = 0, worstAngle = 0;
  for (int k = 0; k < 50; ++k) {
    const double t = ref::kPi - 1e-6 * (1 + 0.01 * k);
    const AxisAngleByTrace aa = axisAngleByTrace(ref::toCore(ref::matrixAxisAngle(u, t)));
    ASSERT_TRUE(aa.axisDefined);
    worstLength = std::max(worstLength, std::abs(glm::length(aa.axis) - 1));
    worstAngle = std::max(worstAngle, std::abs(aa.angle - t));
  }
  EXPECT_GT(worstLength, 1e-6);
  EXPECT_GT(worstAngle, 1e-12);
  // θ = π − 1e-9: cos θ rounds to −1, the recipe reads θ = π and no axis, where atan2 reads both.
  const ref::M3 R = ref::matrixAxisAngle(u, ref::kPi - 1e-9);
  const AxisAngleByTrace naive = axisAngleByTrace(ref::toCore(R));
  EXPECT_FALSE(naive.axisDefined);
  EXPECT_EQ(naive.angle, std::acos(-1.0));
  const AxisAngle robust = axisAngleByAtan2(ref::toCore(R));
  EXPECT_NEAR(robust.angle, ref::kPi - 1e-9, 1e-15);
  EXPECT_LT(ref::maxDiff(ref::fromCore(robust.axis), u), 1e-15);
}

TEST(AxisAngleByTrace, TheIdentityAndTheExactHalfTurnHaveNoAxisByThisRecipe) {
  const AxisAngleByTrace id = axisAngleByTrace(Mat3(1.0));
  EXPECT_EQ(id.angle, 0.0);
  EXPECT_FALSE(id.axisDefined);
  const AxisAngleByTrace half = axisAngleByTrace(ref::toCore(ref::Rx(ref::kPi)));
  EXPECT_EQ(half.angle, std::acos(-1.0));
  EXPECT_FALSE(half.axisDefined);
}

TEST(RodriguesErrors, BadInputGetsAMessage) {
  EXPECT_THROW(rodriguesParts(Vec3(0, 0, 0), 1, Vec3(1, 0, 0)), InvalidInput);
  EXPECT_THROW(rodriguesParts(Vec3(1, 0, 0), std::nan(""), Vec3(1, 0, 0)), InvalidInput);
  EXPECT_THROW(rodriguesParts(Vec3(1, 0, 0), 1, Vec3(1, std::nan(""), 0)), InvalidInput);
  EXPECT_THROW(rodriguesTerms(Vec3(0, 0, 0), 1), InvalidInput);
  const Mat3 notRotation = 2.0 * Mat3(1.0);
  EXPECT_THROW(axisAngleByTrace(notRotation), InvalidInput);
  EXPECT_THROW(axisAngleByAtan2(notRotation), InvalidInput);
  const Mat3 reflection = Mat3(Vec3(-1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1));
  EXPECT_THROW(axisAngleByAtan2(reflection), InvalidInput);
}
