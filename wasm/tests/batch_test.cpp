// The batch kernels (rot/batch.hpp): the checked and unchecked loops give the single calls' bits,
// a bad item is named as before the checks were fused into the loops, and the one-atan2 SLERP kernel
// against an independent reference built from the axis–angle form (no acos, so exact at tiny angles).
#include "rot/batch.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "reference.hpp"
#include "rot/kernels.hpp"
#include "rot/rot.hpp"

using namespace rot;

namespace {

std::string messageOf(void (*f)()) {
  try {
    f();
  } catch (const InvalidInput& e) {
    return e.what();
  }
  return "(no error)";
}

struct Data {
  int n;
  std::vector<double> qa, qb, m, angles, v, t;
};

Data seeded(int n) {
  ref::Random rng(77);
  Data d{n, {}, {}, {}, {}, {}, {}};
  for (int i = 0; i < n; ++i) {
    const ref::Q4 a = rng.quaternion(), b = rng.quaternion();
    d.qa.insert(d.qa.end(), a.begin(), a.end());
    d.qb.insert(d.qb.end(), b.begin(), b.end());
    const ref::M3 r = ref::matrixOfQuat(a);
    for (const auto& row : r) d.m.insert(d.m.end(), row.begin(), row.end());
    for (int k = 0; k < 3; ++k) d.angles.push_back(rng.uniform(-3, 3)), d.v.push_back(rng.uniform(-2, 2));
    d.t.push_back(rng.uniform(-0.5, 1.5));
  }
  return d;
}

Quat quatAt(const std::vector<double>& p, int i) {
  return quat(p[4 * i], p[4 * i + 1], p[4 * i + 2], p[4 * i + 3]);
}

// Bitwise: the same floating-point operations in the same order give the same doubles.
void expectSameBits(const std::vector<double>& a, const std::vector<double>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) ASSERT_EQ(std::memcmp(&a[i], &b[i], sizeof(double)), 0) << "at " << i;
}

// The reference SLERP path: q0 followed by the fraction t of the turn by `angle` about unit `axis`
// (q1 = q0 · qaxis(axis, angle)), computed with the reference's own quaternion product.
ref::Q4 along(const ref::Q4& q0, const ref::V3& axis, double angle, double t) {
  return ref::qmul(q0, ref::qaxis(axis, t * angle));
}

}  // namespace

