// Input checks shared by every function of the core: each throws rot::InvalidInput with a message
// naming the argument and what is wrong with it.
#pragma once

#include <cmath>
#include <string>

#include "rot/types.hpp"

namespace rot {

/// Throws unless x is finite. `what` names the argument in the message.
void requireFinite(double x, const char* what);
void requireFinite(const Vec3& v, const char* what);
void requireFinite(const Quat& q, const char* what);
void requireFinite(const Mat3& m, const char* what);

/// Throws unless v is finite and not (numerically) zero; returns v / |v|.
Vec3 requireDirection(const Vec3& v, const char* what);

/// Throws unless q is finite and |q| is within kUnitTolerance of 1.
void requireUnit(const Quat& q, const char* what);

/// Throws unless q is finite and non-zero.
void requireNonZero(const Quat& q, const char* what);

/// Formats a number for messages (six significant digits, "NaN", "Infinity").
std::string formatNumber(double x);

}  // namespace rot
