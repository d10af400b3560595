// Lesson 5's core (rot/quaternion_readings.hpp, rot/operation_costs.hpp, rot/batch_matrix.hpp): the
// slides' wrong formulas kept as written and the right ones, the product's parts, the kernels'
// operation counts, the float drift and the matrix batches, each against reference.hpp.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "reference.hpp"
#include "rot/batch.hpp"
#include "rot/batch_matrix.hpp"
#include "rot/generic_kernels.hpp"
#include "rot/rot.hpp"

namespace {

using ref::kPi;

ref::Q4 normalized(ref::Q4 q) {
  const double n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  for (double& c : q) c /= n;
  return q;
}
ref::Q4 withPositiveW(ref::Q4 q) {
  if (q[0] < 0)
    for (double& c : q) c = -c;
  return q;
}
double trace(const ref::M3& m) { return m[0][0] + m[1][1] + m[2][2]; }
// The angle of the rotation between two unit quaternions, written from the product a* b.
double angleBetween(const ref::Q4& a, const ref::Q4& b) {
  const ref::Q4 d = ref::qmul(ref::qconj(a), b);
  return 2 * std::atan2(std::sqrt(d[1] * d[1] + d[2] * d[2] + d[3] * d[3]), std::abs(d[0]));
}

TEST(QuatFromMatrixBySlide, GivesTheErratumsNumberForTheNotesExample) {
  // NOTES.md: q = (0.8, 0.2, 0.5, 0.265), normalised, reads w = 0.692 by the slide, 0.8 rightly.
  const ref::Q4 q = normalized({0.8, 0.2, 0.5, 0.265});
  const ref::M3 m = ref::matrixOfQuat(q);
  const rot::Quat slide = rot::quatFromMatrixBySlide(ref::toCore(m));
  EXPECT_NEAR(slide.w, 0.6917, 5e-4);
  EXPECT_NEAR(q[0], 0.8, 1e-3);
  // x, y, z: the antisymmetric part divided by 4 w_slide, so too large by w/w_slide.
  EXPECT_NEAR(slide.x, q[1] * q[0] / slide.w, 1e-14);
  EXPECT_NEAR(slide.y, q[2] * q[0] / slide.w, 1e-14);
  EXPECT_NEAR(slide.z, q[3] * q[0] / slide.w, 1e-14);
}

TEST(QuatFromMatrixBySlide, IsRightOnlyWhereTheSquaresEqualTheDiagonal) {
  // Right for the identity (every mᵢᵢ = 1); wrong by more than 1e-3 for most rotations.
  EXPECT_NEAR(rot::quatFromMatrixBySlide(rot::Mat3(1.0)).w, 1.0, 1e-15);
  ref::Random rng(501);
  int wrong = 0;
  for (int i = 0; i < 200; ++i) {
    const ref::Q4 q = withPositiveW(rng.quaternion());
    if (q[0] < 0.2) continue;  // the division by 4w is the next test's subject
    const rot::Quat s = rot::quatFromMatrixBySlide(ref::toCore(ref::matrixOfQuat(q)));
    // Independently: w² should be (1 + tr)/4; the slide's is (1 + Σ mᵢᵢ²)/4.
    const ref::M3 m = ref::matrixOfQuat(q);
    const double want = std::sqrt((1 + m[0][0] * m[0][0] + m[1][1] * m[1][1] + m[2][2] * m[2][2]) / 4);
    EXPECT_NEAR(s.w, want, 1e-14);
    if (std::abs(s.w - q[0]) > 1e-3) ++wrong;
  }
  EXPECT_GT(wrong, 100);
}

TEST(QuatFromMatrixByTrace, IsRightAwayFromTheHalfTurnAndLosesDigitsNearIt) {
  ref::Random rng(502);
  for (int i = 0; i < 300; ++i) {
    const ref::Q4 q = withPositiveW(rng.quaternion());
    if (q[0] < 0.3) continue;
    const rot::Quat t = rot::quatFromMatrixByTrace(ref::toCore(ref::matrixOfQuat(q)));
    EXPECT_LT(ref::diffUpToSign(ref::fromCore(t), q), 1e-14);
  }
  // 1e-6 rad short of a half turn about a skew axis: w ≈ 5e-7, the antisymmetric part is tiny and
  // its rounding is divided by 4w. Shepperd keeps every digit.
  const double s = 1 / std::sqrt(3.0);
  const ref::Q4 q = ref::qaxis({s, -s, s}, kPi - 1e-6);
  const rot::Mat3 m = ref::toCore(ref::matrixOfQuat(q));
  const double traceError =
      ref::diffUpToSign(ref::fromCore(rot::quatNormalize(rot::quatFromMatrixByTrace(m))), q);
  const double shepperdError = ref::diffUpToSign(ref::fromCore(rot::quatFromMatrix(m)), q);
  EXPECT_GT(traceError, 1e-12);
  EXPECT_LT(shepperdError, 1e-15);
  EXPECT_GT(traceError, 1000 * std::max(shepperdError, 1e-17));
}

TEST(QuatFromMatrixByTrace, RefusesTraceMinusOneWithAMessage) {
  const rot::Mat3 halfTurnX = ref::toCore(ref::M3{{{1, 0, 0}, {0, -1, 0}, {0, 0, -1}}});
  EXPECT_EQ(trace(ref::fromCore(halfTurnX)), -1);
  try {
    rot::quatFromMatrixByTrace(halfTurnX);
    FAIL() << "no error";
  } catch (const rot::InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("trace −1"), std::string::npos) << e.what();
  }
  EXPECT_THROW(rot::quatFromMatrixByTrace(rot::Mat3(2.0)), rot::InvalidInput);
  EXPECT_THROW(rot::quatFromMatrixBySlide(rot::Mat3(2.0)), rot::InvalidInput);
}

