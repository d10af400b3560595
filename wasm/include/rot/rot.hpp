// The rotation core, whole: include this to get every representation and conversion.
#pragma once

#include "rot/axis_angle.hpp"
#include "rot/checks.hpp"
#include "rot/conventions.hpp"
#include "rot/damping.hpp"
#include "rot/dual_quaternion.hpp"
#include "rot/euler.hpp"
#include "rot/interpolation.hpp"
#include "rot/keyframes.hpp"
#include "rot/matrix.hpp"
#include "rot/normalization.hpp"
#include "rot/operation_costs.hpp"
#include "rot/quaternion.hpp"
#include "rot/quaternion_readings.hpp"
#include "rot/rotation_space.hpp"
#include "rot/types.hpp"

namespace rot {
/// The core's version, reported by the JS API and recorded in students' submissions.
inline constexpr const char* kCoreVersion = "0.1.0";
}  // namespace rot
