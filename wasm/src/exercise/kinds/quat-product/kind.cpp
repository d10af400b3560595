// The Hamilton product a b of two quaternions with small integer components (not unit: the algebra,
// not yet rotations). The order matters: b a differs from a b by twice the cross term v_a × v_b, so
// the variants keep that term non-zero. Mistakes: the product in the other order, the product
// without its cross term (what a commutative product would give), and the answer written
// [x, y, z, w]. The sign matters here: a b and −a b are different quaternions.
#include <cmath>

#include "../kinds.hpp"
#include "rot/exercise/kind_tools.hpp"

namespace rot::exercise {
namespace {

Quat smallIntegerQuat(Rng& rng) {
  // One draw per statement (random.hpp): the order of a call's arguments is unspecified.
  const double w = rng.integer(-3, 3);
  const double x = rng.integer(-3, 3);
  const double y = rng.integer(-3, 3);
  const double z = rng.integer(-3, 3);
  return quat(w, x, y, z);
}

double maxDiff4(const Quat& a, const Quat& b) {
  return std::max({std::abs(a.w - b.w), std::abs(a.x - b.x), std::abs(a.y - b.y), std::abs(a.z - b.z)});
}

class QuatProduct : public Kind {
 public:
  std::string name() const override { return "quat-product"; }
  std::vector<std::string> misconceptions() const override {
    return {"reversed-order", "cross-term-dropped", "scalar-last"};
  }
  Value defaults() const override { return {{"tolerance", 0.01}}; }
  Variant generate(const Value&, Rng& rng) const override {
    Quat a, b;
    generateDistinct<int>(
        [&] {
          a = smallIntegerQuat(rng);
          b = smallIntegerQuat(rng);
          return 0;
        },
        [&](const int&) {
          // Every vector part with at least two non-zero components, and all four answers apart.
          auto busy = [](const Quat& q) { return (q.x != 0) + (q.y != 0) + (q.z != 0) >= 2 && q.w != 0; };
          std::vector<Quat> all;
          for (const auto& c : candidates(a, b)) all.push_back(c.second);
          return busy(a) && busy(b) && pairwiseApart(all, maxDiff4, 0.5);
        });
    const QuatProductParts parts = quatProductParts(a, b);
    return {{{"a", quaternionValue(a)},
             {"b", quaternionValue(b)},
             {"scalar", numberValue(parts.scalar)},
             {"sym", vectorValue(parts.sym)},
             {"cross", vectorValue(parts.cross)}},
            {{"type", "quaternion"}, {"fields", 4}, {"signMatters", true}},
            fieldsOf(quatMultiply(a, b)),
            {{"a", {a.w, a.x, a.y, a.z}}, {"b", {b.w, b.x, b.y, b.z}}}};
  }
  Judgement judge(const Value& p, const Variant& v, const Answer& a) const override {
    auto q = [&](const char* key) {
      const Value& j = v.hidden[key];
      return quat(j[0].get<double>(), j[1].get<double>(), j[2].get<double>(), j[3].get<double>());
    };
    const auto all = candidates(q("a"), q("b"));
    const Quat A = answerQuat(a);
    return judgeAgainst<Quat>(all[0].second, {all.begin() + 1, all.end()},
                              [&](const Quat& x) { return maxDiff4(A, x) <= numberParam(p, "tolerance"); });
  }

 private:
  static std::vector<std::pair<std::string, Quat>> candidates(const Quat& a, const Quat& b) {
    const Quat ab = quatMultiply(a, b);
    const QuatProductParts parts = quatProductParts(a, b);
    return {{"", ab},
            {"reversed-order", quatMultiply(b, a)},
            {"cross-term-dropped", quat(parts.scalar, parts.sym.x, parts.sym.y, parts.sym.z)},
            {"scalar-last", quat(ab.x, ab.y, ab.z, ab.w)}};
  }
};
}  // namespace
std::unique_ptr<Kind> makeQuatProduct() { return std::make_unique<QuatProduct>(); }
}  // namespace rot::exercise
