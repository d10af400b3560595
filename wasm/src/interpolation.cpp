#include "rot/interpolation.hpp"

#include <cmath>

#include "rot/checks.hpp"
#include "rot/kernels.hpp"
#include "rot/quaternion.hpp"

namespace rot {

namespace {
using kernel::dot;
using kernel::scaled;
Quat sum(const Quat& a, const Quat& b) { return quat(a.w + b.w, a.x + b.x, a.y + b.y, a.z + b.z); }
Quat nearerTo(const Quat& q0, const Quat& q1) { return dot(q0, q1) < 0 ? scaled(q1, -1) : q1; }
}  // namespace

Quat lerp(const Quat& q0, const Quat& q1, double t) {
  requireFinite(q0, "q0");
  requireFinite(q1, "q1");
  requireFinite(t, "t");
  return sum(scaled(q0, 1 - t), scaled(q1, t));
}

Quat nlerp(const Quat& q0, const Quat& q1, double t) {
  requireUnit(q0, "q0");
  requireUnit(q1, "q1");
  const Quat l = lerp(q0, nearerTo(q0, q1), t);
  return quatNormalize(l);
}

Quat slerp(const Quat& q0, const Quat& q1In, double t, Path path) {
  requireUnit(q0, "q0");
  requireUnit(q1In, "q1");
  requireFinite(t, "t");
  const Quat q1 = path == Path::Short ? nearerTo(q0, q1In) : (dot(q0, q1In) > 0 ? scaled(q1In, -1) : q1In);
  // q1 = −q0 (a full turn the long way from a rotation to itself): every great circle through
  // q0 and −q0 is a geodesic, so no unique path exists.
  const Quat e = sum(q1, q0);
  if (dot(e, e) < 1e-18)
    throw InvalidInput("slerp from q to −q (a full turn the long way) has no unique path");
  return kernel::slerpArc(q0, q1, t);
}

Quat slerpByPower(const Quat& q0, const Quat& q1, double t) {
  requireUnit(q0, "q0");
  requireUnit(q1, "q1");
  return quatMultiply(q0, quatPow(quatMultiply(quatConjugate(q0), q1), t));
}

InterpolationMethod parseInterpolationMethod(const std::string& name) {
  if (name == "lerp") return InterpolationMethod::Lerp;
  if (name == "nlerp") return InterpolationMethod::Nlerp;
  if (name == "slerp") return InterpolationMethod::Slerp;
  if (name == "slerp-long") return InterpolationMethod::SlerpLong;
  throw InvalidInput("unknown interpolation method \"" + name + "\": use lerp, nlerp, slerp or slerp-long");
}

Quat interpolate(InterpolationMethod method, const Quat& q0, const Quat& q1, double t) {
  switch (method) {
    case InterpolationMethod::Lerp:
      requireUnit(q0, "q0");
      requireUnit(q1, "q1");
      return quatNormalize(lerp(q0, q1, t));
    case InterpolationMethod::Nlerp:
      return nlerp(q0, q1, t);
    case InterpolationMethod::Slerp:
      return slerp(q0, q1, t, Path::Short);
    default:
      return slerp(q0, q1, t, Path::Long);
  }
}

std::vector<double> angularSpeedAlong(InterpolationMethod method, const Quat& q0, const Quat& q1,
                                      int samples) {
  if (samples < 2 || samples > 100000)
    throw InvalidInput("samples must be between 2 and 100000, got " + std::to_string(samples));
  const double h = 1e-5;
  std::vector<double> speeds(samples);
  for (int n = 0; n < samples; ++n) {
    const double t = static_cast<double>(n) / (samples - 1);
    const Quat a = interpolate(method, q0, q1, t - h), b = interpolate(method, q0, q1, t + h);
    speeds[n] = geodesicAngle(a, b) / (2 * h);
  }
  return speeds;
}

}  // namespace rot