TEST(QuatFromMatrixBranch, NamesTheLargestComponent) {
  for (const auto& f : ref::propertyRotations(200)) {
    const ref::Q4& q = f.q;
    int largest = 0;
    for (int k = 1; k < 4; ++k)
      if (q[k] * q[k] > q[largest] * q[largest]) largest = k;
    // Only where the largest is clear (a tie may go either way by rounding).
    std::vector<double> squares = {q[0] * q[0], q[1] * q[1], q[2] * q[2], q[3] * q[3]};
    std::sort(squares.begin(), squares.end());
    if (squares[3] - squares[2] < 1e-9) continue;
    EXPECT_EQ(rot::quatFromMatrixBranch(ref::toCore(ref::matrixOfQuat(q))), std::string(1, "wxyz"[largest]))
        << f.name;
  }
  EXPECT_EQ(rot::quatFromMatrixBranch(rot::Mat3(1.0)), "w");
  EXPECT_EQ(rot::quatFromMatrixBranch(ref::toCore(ref::Ry(kPi))), "y");
}

TEST(AngleFromQuatBySlide, IsTheAngleForWPositiveAndItsComplementForWNegative) {
  const rot::Quat q270 = ref::toCore(ref::qaxis({0, 0, 1}, 1.5 * kPi));
  EXPECT_NEAR(rot::angleFromQuatBySlide(q270), kPi / 2, 1e-12);
  ref::Random rng(503);
  for (int i = 0; i < 300; ++i) {
    const ref::V3 u = rng.unitVector();
    const double theta = rng.uniform(0.01, 2 * kPi - 0.01);
    const double slide = rot::angleFromQuatBySlide(ref::toCore(ref::qaxis(u, theta)));
    EXPECT_NEAR(slide, theta <= kPi ? theta : 2 * kPi - theta, 1e-7) << theta;
  }
  EXPECT_THROW(rot::angleFromQuatBySlide(rot::quat(2, 0, 0, 0)), rot::InvalidInput);
}