TEST(Batch, CheckedAndUncheckedGiveTheSingleCallsBits) {
  const Data d = seeded(300);
  const int n = d.n;
  std::vector<double> c4(4 * n), u4(4 * n), s4(4 * n), c9(9 * n), u9(9 * n), s9(9 * n), c3(3 * n), u3(3 * n),
      s3(3 * n);
  auto put4 = [](std::vector<double>& o, int i, const Quat& q) {
    o[4 * i] = q.w, o[4 * i + 1] = q.x, o[4 * i + 2] = q.y, o[4 * i + 3] = q.z;
  };
  auto put9 = [](std::vector<double>& o, int i, const Mat3& m) {
    const Array9 a = toRowMajor(m);
    std::copy(a.begin(), a.end(), o.begin() + 9 * i);
  };

  batch::quatMultiply(d.qa.data(), d.qb.data(), c4.data(), n);
  batch::unchecked::quatMultiply(d.qa.data(), d.qb.data(), u4.data(), n);
  for (int i = 0; i < n; ++i) put4(s4, i, quatMultiply(quatAt(d.qa, i), quatAt(d.qb, i)));
  expectSameBits(c4, s4);
  expectSameBits(u4, s4);

  batch::matrixFromQuat(d.qa.data(), c9.data(), n);
  batch::unchecked::matrixFromQuat(d.qa.data(), u9.data(), n);
  for (int i = 0; i < n; ++i) put9(s9, i, matrixFromQuat(quatAt(d.qa, i)));
  expectSameBits(c9, s9);
  expectSameBits(u9, s9);

  batch::quatFromMatrix(d.m.data(), c4.data(), n);
  batch::unchecked::quatFromMatrix(d.m.data(), u4.data(), n);
  for (int i = 0; i < n; ++i) {
    Array9 a;
    std::copy(d.m.begin() + 9 * i, d.m.begin() + 9 * i + 9, a.begin());
    put4(s4, i, quatFromMatrix(fromRowMajor(a)));
  }
  expectSameBits(c4, s4);
  expectSameBits(u4, s4);

  for (const bool intrinsic : {true, false}) {
    const char* kind = intrinsic ? "intrinsic" : "extrinsic";
    batch::matrixFromEuler("ZYZ", kind, d.angles.data(), c9.data(), n);
    batch::unchecked::matrixFromEuler("ZYZ", kind, d.angles.data(), u9.data(), n);
    for (int i = 0; i < n; ++i)
      put9(s9, i,
           matrixFromEuler(parseEulerSequence("ZYZ"), intrinsic ? EulerKind::Intrinsic : EulerKind::Extrinsic,
                           Vec3(d.angles[3 * i], d.angles[3 * i + 1], d.angles[3 * i + 2])));
    expectSameBits(c9, s9);
    expectSameBits(u9, s9);
  }

  batch::slerp(d.qa.data(), d.qb.data(), d.t.data(), c4.data(), n);
  batch::unchecked::slerp(d.qa.data(), d.qb.data(), d.t.data(), u4.data(), n);
  for (int i = 0; i < n; ++i) put4(s4, i, slerp(quatAt(d.qa, i), quatAt(d.qb, i), d.t[i], Path::Short));
  expectSameBits(c4, s4);
  expectSameBits(u4, s4);

  batch::quatRotate(d.qa.data(), d.v.data(), c3.data(), n);
  batch::unchecked::quatRotate(d.qa.data(), d.v.data(), u3.data(), n);
  for (int i = 0; i < n; ++i) {
    const Vec3 r = quatRotate(quatAt(d.qa, i), Vec3(d.v[3 * i], d.v[3 * i + 1], d.v[3 * i + 2]));
    s3[3 * i] = r.x, s3[3 * i + 1] = r.y, s3[3 * i + 2] = r.z;
  }
  expectSameBits(c3, s3);
  expectSameBits(u3, s3);
}

TEST(Batch, TheFirstBadItemIsNamedWhateverComesAfterIt) {
  EXPECT_EQ(messageOf([] {
              std::vector<double> a = {1, 0, 0, 0, 1, 0, 0, 0}, b = {1, 0, 0, 0, 1, 0, 0, 0}, out(8);
              b[5] = std::numeric_limits<double>::infinity();
              a[6] = std::nan("");
              batch::quatMultiply(a.data(), b.data(), out.data(), 2);
            }),
            "a, item 1: must hold finite numbers, got NaN");
  EXPECT_EQ(messageOf([] {
              std::vector<double> q = {1, 0, 0, 0, 0, 2, 0, 0, 0, 0, 0, 0}, v(9), out(9);
              v[8] = std::nan("");
              batch::quatRotate(q.data(), v.data(), out.data(), 3);
            }),
            "q, item 1: must be a unit quaternion (its norm is 2)");
  EXPECT_EQ(messageOf([] {
              // Item 0 is a reflection, item 1 holds an infinity: finiteness is reported first.
              std::vector<double> m = {-1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 0, 0, 0, 1, 0, 0, 0, 1}, out(8);
              m[13] = std::numeric_limits<double>::infinity();
              batch::quatFromMatrix(m.data(), out.data(), 2);
            }),
            "m, item 1: must hold finite numbers, got Infinity");
  EXPECT_EQ(messageOf([] {
              std::vector<double> q0 = {1, 0, 0, 0}, q1 = {0, 1, 0, 0}, t = {std::nan("")}, out(4);
              batch::slerp(q0.data(), q1.data(), t.data(), out.data(), 1);
            }),
            "t, item 0: must hold finite numbers, got NaN");
  EXPECT_EQ(messageOf([] {
              std::vector<double> a = {0, 0, std::nan("")}, out(9);
              batch::matrixFromEuler("XYZ", "extrinsic", a.data(), out.data(), 1);
            }),
            "angles, item 0: must hold finite numbers, got NaN");
}

