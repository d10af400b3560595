// The native tests' specification of "quat-product": a nearby answer grades right (−ab does not: the
// sign matters); the mistakes are built from a and b with the reference product of reference.hpp.
#include "exercise_spec.hpp"

namespace rot::exercise::spec {

KindSpec specQuatProduct() {
  return {
      [](const Json& v) { return std::vector<Json>{nearby(v)}; },
      [](const Json& v) {
        const auto a = v["values"]["a"]["value"].get<std::vector<double>>();
        const auto b = v["values"]["b"]["value"].get<std::vector<double>>();
        const ref::Q4 qa{a[0], a[1], a[2], a[3]}, qb{b[0], b[1], b[2], b[3]};
        const ref::Q4 ab = ref::qmul(qa, qb), ba = ref::qmul(qb, qa);
        // Without the cross term: the mean of both orders (the cross term is their half-difference).
        const ref::Q4 sym{(ab[0] + ba[0]) / 2, (ab[1] + ba[1]) / 2, (ab[2] + ba[2]) / 2, (ab[3] + ba[3]) / 2};
        return std::map<std::string, Json>{{"reversed-order", submit({ba[0], ba[1], ba[2], ba[3]})},
                                           {"cross-term-dropped", submit({sym[0], sym[1], sym[2], sym[3]})},
                                           {"scalar-last", submit({ab[1], ab[2], ab[3], ab[0]})}};
      }};
}

}  // namespace rot::exercise::spec
