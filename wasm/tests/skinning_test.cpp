// rot::skinning (LBS and DLB over a mesh) against skinning_reference.hpp, the single-item dualQuatBlend, and
// the geometry the lesson shows: DLB keeps a twisted joint's cross-section, LBS collapses it (the candy
// wrapper).
#include "rot/skinning.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

#include "rot/rot.hpp"
#include "skinning_reference.hpp"

using namespace rot;

namespace {

struct Mesh {
  int n = 0, k = 0;
  std::vector<double> rest, weights;
  std::vector<int32_t> bones;
};

struct Pose {
  std::vector<ref::Bone> bones;
  std::vector<double> matrices, dualQuats;  // 12 and 8 per bone, rot/skinning.hpp's layouts
};

Pose poseOf(const std::vector<ref::Bone>& bones) {
  Pose p{bones, {}, {}};
  for (const ref::Bone& b : bones) {
    const ref::M4 m = ref::homogeneous(b);
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 4; ++c) p.matrices.push_back(m[r][c]);
    const auto dq = ref::dualOf(b);
    for (int c = 0; c < 4; ++c) p.dualQuats.push_back(dq[0][c]);
    for (int c = 0; c < 4; ++c) p.dualQuats.push_back(dq[1][c]);
  }
  return p;
}

Pose randomPose(ref::Random& rng, int count) {
  std::vector<ref::Bone> bones;
  for (int b = 0; b < count; ++b)
    bones.push_back({rng.quaternion(), {rng.uniform(-2, 2), rng.uniform(-2, 2), rng.uniform(-2, 2)}});
  return poseOf(bones);
}

Mesh randomMesh(ref::Random& rng, int n, int k, int boneCount) {
  Mesh m{n, k, {}, {}, {}};
  for (int i = 0; i < n; ++i) {
    for (int c = 0; c < 3; ++c) m.rest.push_back(rng.uniform(-3, 3));
    std::vector<double> w(k);
    double sum = 0;
    for (double& x : w) sum += x = rng.uniform(0.05, 1);
    for (int j = 0; j < k; ++j) {
      m.weights.push_back(w[j] / sum);
      m.bones.push_back(static_cast<int32_t>(rng.uniform() * boneCount) % boneCount);
    }
  }
  return m;
}

ref::V3 at(const std::vector<double>& p, int i) { return {p[3 * i], p[3 * i + 1], p[3 * i + 2]}; }

std::vector<int> indicesOf(const Mesh& m, int i) {
  return {m.bones.begin() + m.k * i, m.bones.begin() + m.k * (i + 1)};
}
std::vector<double> weightsOf(const Mesh& m, int i) {
  return {m.weights.begin() + m.k * i, m.weights.begin() + m.k * (i + 1)};
}

std::vector<double> lbs(const Mesh& m, const Pose& p, bool checked = true) {
  std::vector<double> out(3 * m.n);
  const int count = static_cast<int>(p.bones.size());
  (checked ? skinning::linearBlend : skinning::unchecked::linearBlend)(
      m.rest.data(), m.bones.data(), m.weights.data(), m.k, p.matrices.data(), count, out.data(), m.n);
  return out;
}
std::vector<double> dlb(const Mesh& m, const Pose& p, bool checked = true) {
  std::vector<double> out(3 * m.n);
  const int count = static_cast<int>(p.bones.size());
  (checked ? skinning::dualQuatBlend : skinning::unchecked::dualQuatBlend)(
      m.rest.data(), m.bones.data(), m.weights.data(), m.k, p.dualQuats.data(), count, out.data(), m.n);
  return out;
}

// A ring of radius 1 about the x axis at x = 0, held half by each of two bones (the joint's cross-section).
Mesh jointRing(int n) {
  Mesh m{n, 2, {}, {}, {}};
  for (int i = 0; i < n; ++i) {
    const double a = 2 * ref::kPi * i / n;
    m.rest.insert(m.rest.end(), {0, std::cos(a), std::sin(a)});
    m.bones.insert(m.bones.end(), {0, 1});
    m.weights.insert(m.weights.end(), {0.5, 0.5});
  }
  return m;
}

double radiusAboutX(const std::vector<double>& p, int i) { return std::hypot(p[3 * i + 1], p[3 * i + 2]); }

}  // namespace

TEST(Skinning, LinearBlendIsTheBlendOfHomogeneousMatrices) {
  ref::Random rng(181);
  for (int k = 1; k <= 4; ++k) {
    const Pose pose = randomPose(rng, 5);
    const Mesh mesh = randomMesh(rng, 300, k, 5);
    const std::vector<double> out = lbs(mesh, pose);
    for (int i = 0; i < mesh.n; ++i)
      ASSERT_LT(ref::maxDiff(at(out, i), ref::lbsVertex(pose.bones, indicesOf(mesh, i), weightsOf(mesh, i),
                                                        at(mesh.rest, i))),
                1e-13)
          << "k = " << k << ", vertex " << i;
  }
}

