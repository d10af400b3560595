// The step-by-step Euler maths the widgets draw (partial products, step axes, the gimbal-lock
// family) and the one list of the 12 sequences, each against the reference written from the
// convention (reference.hpp), never against the core itself.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "reference.hpp"

using namespace rot;

namespace {
constexpr double kDeg = ref::kPi / 180;
const EulerKind kKinds[2] = {EulerKind::Intrinsic, EulerKind::Extrinsic};

// The reference's product of the first `steps` whole factors, in the order of the kind.
ref::M3 partialReference(const std::string& seq, bool intrinsic, const ref::V3& a, int steps) {
  ref::M3 m = ref::Rx(0);
  for (int i = 0; i < steps; ++i)
    m = intrinsic ? ref::mul(m, ref::Raxis(seq[i], a[i])) : ref::mul(ref::Raxis(seq[i], a[i]), m);
  return m;
}
}  // namespace

TEST(EulerSequences, TheTwelveAreDefinedOnceProperEulerFirst) {
  std::vector<std::string> names;
  for (const EulerSequence& s : kEulerSequences) names.push_back(s.name());
  for (int n = 0; n < 6; ++n) EXPECT_TRUE(kEulerSequences[n].isProperEuler()) << names[n];
  for (int n = 6; n < 12; ++n) EXPECT_FALSE(kEulerSequences[n].isProperEuler()) << names[n];
  std::vector<std::string> sorted = names;
  std::sort(sorted.begin(), sorted.end());
  EXPECT_EQ(sorted, ref::allSequences());
  for (const std::string& n : ref::allSequences()) EXPECT_EQ(parseEulerSequence(n).name(), n);
}

TEST(EulerSequences, ReversalIsTheOtherReadingOfTheSameMatrix) {
  const ref::V3 a = {0.3, 0.9, -1.4};
  for (const std::string& name : ref::allSequences()) {
    const EulerSequence s = parseEulerSequence(name);
    const std::string backwards(name.rbegin(), name.rend());
    EXPECT_EQ(s.reversed().name(), backwards);
    for (EulerKind kind : kKinds) {
      const EulerReading r = otherReading(s, kind, ref::toCore(a));
      EXPECT_EQ(r.seq.name(), backwards);
      EXPECT_NE(r.kind, kind);
      EXPECT_EQ(ref::fromCore(r.angles), (ref::V3{a[2], a[1], a[0]}));
      EXPECT_LT(
          ref::maxDiff(ref::eulerMatrix(name, kind == EulerKind::Intrinsic, a),
                       ref::eulerMatrix(backwards, r.kind == EulerKind::Intrinsic, ref::fromCore(r.angles))),
          1e-15)
          << name;
    }
  }
}

TEST(EulerPartialProduct, WholeStepsAreThePartialProductsOfTheConvention) {
  const ref::V3 a = {0.4, -1.1, 2.3};
  for (const std::string& name : ref::allSequences()) {
    const EulerSequence s = parseEulerSequence(name);
    for (EulerKind kind : kKinds) {
      const bool intrinsic = kind == EulerKind::Intrinsic;
      for (int k = 0; k <= 3; ++k)
        EXPECT_LT(ref::maxDiff(ref::fromCore(eulerPartialProduct(s, kind, ref::toCore(a), k)),
                               partialReference(name, intrinsic, a, k)),
                  1e-15)
            << name << " step " << k;
      EXPECT_LT(ref::maxDiff(ref::fromCore(eulerPartialProduct(s, kind, ref::toCore(a), 3)),
                             ref::eulerMatrix(name, intrinsic, a)),
                1e-15);
    }
  }
}

TEST(EulerPartialProduct, AFractionTurnsTheCurrentStepPartWayAndProgressIsClamped) {
  const EulerSequence zyz = parseEulerSequence("ZYZ");
  const Vec3 a(1, 0.8, 1);
  // 1.5 steps: all of R_z(1), then half of R_y(0.8); on the left for extrinsic.
  EXPECT_LT(ref::maxDiff(ref::fromCore(eulerPartialProduct(zyz, EulerKind::Intrinsic, a, 1.5)),
                         ref::mul(ref::Rz(1), ref::Ry(0.4))),
            1e-15);
  EXPECT_LT(ref::maxDiff(ref::fromCore(eulerPartialProduct(zyz, EulerKind::Extrinsic, a, 1.5)),
                         ref::mul(ref::Ry(0.4), ref::Rz(1))),
            1e-15);
  EXPECT_LT(
      ref::maxDiff(ref::fromCore(eulerPartialProduct(zyz, EulerKind::Intrinsic, a, 0.25)), ref::Rz(0.25)),
      1e-15);
  EXPECT_EQ(eulerPartialProduct(zyz, EulerKind::Intrinsic, a, -2), Mat3(1.0));
  EXPECT_EQ(eulerPartialProduct(zyz, EulerKind::Extrinsic, a, 7),
            eulerPartialProduct(zyz, EulerKind::Extrinsic, a, 3));
  EXPECT_THROW(eulerPartialProduct(zyz, EulerKind::Intrinsic, a, std::nan("")), InvalidInput);
}

