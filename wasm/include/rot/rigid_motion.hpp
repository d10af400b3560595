// Rigid motions p ↦ R p + t (lesson 7, "rigid-motions"): the 4×4 homogeneous matrix, composition, rotation
// about a point, and what goes wrong when rigid motions are averaged entry by entry (linear blend skinning).
#pragma once

#include <array>
#include <vector>

#include "rot/types.hpp"

namespace rot {

/// A 4×4 homogeneous matrix, row-major (m[4 row + col]); a rigid motion's last row is 0 0 0 1.
using Array16 = std::array<double, 16>;

/// "Rotate by q, then translate by t": p ↦ R(q) p + t.
struct RigidMotion {
  Quat q;
  Vec3 t;
};

/// [R t; 0 0 0 1] of the motion (q unit).
Array16 rigidMotionMatrix(const Quat& q, const Vec3& t);
/// The motion of a 4×4 matrix; refuses one whose last row is not 0 0 0 1 or whose 3×3 block is not a
/// rotation.
RigidMotion rigidMotionFromMatrix(const Array16& m);
/// a ∘ b: b first, then a (as the matrix product A B): q = qa qb, t = Ra tb + ta.
RigidMotion rigidMotionCompose(const RigidMotion& a, const RigidMotion& b);
/// The rotation by q about the point c as a rigid motion: t = c − R c (c stays where it is).
RigidMotion rotationAboutPoint(const Quat& q, const Vec3& c);

/// Σ wᵢ [Rᵢ tᵢ] entry by entry (linear blend skinning's matrix), and how far it is from a rigid motion.
struct LinearBlendRigid {
  Array16 matrix;             ///< the blended 3×4 block with the last row 0 0 0 1
  double determinant;         ///< det of its 3×3 block: 1 for a rotation, less when the blend shrinks
  double orthogonalityError;  ///< ‖MᵀM − I‖ (Frobenius) of the 3×3 block
};
/// Weights are taken as given (LBS weights usually sum to 1); one per motion, at least one motion.
LinearBlendRigid linearBlendRigid(const std::vector<RigidMotion>& motions,
                                  const std::vector<double>& weights);

}  // namespace rot