TEST(Skinning, DualQuatBlendIsTheBlendedDualQuaternionsMotion) {
  ref::Random rng(182);
  for (int k = 1; k <= 4; ++k) {
    const Pose pose = randomPose(rng, 6);
    const Mesh mesh = randomMesh(rng, 300, k, 6);
    const std::vector<double> out = dlb(mesh, pose);
    for (int i = 0; i < mesh.n; ++i)
      ASSERT_LT(ref::maxDiff(at(out, i), ref::dlbVertex(pose.bones, indicesOf(mesh, i), weightsOf(mesh, i),
                                                        at(mesh.rest, i))),
                1e-13)
          << "k = " << k << ", vertex " << i;
  }
}

TEST(Skinning, DualQuatBlendAgreesWithTheSingleItemBlendVertexByVertex) {
  ref::Random rng(183);
  const Pose pose = randomPose(rng, 4);
  const Mesh mesh = randomMesh(rng, 200, 4, 4);
  const std::vector<double> out = dlb(mesh, pose);
  for (int i = 0; i < mesh.n; ++i) {
    std::vector<DualQuat> dqs;
    for (int b : indicesOf(mesh, i))
      dqs.push_back(
          dualQuatFromRotationTranslation(ref::toCore(pose.bones[b].q), ref::toCore(pose.bones[b].t)));
    const DualQuat blended = dualQuatBlend(dqs, weightsOf(mesh, i));
    const Vec3 expected = dualQuatTransformPoint(blended, ref::toCore(at(mesh.rest, i)));
    ASSERT_LT(ref::maxDiff(at(out, i), ref::fromCore(expected)), 1e-13) << "vertex " << i;
  }
}

TEST(Skinning, AlignsSignsSoMinusSigmaIsTheSameMotion) {
  // Bone 1 given as −σ: the same motion. Unaligned, the half-and-half blend of σ and −σ would cancel.
  ref::Random rng(184);
  const Pose pose = randomPose(rng, 1);
  Pose both = poseOf({pose.bones[0],
                      {{-pose.bones[0].q[0], -pose.bones[0].q[1], -pose.bones[0].q[2], -pose.bones[0].q[3]},
                       pose.bones[0].t}});
  Mesh mesh = randomMesh(rng, 50, 2, 2);
  for (int i = 0; i < mesh.n; ++i) mesh.bones[2 * i] = 0, mesh.bones[2 * i + 1] = 1;
  const std::vector<double> out = dlb(mesh, both);
  for (int i = 0; i < mesh.n; ++i)
    EXPECT_LT(ref::maxDiff(at(out, i), ref::lbsVertex(pose.bones, {0}, {1}, at(mesh.rest, i))), 1e-13);
}

TEST(Skinning, DualQuatBlendMovesEachVertexRigidly) {
  // Vertices with the same bones and weights move by one rigid motion: their distances are kept.
  ref::Random rng(185);
  const Pose pose = randomPose(rng, 3);
  Mesh mesh = randomMesh(rng, 40, 3, 3);
  for (int i = 1; i < mesh.n; ++i)
    for (int j = 0; j < 3; ++j)
      mesh.bones[3 * i + j] = mesh.bones[j], mesh.weights[3 * i + j] = mesh.weights[j];
  const std::vector<double> out = dlb(mesh, pose);
  for (int i = 1; i < mesh.n; ++i) {
    const ref::V3 a = at(mesh.rest, i), b = at(mesh.rest, i - 1), A = at(out, i), B = at(out, i - 1);
    EXPECT_NEAR(std::hypot(A[0] - B[0], A[1] - B[1], A[2] - B[2]),
                std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]), 1e-12);
  }
}

TEST(Skinning, AHalfTurnTwistCollapsesLinearBlendButNotDualQuatBlend) {
  // Bone 1 twisted by π about the x axis, bone 0 at rest: LBS averages I and R_x(π), which maps every point
  // of the ring to the axis (the candy wrapper); DLB twists the ring by π/2 and keeps its radius.
  const Mesh ring = jointRing(64);
  const Pose pose = poseOf({{{1, 0, 0, 0}, {0, 0, 0}}, {ref::qaxis({1, 0, 0}, ref::kPi), {0, 0, 0}}});
  const std::vector<double> l = lbs(ring, pose), d = dlb(ring, pose);
  for (int i = 0; i < ring.n; ++i) {
    EXPECT_LT(radiusAboutX(l, i), 1e-15) << i;
    EXPECT_NEAR(radiusAboutX(d, i), 1, 1e-14) << i;
    const ref::V3 expected = ref::qrotate(ref::qaxis({1, 0, 0}, ref::kPi / 2), at(ring.rest, i));
    EXPECT_LT(ref::maxDiff(at(d, i), expected), 1e-14) << i;
  }
  // At a quarter turn LBS's radius is cos(π/4) = |(I + R)/2 applied to a unit radius|.
  const Pose quarter = poseOf({{{1, 0, 0, 0}, {0, 0, 0}}, {ref::qaxis({1, 0, 0}, ref::kPi / 2), {0, 0, 0}}});
  const std::vector<double> q = lbs(ring, quarter);
  for (int i = 0; i < ring.n; ++i) EXPECT_NEAR(radiusAboutX(q, i), std::cos(ref::kPi / 4), 1e-14) << i;
}

