// The native tests' specification of "uniform-sampling": which sampling is uniform is decided here by drawing
// from each method with the reference generator (wasm/tests/reference.hpp, not the engine's) and testing the
// share of rotations of angle below 45° against the Haar value (α − sin α)/π; the mistake is choosing a
// sampling that fails that test.
#include "exercise_spec.hpp"

namespace rot::exercise::spec {
namespace {
// The share of n draws of `method` whose angle is below 45°, drawn with the reference generator.
double shareBelow45(const std::string& method, int n) {
  ref::Random rng(4545);
  int below = 0;
  for (int i = 0; i < n; ++i) {
    double w = 0;
    if (method == "gaussian-4d") {
      double g[4];
      for (double& x : g) {
        const double u1 = 1 - rng.uniform(), u2 = rng.uniform();
        x = std::sqrt(-2 * std::log(u1)) * std::cos(2 * ref::kPi * u2);
      }
      w = g[0] / std::sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2] + g[3] * g[3]);
    } else if (method == "shoemake") {
      w = rng.quaternion()[0];
    } else if (method == "uniform-euler") {
      // ZYZ: w = cos(β/2) cos((α + γ)/2).
      const double a = rng.uniform(-ref::kPi, ref::kPi), b = rng.uniform(0, ref::kPi),
                   c = rng.uniform(-ref::kPi, ref::kPi);
      w = std::cos(b / 2) * std::cos((a + c) / 2);
    } else {
      w = std::cos(rng.uniform(0, ref::kPi) / 2);
    }
    below += std::abs(w) > std::cos(ref::kPi / 8);
  }
  return static_cast<double>(below) / n;
}
bool uniform(const std::string& method) {
  static std::map<std::string, bool> known;
  if (!known.count(method)) {
    const double haar = (ref::kPi / 4 - std::sin(ref::kPi / 4)) / ref::kPi;  // 0.0249
    known[method] = std::abs(shareBelow45(method, 40000) - haar) < 0.004;    // 5 standard errors
  }
  return known[method];
}
}  // namespace

KindSpec specUniformSampling() {
  return {[](const Json&) { return std::vector<Json>{}; },
          [](const Json& v) {
            const std::string a = v["values"]["first"]["value"], b = v["values"]["second"]["value"];
            const std::string right = uniform(a) && uniform(b) ? "both"
                                      : uniform(a)             ? a
                                      : uniform(b)             ? b
                                                               : "neither";
            EXPECT_EQ(v["expected"]["choice"], right) << v.dump();
            std::map<std::string, Json> m;
            if (!uniform(a))
              m["uniform-parameters"] = Json{{"choice", a}};
            else if (!uniform(b))
              m["uniform-parameters"] = Json{{"choice", b}};
            return m;
          }};
}

}  // namespace rot::exercise::spec