TEST(Batch, TheUnitToleranceIsTheSingleCallsToTheEdge) {
  // Norms just inside and just outside 1 ± 1e-6: the fused test hands edge cases to the exact one.
  for (const double sign : {1.0, -1.0}) {
    for (const double f : {0.999, 0.999999, 1.000001, 1.001}) {
      const double norm = 1 + sign * kUnitTolerance * f;
      std::vector<double> q = {norm, 0, 0, 0}, out(9);
      bool single = true, batched = true;
      try {
        matrixFromQuat(quat(norm, 0, 0, 0));
      } catch (const InvalidInput&) {
        single = false;
      }
      try {
        batch::matrixFromQuat(q.data(), out.data(), 1);
      } catch (const InvalidInput&) {
        batched = false;
      }
      EXPECT_EQ(single, batched) << "norm " << norm;
      EXPECT_EQ(batched, f < 1) << "norm " << norm;
    }
  }
}

TEST(Batch, TheRotationToleranceIsTheSingleCallsToTheEdge) {
  // diag(1, 1, 1 + δ): ‖mᵀm − I‖ = |(1 + δ)² − 1|, at the tolerance for δ = √(1 + 1e-6) − 1.
  const double edge = std::sqrt(1 + kUnitTolerance) - 1;
  int rejected = 0;
  for (const double f : {0.999, 0.9999999, 1.0, 1.0000001, 1.001}) {
    std::vector<double> m = {1, 0, 0, 0, 1, 0, 0, 0, 1 + edge * f}, out(4);
    Array9 a;
    std::copy(m.begin(), m.end(), a.begin());
    bool single = true, batched = true;
    try {
      quatFromMatrix(fromRowMajor(a));
    } catch (const InvalidInput&) {
      single = false;
    }
    try {
      batch::quatFromMatrix(m.data(), out.data(), 1);
    } catch (const InvalidInput&) {
      batched = false;
    }
    EXPECT_EQ(single, batched) << "f " << f;
    rejected += !batched;
  }
  EXPECT_GE(rejected, 2);
  EXPECT_LE(rejected, 3);
}

TEST(Batch, UncheckedRunsOnGarbageWithoutThrowing) {
  const double nan = std::nan(""), inf = std::numeric_limits<double>::infinity();
  std::vector<double> q = {nan, inf, 0, 0, 0, 0, 0, 0},
                      m = {inf, nan, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0}, t = {inf, nan},
                      v = {nan, 1, 2, 3, 4, inf}, out(18);
  EXPECT_NO_THROW(batch::unchecked::quatMultiply(q.data(), q.data(), out.data(), 2));
  EXPECT_NO_THROW(batch::unchecked::matrixFromQuat(q.data(), out.data(), 2));
  EXPECT_NO_THROW(batch::unchecked::quatFromMatrix(m.data(), out.data(), 2));
  EXPECT_NO_THROW(batch::unchecked::slerp(q.data(), q.data(), t.data(), out.data(), 2));
  EXPECT_NO_THROW(batch::unchecked::quatRotate(q.data(), v.data(), out.data(), 2));
  EXPECT_NO_THROW(batch::unchecked::matrixFromEuler("ZYX", "intrinsic", v.data(), out.data(), 2));
  EXPECT_EQ(messageOf([] { batch::unchecked::quatMultiply(nullptr, nullptr, nullptr, -1); }),
            "the number of items must not be negative");
}

TEST(SlerpKernel, ExactAtTinyAnglesAgainstTheAxisAngleForm) {
  ref::Random rng(2026);
  for (const double angle : {0.0, 1e-300, 1e-15, 1e-12, 1e-9, 1.9e-8, 2e-8, 2.1e-8, 1e-7, 1e-5, 1e-3}) {
    for (int k = 0; k < 50; ++k) {
      const ref::Q4 q0 = rng.quaternion();
      const ref::V3 u = rng.unitVector();
      const ref::Q4 q1 = along(q0, u, angle, 1);
      for (const double t : {0.0, 0.25, 0.5, 1.0, -0.5, 1.5}) {
        const ref::Q4 want = along(q0, u, angle, t);
        EXPECT_LT(
            ref::diffUpToSign(ref::fromCore(slerp(ref::toCore(q0), ref::toCore(q1), t, Path::Short)), want),
            1e-15)
            << "angle " << angle << ", t " << t;
      }
    }
  }
}

