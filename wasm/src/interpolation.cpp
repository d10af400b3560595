#include "rot/interpolation.hpp"

#include <cmath>

#include "rot/checks.hpp"
#include "rot/quaternion.hpp"

namespace rot {

namespace {
double dot4(const Quat& a, const Quat& b) { return a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z; }
Quat scaled(const Quat& q, double s) { return quat(s * q.w, s * q.x, s * q.y, s * q.z); }
Quat sum(const Quat& a, const Quat& b) { return quat(a.w + b.w, a.x + b.x, a.y + b.y, a.z + b.z); }
Quat nearerTo(const Quat& q0, const Quat& q1) { return dot4(q0, q1) < 0 ? scaled(q1, -1) : q1; }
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
  const Quat q1 = path == Path::Short ? nearerTo(q0, q1In) : (dot4(q0, q1In) > 0 ? scaled(q1In, -1) : q1In);
  const double d = dot4(q0, q1);
  // Ω is half the rotation angle between them; atan2 keeps it precise at both ends.
  const Quat diff = sum(q1, scaled(q0, -d));
  const double omega = std::atan2(std::sqrt(dot4(diff, diff)), d);
  const double s = std::sin(omega);
  if (s < 1e-9) {
    // q1 = ±q0. Same point: any t gives q0 (lerp is exact to rounding). Antipodal (long way of a
    // zero rotation): every great circle through q0 and −q0 is a geodesic; no unique path exists.
    if (d > 0) return quatNormalize(lerp(q0, q1, t));
    throw InvalidInput("slerp from q to −q (a full turn the long way) has no unique path");
  }
  return quatNormalize(sum(scaled(q0, std::sin((1 - t) * omega) / s), scaled(q1, std::sin(t * omega) / s)));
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
