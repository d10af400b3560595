// The orientation SLERP reaches at a given t from the identity towards q1, an orientation given by its
// quaternion and its ZYX (intrinsic) Euler angles: [cos(tθ/2), sin(tθ/2) u] with q1' = ±q1 = [cos(θ/2),
// sin(θ/2) u] on the identity's side (w ≥ 0). q1 has w < 0 in about half the variants. Mistakes: the three
// Euler angles scaled by t (interpolating Euler angles), the long way towards q1 as given when w < 0, the
// chord point (1 − t)·1 + t q1' left unnormalised, and Ω = acos w taken for the rotation angle ([cos(tΩ/2),
// sin(tΩ/2) u]).
#include <cmath>

#include "../kinds.hpp"
#include "../slerp_pair.hpp"

namespace rot::exercise {
namespace {
const EulerSequence& zyx() {
  static const EulerSequence s = parseEulerSequence("ZYX");
  return s;
}

struct Setting {
  Vec3 deg;  // the ZYX angles of q1, degrees
  Quat q1;   // as shown (its sign drawn)
  double t;
};

Quat towards(const Quat& q1near, double fraction) {
  const double s = std::sqrt(q1near.x * q1near.x + q1near.y * q1near.y + q1near.z * q1near.z);
  const double half = std::atan2(s, q1near.w);  // θ/2 of the path taken (beyond 90° for the long way)
  const double f = std::sin(fraction * half) / s;
  return quat(std::cos(fraction * half), f * q1near.x, f * q1near.y, f * q1near.z);
}

std::vector<std::pair<std::string, Quat>> candidates(const Setting& c) {
  const Quat near = c.q1.w < 0 ? -c.q1 : c.q1;
  const Quat right = towards(near, c.t);
  const Quat chord = quat(1 - c.t, 0, 0, 0) + near * c.t;
  // Ω = acos w (of q1', in [0°, 90°]) read as the rotation angle: half of the real one, so half of the path.
  std::vector<std::pair<std::string, Quat>> all = {
      {"", right},
      {"euler-interpolation", quatFromEuler(zyx(), EulerKind::Intrinsic, c.t * c.deg * kDeg)},
      {"lerp-unnormalized", chord},
      {"omega-as-angle", towards(near, c.t / 2)}};
  if (c.q1.w < 0) all.push_back({"long-way", towards(c.q1, c.t)});
  return all;
}

class SlerpAtT : public Kind {
 public:
  std::string name() const override { return "slerp-at-t"; }
  std::vector<std::string> misconceptions() const override {
    return {"euler-interpolation", "lerp-unnormalized", "omega-as-angle", "long-way"};
  }
  Value defaults() const override { return {{"tolerance", 0.01}}; }
  Variant generate(const Value&, Rng& rng) const override {
    static const std::vector<double> kTimes = {0.25, 0.5, 0.75};
    const Setting s = generateDistinct<Setting>(
        [&] {
          Setting c;
          // Two or three angles that are multiples of 30°, the middle one away from ±90° (no gimbal lock).
          // One draw per statement: the order of a call's arguments is unspecified (random.hpp).
          const int a = rng.integer(-5, 6);
          const int b = rng.integer(-2, 2);
          const int g = rng.integer(-5, 6);
          c.deg = Vec3(30 * a, 30 * b, 30 * g);
          c.q1 = quatFromEuler(zyx(), EulerKind::Intrinsic, c.deg * kDeg);
          if (rng.integer(0, 1)) c.q1 = -c.q1;
          c.t = rng.pick(kTimes);
          return c;
        },
        [&](const Setting& c) {
          // A turn of 60° to 165°, not about one principal axis (the Euler mistake would be right), every
          // candidate apart.
          const double theta = 2 * std::acos(std::fmin(1.0, std::fabs(c.q1.w))) / kDeg;
          const int zeros = (c.deg.x == 0) + (c.deg.y == 0) + (c.deg.z == 0);
          std::vector<Quat> all;
          for (const auto& k : candidates(c)) all.push_back(k.second);
          return theta >= 60 && theta <= 165 && zeros <= 1 && std::fabs(c.q1.w) > 0.05 &&
                 pairwiseApart(all, quatDiffUpToSign, 0.05);
        });
    return {{{"q1", quaternionValue(s.q1)},
             {"angles1", eulerValue(zyx(), EulerKind::Intrinsic, s.deg)},
             {"t", numberValue(s.t)}},
            {{"type", "quaternion"}, {"fields", 4}},
            fieldsOf(candidates(s)[0].second),
            {{"deg", {s.deg.x, s.deg.y, s.deg.z}}, {"q1", {s.q1.w, s.q1.x, s.q1.y, s.q1.z}}, {"t", s.t}}};
  }
  Judgement judge(const Value& params, const Variant& v, const Answer& a) const override {
    const Value& h = v.hidden;
    const Setting s{Vec3(h["deg"][0].get<double>(), h["deg"][1].get<double>(), h["deg"][2].get<double>()),
                    quat(h["q1"][0].get<double>(), h["q1"][1].get<double>(), h["q1"][2].get<double>(),
                         h["q1"][3].get<double>()),
                    h["t"].get<double>()};
    const auto all = candidates(s);
    const Quat A = answerQuat(a);
    return judgeAgainst<Quat>(all[0].second, {all.begin() + 1, all.end()}, [&](const Quat& c) {
      return quatDiffUpToSign(A, c) <= numberParam(params, "tolerance");
    });
  }
};
}  // namespace
std::unique_ptr<Kind> makeSlerpAtT() { return std::make_unique<SlerpAtT>(); }
}  // namespace rot::exercise
