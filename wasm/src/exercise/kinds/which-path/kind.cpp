// Which of three paths from q0 to q1 is SLERP? Each path is given by the rotation angle from q0 and the norm
// |q| at t = ¼, ½, ¾. SLERP's angles are θ/4, θ/2, 3θ/4 and its norms 1; LERP's norms sag below 1; NLERP's
// are 1 but its angles are not proportional to t (slow at the ends, fast in the middle); the Euler-angle path
// (ZYX, intrinsic) has norms 1 and angles off the proportion too (a detour). The three are SLERP and two of
// the others, in a drawn order as the rows A, B, C (the choices path-a, path-b, path-c). Mistakes: each wrong
// path chosen names its misconception. θ is 120° or more, so NLERP's angles differ from SLERP's by 2° or
// more; the Euler path is kept only if it does too.
#include <algorithm>
#include <cmath>

#include "../kinds.hpp"
#include "../slerp_pair.hpp"

namespace rot::exercise {
namespace {
const std::vector<std::string> kLabels = {"A", "B", "C"};                  // the rows of the statement
const std::vector<std::string> kOptions = {"path-a", "path-b", "path-c"};  // the choices, one per row
const std::vector<double> kTimes = {0.25, 0.5, 0.75};

struct Samples {
  Vec3 angles, norms;  // at t = ¼, ½, ¾
};

// The path `method` ("slerp", "lerp", "nlerp", "euler") from q0 to q1 at t = ¼, ½, ¾, by the core.
Samples samplesOf(const std::string& method, const Quat& q0, const Quat& q1) {
  const EulerConvention zyx{parseEulerSequence("ZYX"), EulerKind::Intrinsic};
  // LERP with q1 on q0's side: the chord of the short arc.
  const Quat q1near = slerp::dot(q0, q1) < 0 ? -q1 : q1;
  const InterpolationPath p = interpolationPath(parsePathMethod(method), q0, q1near, 5, zyx);
  Samples s;
  for (int i = 0; i < 3; ++i) {
    const Quat q = p.quats[i + 1];
    s.angles[i] = geodesicAngle(q0, q / p.norms[i + 1]) / kDeg;
    s.norms[i] = p.norms[i + 1];
  }
  return s;
}

std::string codeOf(const std::string& method) {
  return method == "lerp" ? "lerp-unnormalized" : method == "nlerp" ? "nlerp-speed" : "euler-interpolation";
}

class WhichPath : public Kind {
 public:
  std::string name() const override { return "which-path"; }
  std::vector<std::string> misconceptions() const override {
    return {"lerp-unnormalized", "nlerp-speed", "euler-interpolation"};
  }
  Value defaults() const override { return Value::object(); }
  Variant generate(const Value&, Rng& rng) const override {
    std::vector<std::string> methods;
    slerp::Pair p{};
    std::vector<Samples> samples;
    generateDistinct<int>(
        [&] {
          p = slerp::nicePair(rng, 120, 170, true);
          static const std::vector<std::string> kOthers = {"lerp", "nlerp", "euler"};
          const int left = rng.integer(0, 2);  // the one of the three others left out
          methods = {"slerp"};
          for (int i = 0; i < 3; ++i)
            if (i != left) methods.push_back(kOthers[i]);
          // A drawn order: one of the 6 permutations.
          const int order = rng.integer(0, 5);
          for (int i = 0; i < order; ++i) std::next_permutation(methods.begin(), methods.end());
          samples.clear();
          for (const std::string& m : methods) samples.push_back(samplesOf(m, p.q0, p.q1));
          return 0;
        },
        [&](const int&) {
          // Every non-SLERP path is off SLERP's proportion by 2° somewhere, or off unit norm by 0.02.
          for (size_t i = 0; i < methods.size(); ++i) {
            if (methods[i] == "slerp") continue;
            double off = 0;
            for (int k = 0; k < 3; ++k)
              off = std::max({off, std::abs(samples[i].angles[k] - kTimes[k] * p.thetaDeg) / 2,
                              std::abs(samples[i].norms[k] - 1) / 0.02});
            if (off < 1) return false;
          }
          return true;
        });
    // Shown rounded (to what the page prints): the last of 12 digits of an atan2 may differ between builds.
    const auto rounded = [](const Vec3& v, double unit) {
      return Vec3(std::round(v.x / unit) * unit, std::round(v.y / unit) * unit,
                  std::round(v.z / unit) * unit);
    };
    Value values = {{"q0", quaternionValue(p.q0)},
                    {"q1", quaternionValue(p.q1)},
                    {"theta", numberValue(std::round(p.thetaDeg * 100) / 100, "deg")}};
    Value hidden = Value::object();
    std::string right;
    for (size_t i = 0; i < 3; ++i) {
      values["angles" + kLabels[i]] = vectorValue(rounded(samples[i].angles, 1e-3));
      values["norms" + kLabels[i]] = vectorValue(rounded(samples[i].norms, 1e-3));
      hidden[kOptions[i]] = methods[i];
      if (methods[i] == "slerp") right = kOptions[i];
    }
    hidden["right"] = right;
    return {values,
            {{"type", "choice"}, {"options", {kOptions[0], kOptions[1], kOptions[2]}}},
            {{"choice", right}},
            hidden};
  }
  Judgement judge(const Value&, const Variant& v, const Answer& a) const override {
    if (a.choice == v.hidden["right"].str()) return {true, ""};
    return {false, codeOf(v.hidden[a.choice].str())};
  }
};
}  // namespace
std::unique_ptr<Kind> makeWhichPath() { return std::make_unique<WhichPath>(); }
}  // namespace rot::exercise
