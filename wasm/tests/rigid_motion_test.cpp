// Lesson 7's core: rigid motions and their 4×4 matrices, dual numbers, the dual-quaternion algebra, the
// screw motion and ScLERP, each against an independent computation (4×4 matrix products, Rodrigues'
// vector formula, Hamilton products expanded in reference.hpp, finite differences).
#include "rot/rigid_motion.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "reference.hpp"
#include "rot/dual_number.hpp"
#include "rot/dual_quaternion_algebra.hpp"

using namespace rot;

namespace {

using M4 = std::array<std::array<double, 4>, 4>;

// [R t; 0 0 0 1] from the reference matrix of q.
M4 homogeneous(const ref::Q4& q, const ref::V3& t) {
  const ref::M3 r = ref::matrixOfQuat(q);
  M4 m{};
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) m[i][j] = r[i][j];
    m[i][3] = t[i];
  }
  m[3][3] = 1;
  return m;
}
M4 mul4(const M4& a, const M4& b) {
  M4 r{};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      for (int k = 0; k < 4; ++k) r[i][j] += a[i][k] * b[k][j];
  return r;
}
double maxDiff(const Array16& a, const M4& b) {
  double d = 0;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) d = std::max(d, std::abs(a[4 * i + j] - b[i][j]));
  return d;
}
// p ↦ R p + t with the reference matrix.
ref::V3 move(const ref::Q4& q, const ref::V3& t, const ref::V3& p) {
  ref::V3 r = ref::apply(ref::matrixOfQuat(q), p);
  for (int i = 0; i < 3; ++i) r[i] += t[i];
  return r;
}
ref::V3 randomVector(ref::Random& rng, double size) {
  return {rng.uniform(-size, size), rng.uniform(-size, size), rng.uniform(-size, size)};
}
double diffUpToSign(const DualQuat& a, const DualQuat& b) {
  double plus = 0, minus = 0;
  const ref::Q4 ar = ref::fromCore(a.real), ad = ref::fromCore(a.dual);
  const ref::Q4 br = ref::fromCore(b.real), bd = ref::fromCore(b.dual);
  for (int i = 0; i < 4; ++i) {
    plus = std::max({plus, std::abs(ar[i] - br[i]), std::abs(ad[i] - bd[i])});
    minus = std::max({minus, std::abs(ar[i] + br[i]), std::abs(ad[i] + bd[i])});
  }
  return std::min(plus, minus);
}
Quat scale(const Quat& q, double s) { return quat(s * q.w, s * q.x, s * q.y, s * q.z); }
DualQuat randomDualQuat(ref::Random& rng) {
  return dualQuatFromRotationTranslation(ref::toCore(rng.quaternion()), ref::toCore(randomVector(rng, 3)));
}
template <typename F>
std::string messageOf(F f) {
  try {
    f();
  } catch (const InvalidInput& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST(RigidMotion, MatrixIsRotationAndTranslationWithLastRow0001) {
  ref::Random rng(71);
  for (int n = 0; n < 200; ++n) {
    const ref::Q4 q = rng.quaternion();
    const ref::V3 t = randomVector(rng, 4);
    const Array16 m = rigidMotionMatrix(ref::toCore(q), ref::toCore(t));
    EXPECT_LT(maxDiff(m, homogeneous(q, t)), 1e-14);
    const RigidMotion back = rigidMotionFromMatrix(m);
    EXPECT_LT(ref::diffUpToSign(ref::fromCore(back.q), q), 1e-13);
    EXPECT_LT(ref::maxDiff(ref::fromCore(back.t), t), 1e-15);
  }
}

TEST(RigidMotion, FromMatrixRefusesWhatIsNotRigid) {
  Array16 m = rigidMotionMatrix(quat(1, 0, 0, 0), Vec3(1, 2, 3));
  m[14] = 0.5;  // a projective last row
  EXPECT_NE(messageOf([&] { rigidMotionFromMatrix(m); }).find("last row"), std::string::npos);
  Array16 scaled = rigidMotionMatrix(quat(1, 0, 0, 0), Vec3(1, 2, 3));
  scaled[0] = scaled[5] = scaled[10] = 2;  // a scaling is not a rotation
  EXPECT_NE(messageOf([&] { rigidMotionFromMatrix(scaled); }).find("not a rotation"), std::string::npos);
  Array16 mirror = rigidMotionMatrix(quat(1, 0, 0, 0), Vec3(0, 0, 0));
  mirror[0] = -1;  // det −1
  EXPECT_NE(messageOf([&] { dualQuatFromMatrix(mirror); }).find("not a rotation"), std::string::npos);
  mirror[0] = std::nan("");
  EXPECT_NE(messageOf([&] { rigidMotionFromMatrix(mirror); }).find("non-finite"), std::string::npos);
}

TEST(RigidMotion, ComposeIsTheProductOfThe4x4Matrices) {
  ref::Random rng(72);
  for (int n = 0; n < 300; ++n) {
    const ref::Q4 qa = rng.quaternion(), qb = rng.quaternion();
    const ref::V3 ta = randomVector(rng, 3), tb = randomVector(rng, 3);
    const RigidMotion ab =
        rigidMotionCompose({ref::toCore(qa), ref::toCore(ta)}, {ref::toCore(qb), ref::toCore(tb)});
    EXPECT_LT(maxDiff(rigidMotionMatrix(ab.q, ab.t), mul4(homogeneous(qa, ta), homogeneous(qb, tb))), 1e-13);
  }
}

TEST(RigidMotion, RotationAboutAPointFixesItAndTurnsTheRest) {
  ref::Random rng(73);
  for (int n = 0; n < 200; ++n) {
    const ref::Q4 q = rng.quaternion();
    const ref::V3 c = randomVector(rng, 5), p = randomVector(rng, 5);
    const RigidMotion m = rotationAboutPoint(ref::toCore(q), ref::toCore(c));
    EXPECT_LT(ref::maxDiff(move(ref::fromCore(m.q), ref::fromCore(m.t), c), c), 1e-13);
    // p − c turned by q, put back at c.
    ref::V3 expected = ref::qrotate(q, {p[0] - c[0], p[1] - c[1], p[2] - c[2]});
    for (int i = 0; i < 3; ++i) expected[i] += c[i];
    EXPECT_LT(ref::maxDiff(move(ref::fromCore(m.q), ref::fromCore(m.t), p), expected), 1e-13);
  }
}

TEST(RigidMotion, AveragingTwoRotationMatricesIsNotARotation) {
  // ±60° about z, half and half: the average is diag(cos 60°, cos 60°, 1), det ¼.
  const RigidMotion a{quatFromAxisAngle(Vec3(0, 0, 1), ref::kPi / 3), Vec3(1, 0, 0)};
  const RigidMotion b{quatFromAxisAngle(Vec3(0, 0, 1), -ref::kPi / 3), Vec3(0, 2, 0)};
  const LinearBlendRigid blend = linearBlendRigid({a, b}, {0.5, 0.5});
  const M4 expected{{{0.5, 0, 0, 0.5}, {0, 0.5, 0, 1}, {0, 0, 1, 0}, {0, 0, 0, 1}}};
  EXPECT_LT(maxDiff(blend.matrix, expected), 1e-15);
  EXPECT_NEAR(blend.determinant, 0.25, 1e-15);
  // MᵀM − I = diag(−¾, −¾, 0).
  EXPECT_NEAR(blend.orthogonalityError, std::sqrt(2 * 0.75 * 0.75), 1e-15);
  // One motion with weight 1 is itself, a rotation.
  const LinearBlendRigid one = linearBlendRigid({a}, {1});
  EXPECT_NEAR(one.determinant, 1, 1e-15);
  EXPECT_LT(one.orthogonalityError, 1e-15);
  EXPECT_NE(messageOf([&] {
              linearBlendRigid({a, b}, {1});
            }).find("one weight per motion"),
            std::string::npos);
  EXPECT_NE(messageOf([&] { linearBlendRigid({}, {}); }).find("at least one"), std::string::npos);
}

TEST(DualNumbers, EpsilonSquaredIsZero) {
  const DualNumber e2 = dualNumberProduct({0, 1}, {0, 1});
  EXPECT_EQ(e2.real, 0);
  EXPECT_EQ(e2.dual, 0);
  const DualNumber p = dualNumberProduct({2, 3}, {5, 7});  // 10 + ε(14 + 15)
  EXPECT_EQ(p.real, 10);
  EXPECT_EQ(p.dual, 29);
}

TEST(DualNumbers, AFunctionOfAPlusEpsilonGivesItsDerivative) {
  const double h = 1e-6;
  for (const char* name : {"sin", "cos", "exp", "sqrt", "square", "inverse"}) {
    for (double a : {0.3, 1.7, 2.9}) {
      const double b = 0.8;
      const DualNumber y = dualNumberApply(name, {a, b});
      // f(a) and a central difference for f′(a), from the real parts alone.
      auto f = [&](double x) { return dualNumberApply(name, {x, 0}).real; };
      EXPECT_NEAR((f(a + h) - f(a - h)) / (2 * h) * b, y.dual, 1e-7) << name << " at " << a;
      EXPECT_EQ(dualNumberApply(name, {a, 0}).dual, 0) << name;
    }
  }
  EXPECT_DOUBLE_EQ(dualNumberApply("sin", {0.5, 0}).real, std::sin(0.5));
  EXPECT_DOUBLE_EQ(dualNumberApply("sqrt", {2.25, 0}).real, 1.5);
  EXPECT_DOUBLE_EQ(dualNumberApply("inverse", {4, 0}).real, 0.25);
  // square agrees with the product of x by itself.
  const DualNumber sq = dualNumberApply("square", {1.5, 0.4}), xx = dualNumberProduct({1.5, 0.4}, {1.5, 0.4});
  EXPECT_DOUBLE_EQ(sq.real, xx.real);
  EXPECT_DOUBLE_EQ(sq.dual, xx.dual);
  EXPECT_NE(messageOf([] {
              dualNumberApply("tan", {1, 0});
            }).find("sin, cos, exp, sqrt, square, inverse"),
            std::string::npos);
  EXPECT_NE(messageOf([] { dualNumberApply("inverse", {0, 1}); }).find("no inverse"), std::string::npos);
  EXPECT_NE(messageOf([] { dualNumberApply("sqrt", {-1, 1}); }).find("> 0"), std::string::npos);
}

TEST(DualQuatAlgebra, TheQuaternionConjugateIsTheInverseMotion) {
  ref::Random rng(74);
  for (int n = 0; n < 200; ++n) {
    const DualQuat s = randomDualQuat(rng);
    const DualQuat identity{quat(1, 0, 0, 0), quat(0, 0, 0, 0)};
    EXPECT_LT(diffUpToSign(dualQuatMultiply(s, dualQuatConjugate(s)), identity), 1e-14);
    EXPECT_LT(diffUpToSign(dualQuatMultiply(dualQuatConjugate(s), s), identity), 1e-14);
  }
}

TEST(DualQuatAlgebra, SandwichWithTheCombinedConjugateMovesAPoint) {
  ref::Random rng(75);
  for (int n = 0; n < 200; ++n) {
    const ref::Q4 q = rng.quaternion();
    const ref::V3 t = randomVector(rng, 3), p = randomVector(rng, 3);
    const DualQuat s = dualQuatFromRotationTranslation(ref::toCore(q), ref::toCore(t));
    const DualQuat c = dualQuatConjugateCombined(s);
    // (r + εd)(1 + εp)(r̄ + εē) expanded by hand with ε² = 0: real r r̄, dual r p r̄ + r ē + d r̄.
    const ref::Q4 r = ref::fromCore(s.real), d = ref::fromCore(s.dual);
    const ref::Q4 rb = ref::fromCore(c.real), eb = ref::fromCore(c.dual);
    const ref::Q4 pq = {0, p[0], p[1], p[2]};
    const ref::Q4 a = ref::qmul(ref::qmul(r, pq), rb), b = ref::qmul(r, eb), e = ref::qmul(d, rb);
    const ref::Q4 real = ref::qmul(r, rb);
    EXPECT_NEAR(real[0], 1, 1e-14);
    EXPECT_NEAR(a[0] + b[0] + e[0], 0, 1e-13);
    EXPECT_LT(ref::maxDiff({a[1] + b[1] + e[1], a[2] + b[2] + e[2], a[3] + b[3] + e[3]}, move(q, t, p)),
              1e-13);
  }
}

TEST(DualQuatAlgebra, NormAndNormalize) {
  ref::Random rng(76);
  for (int n = 0; n < 200; ++n) {
    const DualQuat s = randomDualQuat(rng);
    const DualQuatNorm unit = dualQuatNorm(s);
    EXPECT_NEAR(unit.real, 1, 1e-15);
    EXPECT_NEAR(unit.dual, 0, 1e-15);
    // 2.5 σ + ε 0.7 σ = (2.5 + 0.7ε) σ has the norm 2.5 + 0.7ε and normalises back to σ.
    const DualQuat blown{scale(s.real, 2.5), quatAdd(scale(s.dual, 2.5), scale(s.real, 0.7))};
    const DualQuatNorm big = dualQuatNorm(blown);
    EXPECT_NEAR(big.real, 2.5, 1e-14);
    EXPECT_NEAR(big.dual, 0.7, 1e-14);
    EXPECT_LT(diffUpToSign(dualQuatNormalize(blown), s), 1e-14);
    // Any perturbation normalises to |r| = 1, r·d = 0.
    const DualQuat bent{quatAdd(s.real, quat(0.1, -0.2, 0.05, 0.3)),
                        quatAdd(s.dual, quat(0.4, 0.1, -0.3, 0.2))};
    const DualQuatNorm fixed = dualQuatNorm(dualQuatNormalize(bent));
    EXPECT_NEAR(fixed.real, 1, 1e-14);
    EXPECT_NEAR(fixed.dual, 0, 1e-14);
  }
  EXPECT_NE(messageOf([] {
              dualQuatNormalize({quat(0, 0, 0, 0), quat(1, 0, 0, 0)});
            }).find("real part"),
            std::string::npos);
}

TEST(DualQuatAlgebra, MatrixRoundTrip) {
  ref::Random rng(77);
  for (int n = 0; n < 200; ++n) {
    const ref::Q4 q = rng.quaternion();
    const ref::V3 t = randomVector(rng, 3);
    const DualQuat s = dualQuatFromRotationTranslation(ref::toCore(q), ref::toCore(t));
    EXPECT_LT(maxDiff(dualQuatToMatrix(s), homogeneous(q, t)), 1e-14);
    EXPECT_LT(diffUpToSign(dualQuatFromMatrix(dualQuatToMatrix(s)), s), 1e-13);
  }
}

TEST(Screw, ChaslesRotatingAboutTheAxisAndSlidingIsTheMotion) {
  ref::Random rng(78);
  for (int n = 0; n < 300; ++n) {
    const ref::Q4 q = rng.quaternion();
    const ref::V3 t = randomVector(rng, 3), p = randomVector(rng, 3);
    const Screw s = dualQuatScrew(dualQuatFromRotationTranslation(ref::toCore(q), ref::toCore(t)));
    ASSERT_FALSE(s.pureTranslation);
    EXPECT_GE(s.angle, 0);
    EXPECT_LE(s.angle, ref::kPi);
    const ref::V3 l = ref::fromCore(s.direction), c = ref::fromCore(s.point);
    EXPECT_NEAR(glm::length(s.direction), 1, 1e-14);
    EXPECT_NEAR(glm::dot(s.point, s.direction), 0, 1e-10);  // the point nearest the origin
    EXPECT_LT(glm::length(s.moment - glm::cross(s.point, s.direction)), 1e-15);
    EXPECT_NEAR(s.pitch * s.angle, s.slide, 1e-12);
    // Rodrigues about the line through c, then the slide along it.
    ref::V3 expected = ref::rotateRodrigues(l, s.angle, {p[0] - c[0], p[1] - c[1], p[2] - c[2]});
    for (int i = 0; i < 3; ++i) expected[i] += c[i] + s.slide * l[i];
    EXPECT_LT(ref::maxDiff(expected, move(q, t, p)), 1e-9);
  }
}

TEST(Screw, RoundTripAndPureTranslation) {
  ref::Random rng(79);
  for (int n = 0; n < 200; ++n) {
    const DualQuat s = randomDualQuat(rng);
    EXPECT_LT(diffUpToSign(dualQuatFromScrew(dualQuatScrew(s)), s), 1e-12);
  }
  const Screw slide = dualQuatScrew(dualQuatFromRotationTranslation(quat(1, 0, 0, 0), Vec3(0, 3, 4)));
  EXPECT_TRUE(slide.pureTranslation);
  EXPECT_EQ(slide.angle, 0);
  EXPECT_NEAR(slide.slide, 5, 1e-15);
  EXPECT_LT(glm::length(slide.direction - Vec3(0, 0.6, 0.8)), 1e-15);
  EXPECT_TRUE(std::isinf(slide.pitch));
  EXPECT_LT(glm::length(dualQuatTranslation(dualQuatFromScrew(slide)) - Vec3(0, 3, 4)), 1e-15);
  // A half turn about z through (1, 0, 0): the axis is found there.
  const RigidMotion half = rotationAboutPoint(quat(0, 0, 0, 1), Vec3(1, 0, 0));
  const Screw h = dualQuatScrew(dualQuatFromRotationTranslation(half.q, half.t));
  EXPECT_NEAR(h.angle, ref::kPi, 1e-15);
  EXPECT_LT(glm::length(h.point - Vec3(1, 0, 0)), 1e-15);
  EXPECT_NEAR(h.slide, 0, 1e-15);
  // −σ is the same screw.
  const DualQuat s = randomDualQuat(rng);
  const Screw a = dualQuatScrew(s), b = dualQuatScrew(DualQuat{scale(s.real, -1), scale(s.dual, -1)});
  EXPECT_NEAR(a.angle, b.angle, 1e-15);
  EXPECT_LT(glm::length(a.point - b.point), 1e-12);
  EXPECT_NE(messageOf([] {
              dualQuatFromScrew({1, 0, Vec3(0.0), Vec3(0.0), Vec3(0.0), 0, false});
            }).find("direction"),
            std::string::npos);
}

TEST(Sclerp, FollowsTheScrewOfTheRelativeMotionAtConstantRate) {
  ref::Random rng(80);
  for (int n = 0; n < 100; ++n) {
    const DualQuat a = randomDualQuat(rng), b = randomDualQuat(rng);
    EXPECT_LT(diffUpToSign(sclerp(a, b, 0), a), 1e-13);
    EXPECT_LT(diffUpToSign(sclerp(a, b, 1), b), 1e-12);
    // The screw of a⁻¹ b; at t, rotate about it by θt and slide dt, then apply a: the independent point.
    const Screw rel = dualQuatScrew(dualQuatMultiply(dualQuatConjugate(a), b));
    const ref::V3 l = ref::fromCore(rel.direction), c = ref::fromCore(rel.point);
    const ref::V3 p = randomVector(rng, 2);
    for (double t : {0.25, 0.5, 0.8}) {
      ref::V3 x = ref::rotateRodrigues(l, rel.angle * t, {p[0] - c[0], p[1] - c[1], p[2] - c[2]});
      for (int i = 0; i < 3; ++i) x[i] += c[i] + rel.slide * t * l[i];
      const ref::V3 expected = move(ref::fromCore(a.real), ref::fromCore(dualQuatTranslation(a)), x);
      EXPECT_LT(
          ref::maxDiff(ref::fromCore(dualQuatTransformPoint(sclerp(a, b, t), ref::toCore(p))), expected),
          1e-9);
    }
    // Shortest path: −b is the same motion and gives the same path.
    const DualQuat minusB{scale(b.real, -1), scale(b.dual, -1)};
    EXPECT_LT(diffUpToSign(sclerp(a, minusB, 0.4), sclerp(a, b, 0.4)), 1e-12);
  }
}

TEST(RigidInterpolationPath, TheThreeMethods) {
  const DualQuat a =
      dualQuatFromRotationTranslation(quatFromAxisAngle(Vec3(0.2, 0.9, 0.4), 0.3), Vec3(1, -2, 0.5));
  const DualQuat b =
      dualQuatFromRotationTranslation(quatFromAxisAngle(Vec3(-0.5, 0.3, 0.8), 2.1), Vec3(-1, 3, 2));
  const int n = 9;
  const RigidInterpolationPath screw = rigidInterpolationPath(RigidPathMethod::Sclerp, a, b, n);
  const RigidInterpolationPath separate = rigidInterpolationPath(RigidPathMethod::Separate, a, b, n);
  const RigidInterpolationPath dlb = rigidInterpolationPath(parseRigidPathMethod("dlb"), a, b, n);
  ASSERT_EQ(screw.quats.size(), size_t(n));
  for (int k = 0; k < n; ++k) {
    const double t = k / 8.0;
    const DualQuat s = sclerp(a, b, t);
    EXPECT_LT(ref::diffUpToSign(ref::fromCore(screw.quats[k]), ref::fromCore(s.real)), 1e-15);
    EXPECT_LT(glm::length(screw.translations[k] - dualQuatTranslation(s)), 1e-14);
    // Separately: the translation on the straight segment, the rotation on SLERP's arc (the same as
    // ScLERP's).
    const Vec3 lerp = (1 - t) * Vec3(1, -2, 0.5) + t * Vec3(-1, 3, 2);
    EXPECT_LT(glm::length(separate.translations[k] - lerp), 1e-14);
    EXPECT_LT(ref::diffUpToSign(ref::fromCore(separate.quats[k]), ref::fromCore(s.real)), 1e-13);
    EXPECT_NEAR(quatNorm(dlb.quats[k]), 1, 1e-15);
  }
  // The screw path's translation is not the straight segment in the middle; all three agree at the ends.
  EXPECT_GT(glm::length(screw.translations[4] - separate.translations[4]), 0.1);
  for (const RigidInterpolationPath* p : {&screw, &separate, &dlb}) {
    EXPECT_LT(glm::length(p->translations[0] - Vec3(1, -2, 0.5)), 1e-14);
    EXPECT_LT(glm::length(p->translations[n - 1] - Vec3(-1, 3, 2)), 1e-13);
  }
  EXPECT_NE(messageOf([] { parseRigidPathMethod("lerp"); }).find("sclerp, separate or dlb"),
            std::string::npos);
  EXPECT_NE(messageOf([&] { rigidInterpolationPath(RigidPathMethod::Dlb, a, b, 1); }).find("2 to"),
            std::string::npos);
}