TEST(EulerStepAxis, MovingAxesForIntrinsicFixedAxesForExtrinsic) {
  const ref::V3 a = {90 * kDeg, 30 * kDeg, -50 * kDeg};
  for (const std::string& name : ref::allSequences()) {
    const EulerSequence s = parseEulerSequence(name);
    for (int k = 0; k < 3; ++k) {
      ref::V3 e = {0, 0, 0};
      e[name[k] - 'X'] = 1;
      EXPECT_EQ(ref::fromCore(eulerStepAxis(s, EulerKind::Extrinsic, ref::toCore(a), k)), e);
      // Intrinsic: the k-th axis carried by the first k factors.
      EXPECT_LT(ref::maxDiff(ref::fromCore(eulerStepAxis(s, EulerKind::Intrinsic, ref::toCore(a), k)),
                             ref::apply(partialReference(name, true, a, k), e)),
                1e-15)
          << name << " step " << k;
    }
  }
  // ZYZ with φ = 90°: the second axis y′ is the image of y by R_z(90°), −x.
  const Vec3 yPrime = eulerStepAxis(parseEulerSequence("ZYZ"), EulerKind::Intrinsic, ref::toCore(a), 1);
  EXPECT_LT(ref::maxDiff(ref::fromCore(yPrime), ref::V3{-1, 0, 0}), 1e-15);
  EXPECT_THROW(eulerStepAxis(parseEulerSequence("ZYZ"), EulerKind::Intrinsic, Vec3(0.0), 3), InvalidInput);
}

TEST(EulerLockFamily, EveryMemberRebuildsTheMatrixForEverySequenceAndKind) {
  for (const std::string& name : ref::allSequences()) {
    const EulerSequence s = parseEulerSequence(name);
    const std::vector<double> middles =
        s.isProperEuler() ? std::vector<double>{0, 180} : std::vector<double>{90, -90};
    for (EulerKind kind : kKinds) {
      for (double middle : middles) {
        const ref::V3 a = {30 * kDeg, middle * kDeg, 40 * kDeg};
        const ref::M3 M = ref::eulerMatrix(name, kind == EulerKind::Intrinsic, a);
        const EulerAngles read = eulerFromMatrix(s, kind, ref::toCore(M));
        ASSERT_TRUE(read.gimbalLock) << name;
        for (double free : {-2.0, 0.4, 3.0}) {
          const LockFamilyMember m = eulerLockFamilyMember(s, kind, ref::toCore(M), read.angles, free);
          EXPECT_LT(m.error, 1e-12) << name << " middle " << middle << " free " << free;
          EXPECT_LT(
              ref::maxDiff(ref::eulerMatrix(name, kind == EulerKind::Intrinsic, ref::fromCore(m.angles)), M),
              1e-12)
              << name << " middle " << middle << " free " << free;
          EXPECT_NEAR(m.angles[kind == EulerKind::Intrinsic ? 2 : 0], free, 1e-15);
        }
      }
    }
  }
}

TEST(EulerLockFamily, SumAtZyzZeroDifferenceAtZyzPi) {
  const EulerSequence zyz = parseEulerSequence("ZYZ");
  const ref::M3 at0 = ref::eulerMatrix("ZYZ", true, {30 * kDeg, 0, 40 * kDeg});
  const LockFamilyMember m =
      eulerLockFamilyMember(zyz, EulerKind::Intrinsic, ref::toCore(at0),
                            eulerFromMatrix(zyz, EulerKind::Intrinsic, ref::toCore(at0)).angles, 25 * kDeg);
  EXPECT_EQ(m.relation, LockRelation::Sum);
  EXPECT_LT(ref::maxDiff(ref::fromCore(m.angles), ref::V3{45 * kDeg, 0, 25 * kDeg}), 1e-12);
  const ref::M3 atPi = ref::eulerMatrix("ZYZ", true, {30 * kDeg, ref::kPi, 40 * kDeg});
  const LockFamilyMember d =
      eulerLockFamilyMember(zyz, EulerKind::Intrinsic, ref::toCore(atPi),
                            eulerFromMatrix(zyz, EulerKind::Intrinsic, ref::toCore(atPi)).angles, 1);
  EXPECT_EQ(d.relation, LockRelation::Difference);
  // Tait–Bryan ZYX: +90° keeps φ − ψ, −90° keeps φ + ψ (R_y(±90°) takes x to ∓z).
  const EulerSequence zyx = parseEulerSequence("ZYX");
  for (const auto& [middle, relation] :
       {std::pair{90.0, LockRelation::Difference}, {-90.0, LockRelation::Sum}}) {
    const ref::M3 M = ref::eulerMatrix("ZYX", true, {30 * kDeg, middle * kDeg, 40 * kDeg});
    const Vec3 lock = eulerFromMatrix(zyx, EulerKind::Intrinsic, ref::toCore(M)).angles;
    EXPECT_EQ(eulerLockFamilyMember(zyx, EulerKind::Intrinsic, ref::toCore(M), lock, 0.5).relation, relation)
        << middle;
  }
  EXPECT_THROW(eulerLockFamilyMember(zyz, EulerKind::Intrinsic, Mat3(2.0), Vec3(0.0), 0), InvalidInput);
}
