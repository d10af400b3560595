#include "rot/keyframes.hpp"

#include <cmath>

#include "rot/checks.hpp"
#include "rot/kernels.hpp"
#include "rot/quaternion.hpp"

namespace rot {

namespace {
using kernel::dot;
using kernel::scaled;

void requireKeys(const std::vector<Quat>& keys, const char* what) {
  if (keys.size() < 2 || keys.size() > 64)
    throw InvalidInput(std::string(what) + " must hold 2 to 64 quaternions, got " +
                       std::to_string(keys.size()));
  for (size_t i = 0; i < keys.size(); ++i)
    requireUnit(keys[i], (std::string(what) + "[" + std::to_string(i) + "]").c_str());
}

void requireUnitInterval(double t) {
  requireFinite(t, "t");
  if (t < 0 || t > 1) throw InvalidInput("t must be in [0, 1], got " + formatNumber(t));
}

Quat unit(const Quat& q) { return scaled(q, 1 / kernel::norm(q)); }

// log of a unit quaternion: the pure quaternion [0, (θ/2) u]; atan2 keeps it precise near 0 and π.
Quat logUnit(const Quat& q) {
  const double s = std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z);
  const double f = s < 1e-300 ? 1.0 : std::atan2(s, q.w) / s;  // half-angle / sin: 1 as s → 0 (w > 0)
  return quat(0, f * q.x, f * q.y, f * q.z);
}
// exp of a pure quaternion [0, v]: [cos |v|, sin |v| v/|v|], with sin |v|/|v| → 1 at 0.
Quat expPure(const Quat& v) {
  const double a = std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z);
  const double f = a < 1e-8 ? 1 - a * a / 6 : std::sin(a) / a;
  return quat(std::cos(a), f * v.x, f * v.y, f * v.z);
}

// The segment of t and its local parameter h: segment i of K − 1, h = (K − 1) t − i, the last segment
// for t = 1. `fromLeft` picks the segment that ends at t when t is an inner key.
void segmentOf(size_t keyCount, double t, bool fromLeft, size_t& i, double& h) {
  const double u = t * static_cast<double>(keyCount - 1);
  double fl = std::floor(u);
  if (fromLeft && fl == u && fl > 0) fl -= 1;
  i = static_cast<size_t>(std::fmin(fl, static_cast<double>(keyCount - 2)));
  h = u - static_cast<double>(i);
}

// The curve on segment i at any real h (the segment's formula extends past [0, 1], which the
// central differences at its ends use).
Quat onSegment(KeyframeMethod method, const std::vector<Quat>& q, const std::vector<Quat>& s, size_t i,
               double h) {
  const Quat arc = kernel::slerpArc(q[i], q[i + 1], h);
  if (method == KeyframeMethod::PiecewiseSlerp) return arc;
  return kernel::slerpArc(arc, kernel::slerpArc(s[i], s[i + 1], h), 2 * h * (1 - h));
}

// ω (fixed frame) on segment i at h, per unit of t: the rotation vector of q(h + δ) q(h − δ)* over
// 2δ, times dh/dt = K − 1.
Vec3 omegaOnSegment(KeyframeMethod method, const std::vector<Quat>& q, const std::vector<Quat>& s, size_t i,
                    double h) {
  const double delta = 1e-5;
  Quat r = quatMultiply(onSegment(method, q, s, i, h + delta),
                        quatConjugate(onSegment(method, q, s, i, h - delta)));
  if (r.w < 0) r = scaled(r, -1);
  const Quat l = logUnit(r);                                      // [0, θ/2 u]
  const double perT = static_cast<double>(q.size() - 1) / delta;  // 2/(2δ) · (K − 1)
  return Vec3(l.x, l.y, l.z) * perT;
}
}  // namespace

