// Quaternions a student can compute with by hand (lesson 5's kinds): integer components whose
// norm is an integer too, so q/|q| has exact rational components and every product, inverse or
// matrix of them is a few fractions.
#pragma once

#include "rot/exercise/random.hpp"
#include "rot/types.hpp"

namespace rot::exercise {

/// A quaternion with non-zero integer components and an integer norm: (1, 1, 1, 1) (norm 2),
/// (1, 2, 2, 4) (5), (1, 1, 3, 5) (6), (2, 2, 4, 5) (7), (2, 4, 5, 6) (9), in any order, any signs.
/// Not unit: divide by quatNorm for a rotation.
Quat niceIntegerQuat(Rng& rng);

/// A pure half turn's quaternion [0, u] with u a nice unit direction ((1, 2, 2)/3…): w = 0, the
/// trace of its matrix is −1.
Quat niceHalfTurnQuat(Rng& rng);

}  // namespace rot::exercise
