#include "rot/interpolation.hpp"

#include <cmath>

#include "rot/checks.hpp"
#include "rot/euler.hpp"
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

Quat slerpByPower(const Quat& q0In, const Quat& q1In, double t) {
  requireUnit(q0In, "q0");
  requireUnit(q1In, "q1");
  requireFinite(t, "t");
  // Inputs within 1e-6 of unit are accepted; raised to a large power t their norm error grew by |t|
  // (a fuzz finding, docs/fuzzing.md). So: unit inputs, the power of the unit relative rotation
  // through its pure logarithm (exp of a pure quaternion is unit for every t), a unit result.
  const Quat q0 = quatNormalize(q0In), q1 = quatNormalize(q1In);
  const Quat l = quatLog(quatNormalize(quatMultiply(quatConjugate(q0), q1)));  // [0, (θ/2) u]
  const double half = std::sqrt(l.x * l.x + l.y * l.y + l.z * l.z);
  // exp(t [0, (θ/2) u]) = [cos(tθ/2), sin(tθ/2) u], written out: quatExp would refuse t·θ/2 past 1e100.
  const double a = t * half, f = half > 0 ? std::sin(a) / half : 0;
  const Quat power = half > 0 ? quat(std::cos(a), f * l.x, f * l.y, f * l.z) : quat(1, 0, 0, 0);
  return quatNormalize(quatMultiply(q0, power));
}

Quat slerpNaive(const Quat& q0, const Quat& q1, double t) {
  requireUnit(q0, "q0");
  requireUnit(q1, "q1");
  requireFinite(t, "t");
  const double omega = std::acos(std::fmax(-1.0, std::fmin(1.0, dot(q0, q1))));
  const double s = std::sin(omega);
  if (s == 0)
    throw InvalidInput("sin Ω = 0 (q0·q1 rounds to ±1, q1 = ±q0): the textbook formula is 0/0 here");
  return sum(scaled(q0, std::sin((1 - t) * omega) / s), scaled(q1, std::sin(t * omega) / s));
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

namespace {
void requireSampleCount(int n, const char* what) {
  if (n < 2 || n > 100000)
    throw InvalidInput(std::string(what) + " must be between 2 and 100000, got " + std::to_string(n));
}
double sampleT(int i, int n) { return static_cast<double>(i) / (n - 1); }

// The speed of the rotation path f at t, by a central difference of the geodesic angle (exact for
// SLERP up to rounding; h = 1e-5 keeps both the truncation, O(h²), and the rounding, O(ε/h), near 1e-10).
template <typename F>
double speedAt(const F& f, double t) {
  const double h = 1e-5;
  return geodesicAngle(f(t - h), f(t + h)) / (2 * h);
}
}  // namespace

std::vector<double> angularSpeedAlong(InterpolationMethod method, const Quat& q0, const Quat& q1,
                                      int samples) {
  requireSampleCount(samples, "samples");
  std::vector<double> speeds(samples);
  const auto f = [&](double t) { return interpolate(method, q0, q1, t); };
  for (int n = 0; n < samples; ++n) speeds[n] = speedAt(f, sampleT(n, samples));
  return speeds;
}

// PathMethod extends InterpolationMethod: the first four have the same values.
static_assert(static_cast<int>(PathMethod::SlerpLong) == static_cast<int>(InterpolationMethod::SlerpLong));

PathMethod parsePathMethod(const std::string& name) {
  if (name == "euler") return PathMethod::Euler;
  if (name == "lerp" || name == "nlerp" || name == "slerp" || name == "slerp-long")
    return static_cast<PathMethod>(parseInterpolationMethod(name));
  throw InvalidInput("unknown path method \"" + name + "\": use lerp, nlerp, slerp, slerp-long or euler");
}

InterpolationPath interpolationPath(PathMethod method, const Quat& q0, const Quat& q1, int n,
                                    const EulerConvention& euler) {
  requireSampleCount(n, "n");
  requireUnit(q0, "q0");
  requireUnit(q1, "q1");
  InterpolationPath path;
  path.quats.resize(n);
  path.norms.resize(n);
  path.angularSpeed.resize(n);
  if (method == PathMethod::Euler) {
    const Vec3 a0 = eulerFromQuat(euler.seq, euler.kind, q0).angles;
    const Vec3 a1 = eulerFromQuat(euler.seq, euler.kind, q1).angles;
    // quatFromEuler of the read angles is ±q0: the sign that makes the drawn path start at q0.
    const double sign = dot(quatFromEuler(euler.seq, euler.kind, a0), q0) < 0 ? -1.0 : 1.0;
    const auto f = [&](double t) {
      return scaled(quatFromEuler(euler.seq, euler.kind, (1 - t) * a0 + t * a1), sign);
    };
    for (int i = 0; i < n; ++i) {
      const double t = sampleT(i, n);
      path.quats[i] = f(t);
      path.norms[i] = kernel::norm(path.quats[i]);
      path.angularSpeed[i] = speedAt(f, t);
    }
    return path;
  }
  const auto m = static_cast<InterpolationMethod>(method);
  const std::vector<double> speeds = angularSpeedAlong(m, q0, q1, n);
  for (int i = 0; i < n; ++i) {
    const double t = sampleT(i, n);
    path.quats[i] = method == PathMethod::Lerp ? lerp(q0, q1, t) : interpolate(m, q0, q1, t);
    path.norms[i] = kernel::norm(path.quats[i]);
    path.angularSpeed[i] = speeds[i];
  }
  return path;
}

}  // namespace rot
