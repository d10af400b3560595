// The distance between two rotations (at least 20°): the angle of R₁ᵀR₂, 2 acos |q₁·q₂| = 2 atan2(|v|, |w|)
// of q₁* q₂, in [0°, 180°], for two rotations given by their Euler triples and their quaternions. The triples
// are near in rotation but far apart as numbers: one crosses the ±180° wrap of an outer angle, or is the
// other triple of (almost) the same rotation, (a + 180°, 180° − b, c + 180°) for Tait–Bryan, (a + 180°, −b, c
// + 180°) for proper Euler. q₂'s sign is drawn, so q₁·q₂ < 0 in half the variants. The statement shows the
// quaternions to 3 decimals, which moves 2 acos|q₁·q₂| by up to 0.004/sin(θ/2) rad, 1.3° at 20°: hence the
// tolerance of 2°. Mistakes: the Euclidean distance of the triples, acos |q₁·q₂| without its 2 (θ/2), and 2
// acos(q₁·q₂) without the absolute value (360° − θ: q₂ and −q₂ taken for different rotations).
#include <cmath>

#include "../kinds.hpp"
#include "rot/exercise/kind_tools.hpp"

namespace rot::exercise {
namespace {
int wrapDeg(int d) {
  while (d > 180) d -= 360;
  while (d <= -180) d += 360;
  return d;
}

class RotationDistance : public Kind {
 public:
  std::string name() const override { return "rotation-distance"; }
  std::vector<std::string> misconceptions() const override {
    return {"euler-distance", "half-angle", "q-minus-q-different"};
  }
  Value defaults() const override {
    return {{"sequence", "ZYX"}, {"kind", "intrinsic"}, {"toleranceDeg", 2}};
  }
  Variant generate(const Value& p, Rng& rng) const override {
    const EulerSequence s = pickSequence(p, rng);
    const EulerKind k = pickKind(p, rng);
    Vec3 a, b;
    double deg = 0, euclid = 0;
    generateDistinct<int>(
        [&] {
          a = niceEulerDeg(rng, s, 10);
          // One draw per statement: the order of an expression's operands is unspecified (random.hpp).
          const int size = rng.integer(1, 3);
          const int d = 10 * size * (rng.integer(0, 1) ? 1 : -1);
          if (rng.integer(0, 1)) {
            // Across the wrap of the first angle: 160° and −170° are 30° apart.
            const int side = rng.integer(0, 1) ? 1 : -1;
            const int first = side * 10 * rng.integer(15, 17);
            a.x = first;
            const int across = (first > 0 ? 1 : -1) * 10 * rng.integer(2, 4);
            b = Vec3(wrapDeg(first + across), a.y, wrapDeg(static_cast<int>(a.z) + d));
          } else {
            // The other triple of the same rotation, its middle angle moved by d.
            const int mid = s.isProperEuler() ? -static_cast<int>(a.y) : 180 - static_cast<int>(a.y);
            b = Vec3(wrapDeg(static_cast<int>(a.x) + 180), wrapDeg(mid + d),
                     wrapDeg(static_cast<int>(a.z) + 180));
          }
          const Quat q1 = quatFromEuler(s, k, a * kDeg), q2 = quatFromEuler(s, k, b * kDeg);
          deg = geodesicAngle(q1, q2) / kDeg;
          euclid = glm::length(a - b);
          return 0;
        },
        [&](const int&) {
          // Neither triple at the gimbal lock (this exercise is not about it).
          const int mid = static_cast<int>(b.y);
          const bool lock = s.isProperEuler() ? (mid == 0 || mid == 180) : (mid == 90 || mid == -90);
          // Every mistake lands on its own number: the Euclidean distance (about 330° across the wrap) never
          // near 360° − θ, the answer of the forgotten absolute value.
          // The thresholds sit between the nice values (10°, 20°…) the distances often take exactly: a
          // comparison at a value the rounding of atan2 can put either side would give one variant natively
          // and another in WebAssembly.
          return !lock && deg > 19.5 && deg < 170.5 && euclid > deg + 29.5 &&
                 std::abs(euclid - (360 - deg)) > 2.75;
        });
    const Quat q1 = quatFromEuler(s, k, a * kDeg);
    Quat q2 = quatFromEuler(s, k, b * kDeg);
    if (rng.integer(0, 1)) q2 = -q2;  // the same rotation, the other point of S³
    return {
        {{"sequence", textValue(s.name())},
         {"kind", textValue(kindName(k))},
         {"angles1", eulerValue(s, k, a)},
         {"angles2", eulerValue(s, k, b)},
         {"q1", quaternionValue(q1)},
         {"q2", quaternionValue(q2)}},
        {{"type", "number"}, {"fields", 1}, {"unit", "deg"}},
        fieldsOf(std::vector<double>{clean(deg)}),
        {{"deg", deg}, {"euclid", euclid}, {"dot", q1.w * q2.w + q1.x * q2.x + q1.y * q2.y + q1.z * q2.z}}};
  }
  Judgement judge(const Value& p, const Variant& v, const Answer& a) const override {
    const double deg = v.hidden["deg"].get<double>(), x = a.numbers[0];
    const double tol = numberParam(p, "toleranceDeg");
    std::vector<std::pair<std::string, double>> mistakes = {
        {"euler-distance", v.hidden["euclid"].get<double>()}, {"half-angle", deg / 2}};
    if (v.hidden["dot"].get<double>() < 0) mistakes.push_back({"q-minus-q-different", 360 - deg});
    return judgeAgainst<double>(deg, mistakes, [&](const double& y) { return std::abs(x - y) <= tol; });
  }
};
}  // namespace
std::unique_ptr<Kind> makeRotationDistance() { return std::make_unique<RotationDistance>(); }
}  // namespace rot::exercise