TEST(QuatProductParts, AddUpToTheProductAndOnlyTheCrossPartChangesSignWithTheOrder) {
  ref::Random rng(504);
  for (int i = 0; i < 200; ++i) {
    ref::Q4 a = rng.quaternion(), b = rng.quaternion();
    for (double& c : a) c *= 1.7;  // any quaternions, not only unit ones
    const rot::QuatProductParts ab = rot::quatProductParts(ref::toCore(a), ref::toCore(b));
    const rot::QuatProductParts ba = rot::quatProductParts(ref::toCore(b), ref::toCore(a));
    const ref::Q4 want = ref::qmul(a, b), wantBa = ref::qmul(b, a);
    EXPECT_NEAR(ab.scalar, want[0], 1e-15);
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(ab.sym[k] + ab.cross[k], want[k + 1], 1e-15);
      EXPECT_NEAR(ab.sym[k] - ab.cross[k], wantBa[k + 1], 1e-15);
      EXPECT_DOUBLE_EQ(ab.sym[k], ba.sym[k]);
      EXPECT_DOUBLE_EQ(ab.cross[k], -ba.cross[k]);
    }
    EXPECT_DOUBLE_EQ(ab.scalar, ba.scalar);
  }
  // i j = k: the cross part is all of it.
  const rot::QuatProductParts ij = rot::quatProductParts(rot::quat(0, 1, 0, 0), rot::quat(0, 0, 1, 0));
  EXPECT_EQ(ij.scalar, 0);
  EXPECT_EQ(ref::fromCore(ij.sym), (ref::V3{0, 0, 0}));
  EXPECT_EQ(ref::fromCore(ij.cross), (ref::V3{0, 0, 1}));
}

TEST(QuatCommutatorAngle, IsZeroForOneAxisAndTheAngleBetweenBothOrdersOtherwise) {
  const ref::Q4 a = ref::qaxis({0, 0, 1}, 0.7), b = ref::qaxis({0, 0, 1}, -2.1);
  EXPECT_NEAR(rot::quatCommutatorAngle(ref::toCore(a), ref::toCore(b)), 0, 1e-15);
  ref::Random rng(505);
  for (int i = 0; i < 200; ++i) {
    const ref::Q4 x = rng.quaternion(), y = rng.quaternion();
    const double want = angleBetween(ref::qmul(x, y), ref::qmul(y, x));
    EXPECT_NEAR(rot::quatCommutatorAngle(ref::toCore(x), ref::toCore(y)), want, 1e-12);
  }
  // 90° about x and 90° about y: x then y and y then x differ by a rotation of 2·acos(3/4)…
  // written here from the products: xy = [½, ½, ½, ½], yx = [½, ½, ½, −½], their dot is ½, so
  // the angle between them is 2 acos(½) = 120°.
  const double h = std::sqrt(0.5);
  EXPECT_NEAR(rot::quatCommutatorAngle(rot::quat(h, h, 0, 0), rot::quat(h, 0, h, 0)), 2 * kPi / 3, 1e-15);
  EXPECT_THROW(rot::quatCommutatorAngle(rot::quat(1, 1, 0, 0), rot::quat(1, 0, 0, 0)), rot::InvalidInput);
}

TEST(OperationCounts, AreTheCountsOfTheCorrectedTable) {
  // Counted by hand from the formulas (NOTES.md, "Avantages"), against the instrumented count.
  struct Want {
    const char *operation, *form, *batch;
    int multiplications, additions;
  };
  const Want want[] = {{"compose", "matrix", "matMul", 27, 18},
                       {"compose", "quaternion", "quatMultiply", 16, 12},
                       {"rotate", "matrix", "matApply", 9, 6},
                       {"rotate", "cross-form", "quatRotate", 15, 15},
                       {"rotate", "hamilton-products", "", 32, 24}};
  const auto rows = rot::operationCounts();
  for (size_t i = 0; i < rows.size(); ++i) {
    EXPECT_STREQ(rows[i].operation, want[i].operation);
    EXPECT_STREQ(rows[i].form, want[i].form);
    EXPECT_STREQ(rows[i].batch, want[i].batch);
    EXPECT_EQ(rows[i].count.multiplications, want[i].multiplications) << rows[i].form;
    EXPECT_EQ(rows[i].count.additions, want[i].additions) << rows[i].form;
  }
}