TEST(Skinning, UncheckedRunsGiveTheCheckedBits) {
  ref::Random rng(186);
  for (int k = 1; k <= 4; ++k) {
    const Pose pose = randomPose(rng, 7);
    const Mesh mesh = randomMesh(rng, 500, k, 7);
    EXPECT_EQ(lbs(mesh, pose, true), lbs(mesh, pose, false)) << k;
    EXPECT_EQ(dlb(mesh, pose, true), dlb(mesh, pose, false)) << k;
  }
}

namespace {
std::string lbsError(const Mesh& m, const Pose& p) {
  try {
    lbs(m, p);
  } catch (const InvalidInput& e) {
    return e.what();
  }
  return "";
}
std::string dlbError(const Mesh& m, const Pose& p) {
  try {
    dlb(m, p);
  } catch (const InvalidInput& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(Skinning, BadInputIsNamed) {
  ref::Random rng(187);
  const Pose pose = randomPose(rng, 3);
  const Mesh good = randomMesh(rng, 20, 2, 3);
  EXPECT_EQ(lbsError(good, pose), "");
  EXPECT_EQ(dlbError(good, pose), "");

  Mesh m = good;
  m.bones[2 * 7 + 1] = 3;  // one past the last bone
  EXPECT_EQ(lbsError(m, pose), "vertex 7: bone index 3 is not a bone (0 to 2)");
  m.bones[2 * 7 + 1] = -1;
  EXPECT_EQ(dlbError(m, pose), "vertex 7: bone index -1 is not a bone (0 to 2)");
  // The first bad vertex is named, not the last.
  m.bones[2 * 12] = 9;
  EXPECT_EQ(lbsError(m, pose), "vertex 7: bone index -1 is not a bone (0 to 2)");

  m = good;
  m.weights[2 * 4] += 0.01;
  EXPECT_NE(lbsError(m, pose).find("vertex 4: its weights must sum to 1"), std::string::npos);
  m = good;
  m.weights[2 * 5] = -m.weights[2 * 5];
  EXPECT_NE(dlbError(m, pose).find("vertex 5: weights must be finite and ≥ 0"), std::string::npos);
  m = good;
  m.rest[3 * 2 + 1] = std::nan("");
  EXPECT_NE(lbsError(m, pose).find("vertex 2: its rest position must hold finite numbers"),
            std::string::npos);

  Pose p = pose;
  p.matrices[12 * 1 + 0] = 2;  // bone 1's R is no rotation
  EXPECT_NE(lbsError(good, p).find("bone 1's matrix: its 3×3 part must be a rotation"), std::string::npos);
  p = pose;
  p.dualQuats[8 * 2] += 0.5;
  EXPECT_NE(dlbError(good, p).find("bone 2's dual quaternion: its real part must be a unit quaternion"),
            std::string::npos);
  p = pose;
  p.dualQuats[8 * 0 + 4] += 1;  // d no longer ⊥ r
  EXPECT_NE(dlbError(good, p).find("bone 0's dual quaternion: r·d must be 0"), std::string::npos);

  std::vector<double> out(3);
  EXPECT_THROW(skinning::linearBlend(good.rest.data(), good.bones.data(), good.weights.data(), 5,
                                     pose.matrices.data(), 3, out.data(), 1),
               InvalidInput);
  EXPECT_THROW(skinning::dualQuatBlend(good.rest.data(), good.bones.data(), good.weights.data(), 2,
                                       pose.dualQuats.data(), 0, out.data(), 1),
               InvalidInput);
}

TEST(Skinning, UncheckedRunsNeverReadPastTheBones) {
  // An index out of range reads bone 0 (the result is meaningless, the run must not crash).
  ref::Random rng(188);
  const Pose pose = randomPose(rng, 2);
  Mesh m = randomMesh(rng, 10, 2, 2);
  for (int32_t& b : m.bones) b = 1 << 30;
  const std::vector<double> out = lbs(m, pose, false);
  const std::vector<double> expected = lbs(
      [&] {
        Mesh z = m;
        for (int32_t& b : z.bones) b = 0;
        return z;
      }(),
      pose);
  EXPECT_EQ(out, expected);
  EXPECT_EQ(dlb(m, pose, false).size(), 30u);
}

TEST(Skinning, WeightsThatCancelAreRefusedByDualQuatBlend) {
  // Signs are aligned to the vertex's first bone, so two later bones at right angles to it (in S³) keep their
  // signs: +σ and −σ of one half turn, half and half, with no weight on the first bone, sum to nothing.
  const Pose pose =
      poseOf({{{1, 0, 0, 0}, {0, 0, 0}}, {{0, 1, 0, 0}, {1, 0, 0}}, {{0, -1, 0, 0}, {1, 0, 0}}});
  Mesh m{1, 3, {0.5, 1, 0}, {0, 0.5, 0.5}, {0, 1, 2}};
  EXPECT_EQ(dlbError(m, pose),
            "vertex 0: its blended dual quaternion has no rotation part (the weights cancel)");
  EXPECT_EQ(lbsError(m, pose),
            "");  // LBS has no normalisation to fail: it gives the average (a point on the axis)
}
