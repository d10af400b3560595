// Lesson 7's two skinning kinds (lbs-vertex, dlb-vertex): a vertex v driven by two bones (q_i, t_i) with the
// weights w and 1 − w, its position by linear blend skinning (LBS: Σ wᵢ (Rᵢ v + tᵢ)) and by dual-quaternion
// linear blending (DLB), and the positions of their mistakes. Bone 2's quaternion has its sign drawn, so that
// q₁·q₂ < 0 in about half the variants and the sign has to be aligned before blending.
#pragma once

#include <cmath>
#include <vector>

#include "rigid_motion_tools.hpp"
#include "rot/dual_quaternion.hpp"

namespace rot::exercise::rigid {

struct Bones {
  Quat q1, q2;
  Vec3 t1, t2, v;
  double w;  // bone 1's weight; bone 2's is 1 − w
};

inline Bones drawBones(Rng& rng) {
  static const std::vector<double> kWeights = {0.25, 0.4, 0.6, 0.75};
  Bones b;
  b.q1 = niceRotation(rng);
  b.q2 = niceRotation(rng);
  if (rng.integer(0, 1)) b.q2 = scaledQuat(b.q2, -1);
  b.t1 = niceTranslation(rng);
  b.t2 = niceTranslation(rng);
  b.v = niceTranslation(rng);
  b.w = rng.pick(kWeights);
  return b;
}

inline Vec3 lbsPosition(const Bones& b, double w1) {
  return w1 * (quatRotate(b.q1, b.v) + b.t1) + (1 - w1) * (quatRotate(b.q2, b.v) + b.t2);
}

/// r v r* + 2 d r* for r + εd as it is (unit or not): what a student computes from a blended σ.
inline Vec3 sandwich(const Quat& r, const Quat& d, const Vec3& v) {
  return vectorPart(quatMultiply(quatMultiply(r, pure(v)), quatConjugate(r))) +
         2.0 * vectorPart(quatMultiply(d, quatConjugate(r)));
}

/// w σ₁ + (1 − w) s σ₂ with s = ±1, then divided by |r| when `normalise`.
inline Vec3 dlbPosition(const Bones& b, double sign, bool normalise) {
  const double w2 = (1 - b.w) * sign;
  Quat r = scaledQuat(b.q1, b.w) + scaledQuat(b.q2, w2);
  Quat d = scaledQuat(dualPart(b.q1, b.t1), b.w) + scaledQuat(dualPart(b.q2, b.t2), w2);
  if (normalise) {
    const double n = quatNorm(r);
    r = scaledQuat(r, 1 / n);
    d = scaledQuat(d, 1 / n);
  }
  return sandwich(r, d, b.v);
}

inline double alignedSign(const Bones& b) {
  return b.q1.w * b.q2.w + b.q1.x * b.q2.x + b.q1.y * b.q2.y + b.q1.z * b.q2.z < 0 ? -1 : 1;
}
inline Vec3 dlbRight(const Bones& b) { return dlbPosition(b, alignedSign(b), true); }

/// Whether the blend is well away from the degenerate cases: |q₁·q₂| ≥ 0.2 (the sign is clear) and the
/// unaligned sum keeps a real part of norm ≥ 0.3.
inline bool blendIsClear(const Bones& b) {
  const double dot = b.q1.w * b.q2.w + b.q1.x * b.q2.x + b.q1.y * b.q2.y + b.q1.z * b.q2.z;
  return std::fabs(dot) >= 0.2 && quatNorm(scaledQuat(b.q1, b.w) + scaledQuat(b.q2, 1 - b.w)) >= 0.3;
}

inline Value bonesValues(const Bones& b) {
  return {{"q1", quaternionValue(b.q1)}, {"t1", vectorValue(b.t1)}, {"q2", quaternionValue(b.q2)},
          {"t2", vectorValue(b.t2)},     {"v", vectorValue(b.v)},   {"w1", numberValue(b.w)},
          {"w2", numberValue(1 - b.w)}};
}
inline Value bonesHidden(const Bones& b) {
  return {{"q1", numbers(b.q1)}, {"q2", numbers(b.q2)}, {"t1", numbers(b.t1)},
          {"t2", numbers(b.t2)}, {"v", numbers(b.v)},   {"w", b.w}};
}
inline Bones hiddenBones(const Value& h) {
  return {hiddenQuat(h, "q1"), hiddenQuat(h, "q2"), hiddenVec(h, "t1"),
          hiddenVec(h, "t2"),  hiddenVec(h, "v"),   h["w"].get<double>()};
}

}  // namespace rot::exercise::rigid