TEST(GenericKernels, ComputeWhatTheReferenceComputes) {
  ref::Random rng(506);
  for (int i = 0; i < 200; ++i) {
    const ref::Q4 q = rng.quaternion(), r = rng.quaternion();
    const ref::V3 p = {rng.uniform(-3, 3), rng.uniform(-3, 3), rng.uniform(-3, 3)};
    double prod[4], byCross[3], byProducts[3], m[9], m2[9], mm[9], mv[3];
    rot::generic::hamiltonProduct(q.data(), r.data(), prod);
    rot::generic::rotateByCrossForm(q.data(), p.data(), byCross);
    rot::generic::rotateByHamiltonProducts(q.data(), p.data(), byProducts);
    const ref::M3 a = ref::matrixOfQuat(q), b = ref::matrixOfQuat(r);
    for (int k = 0; k < 9; ++k) m[k] = a[k / 3][k % 3] * 1.5, m2[k] = b[k / 3][k % 3];
    rot::generic::matMultiply(m, m2, mm);
    rot::generic::matApply(m, p.data(), mv);
    const ref::Q4 wantProd = ref::qmul(q, r);
    const ref::V3 wantRot = ref::qrotate(q, p);
    const ref::M3 wantMm = ref::mul(a, b);
    const ref::V3 wantMv = ref::apply(a, p);
    for (int k = 0; k < 4; ++k) EXPECT_NEAR(prod[k], wantProd[k], 1e-15);
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(byCross[k], wantRot[k], 1e-14);
      EXPECT_NEAR(byProducts[k], wantRot[k], 1e-14);
      EXPECT_NEAR(mv[k], 1.5 * wantMv[k], 1e-14);
    }
    for (int k = 0; k < 9; ++k) EXPECT_NEAR(mm[k], 1.5 * wantMm[k / 3][k % 3], 1e-14);
  }
}

TEST(GenericKernels, AreTheOnesTheBatchesRun) {
  ref::Random rng(507);
  const int n = 50;
  std::vector<double> q(4 * n), r(4 * n), p(3 * n), m(9 * n), m2(9 * n);
  for (int i = 0; i < n; ++i) {
    const ref::Q4 a = rng.quaternion(), b = rng.quaternion();
    std::copy(a.begin(), a.end(), q.begin() + 4 * i);
    std::copy(b.begin(), b.end(), r.begin() + 4 * i);
    for (int k = 0; k < 3; ++k) p[3 * i + k] = rng.uniform(-2, 2);
    for (int k = 0; k < 9; ++k) m[9 * i + k] = rng.uniform(-1, 1), m2[9 * i + k] = rng.uniform(-1, 1);
  }
  std::vector<double> prod(4 * n), rotated(3 * n), mm(9 * n), mv(3 * n);
  rot::batch::quatMultiply(q.data(), r.data(), prod.data(), n);
  rot::batch::quatRotate(q.data(), p.data(), rotated.data(), n);
  rot::batch::matMul(m.data(), m2.data(), mm.data(), n);
  rot::batch::matApply(m.data(), p.data(), mv.data(), n);
  for (int i = 0; i < n; ++i) {
    double a[4], b[3], c[9], d[3];
    rot::generic::hamiltonProduct(&q[4 * i], &r[4 * i], a);
    rot::generic::rotateByCrossForm(&q[4 * i], &p[3 * i], b);
    rot::generic::matMultiply(&m[9 * i], &m2[9 * i], c);
    rot::generic::matApply(&m[9 * i], &p[3 * i], d);
    for (int k = 0; k < 4; ++k) EXPECT_EQ(prod[4 * i + k], a[k]);
    for (int k = 0; k < 3; ++k) {
      EXPECT_EQ(rotated[3 * i + k], b[k]);
      EXPECT_EQ(mv[3 * i + k], d[k]);
    }
    for (int k = 0; k < 9; ++k) EXPECT_EQ(mm[9 * i + k], c[k]);
  }
  // The single call runs the same kernel as the batch: the same bits.
  const rot::Vec3 one = rot::quatRotate(rot::quat(q[0], q[1], q[2], q[3]), rot::Vec3(p[0], p[1], p[2]));
  EXPECT_EQ(one.x, rotated[0]);
  EXPECT_EQ(one.y, rotated[1]);
  EXPECT_EQ(one.z, rotated[2]);
}