std::vector<Quat> alignKeySigns(const std::vector<Quat>& keys) {
  requireKeys(keys, "keys");
  std::vector<Quat> out(keys.size());
  out[0] = unit(keys[0]);
  for (size_t i = 1; i < keys.size(); ++i) {
    const Quat k = unit(keys[i]);
    out[i] = dot(out[i - 1], k) < 0 ? scaled(k, -1) : k;
  }
  return out;
}

std::vector<Quat> squadControlPoints(const std::vector<Quat>& keysIn) {
  const std::vector<Quat> q = alignKeySigns(keysIn);
  std::vector<Quat> s(q);
  for (size_t i = 1; i + 1 < q.size(); ++i) {
    const Quat inv = quatConjugate(q[i]);
    const Quat next = logUnit(unit(quatMultiply(inv, q[i + 1])));
    const Quat prev = logUnit(unit(quatMultiply(inv, q[i - 1])));
    const Quat tangent = quat(0, -(next.x + prev.x) / 4, -(next.y + prev.y) / 4, -(next.z + prev.z) / 4);
    s[i] = unit(quatMultiply(q[i], expPure(tangent)));
  }
  return s;
}

Quat squad(const std::vector<Quat>& keysIn, const std::vector<Quat>& controls, double t) {
  const std::vector<Quat> q = alignKeySigns(keysIn);
  requireKeys(controls, "controls");
  if (controls.size() != q.size())
    throw InvalidInput("controls must hold one quaternion per key (" + std::to_string(q.size()) + "), got " +
                       std::to_string(controls.size()));
  requireUnitInterval(t);
  std::vector<Quat> s(controls.size());
  for (size_t i = 0; i < s.size(); ++i) s[i] = unit(controls[i]);
  size_t i;
  double h;
  segmentOf(q.size(), t, false, i, h);
  return onSegment(KeyframeMethod::Squad, q, s, i, h);
}

Quat piecewiseSlerp(const std::vector<Quat>& keysIn, double t) {
  const std::vector<Quat> q = alignKeySigns(keysIn);
  requireUnitInterval(t);
  size_t i;
  double h;
  segmentOf(q.size(), t, false, i, h);
  return onSegment(KeyframeMethod::PiecewiseSlerp, q, q, i, h);
}

KeyframeMethod parseKeyframeMethod(const std::string& name) {
  if (name == "piecewise-slerp") return KeyframeMethod::PiecewiseSlerp;
  if (name == "squad") return KeyframeMethod::Squad;
  throw InvalidInput("unknown keyframe method \"" + name + "\": use piecewise-slerp or squad");
}

KeyframePath keyframePath(KeyframeMethod method, const std::vector<Quat>& keysIn, int n) {
  if (n < 2 || n > 100000) throw InvalidInput("n must be between 2 and 100000, got " + std::to_string(n));
  const std::vector<Quat> q = alignKeySigns(keysIn);
  const std::vector<Quat> s = method == KeyframeMethod::Squad ? squadControlPoints(q) : q;
  KeyframePath path;
  path.quats.resize(n);
  path.angularVelocity.resize(n);
  path.angularSpeed.resize(n);
  for (int k = 0; k < n; ++k) {
    size_t i;
    double h;
    segmentOf(q.size(), static_cast<double>(k) / (n - 1), false, i, h);
    path.quats[k] = onSegment(method, q, s, i, h);
    path.angularVelocity[k] = omegaOnSegment(method, q, s, i, h);
    path.angularSpeed[k] = glm::length(path.angularVelocity[k]);
  }
  return path;
}

Vec3 keyframeAngularVelocity(KeyframeMethod method, const std::vector<Quat>& keysIn, double t,
                             bool fromLeft) {
  const std::vector<Quat> q = alignKeySigns(keysIn);
  requireUnitInterval(t);
  const std::vector<Quat> s = method == KeyframeMethod::Squad ? squadControlPoints(q) : q;
  size_t i;
  double h;
  segmentOf(q.size(), t, fromLeft, i, h);
  return omegaOnSegment(method, q, s, i, h);
}

}  // namespace rot