TEST(SlerpKernel, NearTheHalfTurnWhereTheShortPathFlips) {
  ref::Random rng(11);
  for (const double angle : {kPi - 1e-6, kPi - 1e-9, kPi + 1e-9, kPi + 1e-6}) {
    for (int k = 0; k < 50; ++k) {
      const ref::Q4 q0 = rng.quaternion();
      const ref::V3 u = rng.unitVector();
      const ref::Q4 q1 = along(q0, u, angle, 1);
      // The short path turns by the angle brought into (−π, π].
      const double shortAngle = angle > kPi ? angle - 2 * kPi : angle;
      for (const double t : {0.0, 0.3, 0.5, 1.0}) {
        const ref::Q4 want = along(q0, u, shortAngle, t);
        EXPECT_LT(
            ref::diffUpToSign(ref::fromCore(slerp(ref::toCore(q0), ref::toCore(q1), t, Path::Short)), want),
            1e-14)
            << "angle " << angle << ", t " << t;
      }
    }
  }
}

TEST(SlerpKernel, TheLongWayNearTheAntipode) {
  // Long way from q0 to a nearby q1: the arc through −q1 of length 2π − angle, where sin Ω is
  // small and the kernel must not take the short-side fallback. The tangent's direction is only
  // known to about 1e-16 / sin Ω: the tolerance says so.
  ref::Random rng(12);
  // 1e-8: sin Ω ≈ 5e-9, under the short side's fallback threshold, which must not apply here.
  for (const double angle : {1e-3, 1e-5, 1e-7, 1e-8}) {
    for (int k = 0; k < 30; ++k) {
      const ref::Q4 q0 = rng.quaternion();
      const ref::V3 u = rng.unitVector();
      const ref::Q4 q1 = along(q0, u, angle, 1);
      for (const double t : {0.0, 0.25, 0.5, 0.75, 1.0}) {
        const ref::Q4 want = along(q0, u, angle - 2 * kPi, t);
        EXPECT_LT(
            ref::diffUpToSign(ref::fromCore(slerp(ref::toCore(q0), ref::toCore(q1), t, Path::Long)), want),
            1e-15 / std::sin(angle / 2))
            << "angle " << angle << ", t " << t;
      }
    }
  }
}

TEST(SlerpKernel, SeededRandomPairsInTheBatch) {
  ref::Random rng(31);
  const int n = 2000;
  std::vector<double> q0(4 * n), q1(4 * n), t(n), out(4 * n);
  std::vector<ref::Q4> want(n);
  for (int i = 0; i < n; ++i) {
    const ref::Q4 a = rng.quaternion();
    const ref::V3 u = rng.unitVector();
    const double angle = rng.uniform(-kPi, kPi);
    t[i] = rng.uniform(-1, 2);
    const ref::Q4 b = along(a, u, angle, 1);
    // Half of the q1 given as −q1: the same rotation, so the same short path.
    for (int c = 0; c < 4; ++c) q0[4 * i + c] = a[c], q1[4 * i + c] = (i % 2 ? -1 : 1) * b[c];
    want[i] = along(a, u, angle, t[i]);
  }
  batch::slerp(q0.data(), q1.data(), t.data(), out.data(), n);
  for (int i = 0; i < n; ++i) {
    const ref::Q4 got = {out[4 * i], out[4 * i + 1], out[4 * i + 2], out[4 * i + 3]};
    EXPECT_LT(ref::diffUpToSign(got, want[i]), 1e-14) << "item " << i;
  }
}

TEST(SlerpKernel, GivesTheEndsExactly) {
  // Quaternions whose norm is exactly 1 in floating point: t = 0 and t = 1 must give them back
  // bit for bit, the kernel walking from the nearer end.
  const Quat ends[] = {quat(1, 0, 0, 0), quat(0.5, 0.5, 0.5, 0.5), quat(0.5, -0.5, 0.5, 0.5),
                       quat(0, 1, 0, 0), quat(0.5, 0.5, -0.5, 0.5)};
  for (const Quat& a : ends)
    for (const Quat& b : ends) {
      if (kernel::dot(a, b) < 0) continue;
      EXPECT_EQ(ref::fromCore(slerp(a, b, 0, Path::Short)), ref::fromCore(a));
      EXPECT_EQ(ref::fromCore(slerp(a, b, 1, Path::Short)), ref::fromCore(b));
    }
}