TEST(MatrixBatches, NameTheFirstBadItem) {
  std::vector<double> a(18, 0.5), b(18, 0.5), v(6, 1.0), out(18);
  b[9 + 4] = NAN;
  try {
    rot::batch::matMul(a.data(), b.data(), out.data(), 2);
    FAIL() << "no error";
  } catch (const rot::InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("b, item 1"), std::string::npos) << e.what();
  }
  v[2] = INFINITY;
  try {
    rot::batch::matApply(a.data(), v.data(), out.data(), 2);
    FAIL() << "no error";
  } catch (const rot::InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("v, item 0"), std::string::npos) << e.what();
  }
  EXPECT_THROW(rot::batch::matApply(a.data(), v.data(), out.data(), -1), rot::InvalidInput);
}

TEST(CompositionDriftFloat, DriftsVisiblyInFloatUnlessRenormalised) {
  const rot::Quat step = ref::toCore(ref::qaxis({0.48, 0.6, 0.64}, 0.01));
  const rot::FloatDrift free = rot::compositionDriftFloat(step, 20000, 0);
  // Sampled every 200 steps: 100 samples, the last at step 20000.
  ASSERT_EQ(free.steps.size(), 100u);
  ASSERT_EQ(free.quatNormError.size(), 100u);
  ASSERT_EQ(free.matrixDefect.size(), 100u);
  EXPECT_EQ(free.steps.front(), 200);
  EXPECT_EQ(free.steps.back(), 20000);
  // After 20000 float steps, far beyond one float rounding (6e-8).
  EXPECT_GT(std::abs(free.quatNormError.back()), 1e-5);
  EXPECT_GT(free.matrixDefect.back(), 1e-5);
  // The last quaternion and matrix are the float ones, close to the exact rotation by 200 rad.
  const ref::Q4 exact = ref::qaxis({0.48, 0.6, 0.64}, 200.0);
  EXPECT_LT(ref::diffUpToSign(ref::fromCore(rot::quatNormalize(free.quat)), exact), 1e-3);
  EXPECT_LT(ref::maxDiff(ref::fromCore(free.matrix), ref::matrixOfQuat(exact)), 1e-2);
  EXPECT_NEAR(std::sqrt(free.quat.w * free.quat.w + free.quat.x * free.quat.x + free.quat.y * free.quat.y +
                        free.quat.z * free.quat.z) -
                  1,
              free.quatNormError.back(), 1e-12);
  // In double the same composition stays within 1e-10 (the core's own double drift report).
  const rot::DriftReport d = rot::compositionDrift(rot::Vec3(0.48, 0.6, 0.64), 0.01, 20000);
  EXPECT_LT(d.doubleQuatNormError, 1e-10);
  const rot::FloatDrift kept = rot::compositionDriftFloat(step, 20000, 200);
  // Renormalised at every sampled step: float rounding only.
  for (size_t n = 0; n < kept.steps.size(); ++n) {
    EXPECT_LT(std::abs(kept.quatNormError[n]), 3e-7) << kept.steps[n];
    EXPECT_LT(kept.matrixDefect[n], 3e-7) << kept.steps[n];
  }
  // Few steps: every one sampled.
  const rot::FloatDrift few = rot::compositionDriftFloat(step, 7, 0);
  EXPECT_EQ(few.steps, (std::vector<int>{1, 2, 3, 4, 5, 6, 7}));
  EXPECT_LT(std::abs(few.quatNormError.front()), 3e-7);
}

TEST(CompositionDriftFloat, RefusesWhatItCannotCompose) {
  const rot::Quat q = rot::quat(1, 0, 0, 0);
  EXPECT_THROW(rot::compositionDriftFloat(q, 0, 0), rot::InvalidInput);
  EXPECT_THROW(rot::compositionDriftFloat(q, 1000001, 0), rot::InvalidInput);
  EXPECT_THROW(rot::compositionDriftFloat(q, 10, -1), rot::InvalidInput);
  EXPECT_THROW(rot::compositionDriftFloat(rot::quat(2, 0, 0, 0), 10, 0), rot::InvalidInput);
}

}  // namespace
