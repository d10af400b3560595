// Composing frames: frame 1 is given in frame 0 (⁰R₁), frame 2 in frame 1 (¹R₂); the student gives ⁰R₂ = ⁰R₁
// ¹R₂ (the inner indices cancel), or a point's coordinates in frame 0 from those in frame 2, p⁰ = ⁰R₁ ¹R₂ p².
// Each factor is one elementary rotation about a principal axis, by a non-zero multiple of angleStepDeg:
// frame 1 turned about an axis of frame 0, frame 2 about an axis of frame 1, as the chain-of-frames widget
// turns them. The two axes differ, so the factors do not commute and the product in the wrong order is a
// mistake the grader can name; neither factor is a half turn (its own transpose), so a transposed factor is
// one too. A variant is kept only if the right answer and every mistake below are apart and the answer is not
// a signed permutation (at least one entry to compute, not read off).
#include <cmath>

#include "../kinds.hpp"
#include "rot/exercise/kind_tools.hpp"

namespace rot::exercise {
namespace {

struct Factors {
  Mat3 R01, R12;
  Vec3 p2;
};

/// An entry that is not 0 or ±1: one multiplication at least to do by hand.
bool hasEntryToCompute(const Mat3& m) {
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) {
      const double a = std::abs(m[c][r]);
      if (a > 1e-9 && std::abs(a - 1) > 1e-9) return true;
    }
  return false;
}

class ComposeFrames : public Kind {
 public:
  std::string name() const override { return "compose-frames"; }
  std::vector<std::string> misconceptions() const override {
    return {"reversed-order", "factor-transposed", "transposed", "wrong-frame-direction", "not-a-rotation"};
  }
  Value defaults() const override { return {{"angleStepDeg", 30}, {"ask", "random"}, {"tolerance", 0.01}}; }

  Variant generate(const Value& p, Rng& rng) const override {
    const int step = intParam(p, "angleStepDeg");
    if (step >= 180)
      throw InvalidInput("angleStepDeg must be below 180 (a half turn is its own transpose), got " +
                         std::to_string(step));
    std::string ask = stringParam(p, "ask");
    if (ask == "random") ask = rng.integer(0, 1) ? "matrix" : "point";
    if (ask != "matrix" && ask != "point")
      throw InvalidInput("ask must be \"matrix\", \"point\" or \"random\", got \"" + ask + "\"");
    const bool point = ask == "point";
    const Factors f = generateDistinct<Factors>(
        [&] {
          const int first = rng.integer(0, 2);
          const int second = (first + rng.integer(1, 2)) % 3;
          auto angle = [&] {
            int a = niceAngleDeg(rng, step);
            while (a == 180) a = niceAngleDeg(rng, step);
            return a * kDeg;
          };
          Factors g{rotationAboutPrincipalAxis(first, angle()), rotationAboutPrincipalAxis(second, angle()),
                    Vec3(0)};
          while (g.p2 == Vec3(0))
            for (int i = 0; i < 3; ++i) g.p2[i] = rng.integer(-3, 3);
          return g;
        },
        [&](const Factors& g) {
          if (!hasEntryToCompute(g.R01 * g.R12)) return false;
          if (point) {
            std::vector<Vec3> answers{g.R01 * g.R12 * g.p2};
            for (const auto& m : mistakes(g)) answers.push_back(m.second * g.p2);
            return pairwiseApart(
                answers, [](const Vec3& a, const Vec3& b) { return maxDiff(a, b); }, 0.1);
          }
          std::vector<Mat3> answers{g.R01 * g.R12};
          for (const auto& m : mistakes(g)) answers.push_back(m.second);
          return pairwiseApart(
              answers, [](const Mat3& a, const Mat3& b) { return maxEntryDiff(a, b); }, 0.1);
        });
    const Mat3 R02 = f.R01 * f.R12;
    Value values = {{"R01", matrixValue(f.R01)}, {"R12", matrixValue(f.R12)}};
    Value hidden = {{"R01", rowMajorValue(f.R01)}, {"R12", rowMajorValue(f.R12)}, {"ask", ask}};
    if (point) {
      values["p"] = vectorValue(f.p2);
      hidden["p"] = {f.p2.x, f.p2.y, f.p2.z};
      return {values, {{"type", "vector"}, {"fields", 3}}, fieldsOf(R02 * f.p2), hidden};
    }
    return {values, {{"type", "matrix"}, {"fields", 9}}, fieldsOf(R02), hidden};
  }

  Judgement judge(const Value& p, const Variant& v, const Answer& a) const override {
    Factors f{matrixFromValue(v.hidden["R01"]), matrixFromValue(v.hidden["R12"]), Vec3(0)};
    const double tol = numberParam(p, "tolerance");
    const Mat3 R02 = f.R01 * f.R12;
    if (v.hidden["ask"].str() == "point") {
      f.p2 = Vec3(v.hidden["p"][0].get<double>(), v.hidden["p"][1].get<double>(),
                  v.hidden["p"][2].get<double>());
      std::vector<std::pair<std::string, Vec3>> wrong;
      for (const auto& [code, m] : mistakes(f))
        wrong.push_back({code == "transposed" ? "wrong-frame-direction" : code, m * f.p2});
      const Vec3 A = answerVector(a);
      return judgeAgainst<Vec3>(R02 * f.p2, wrong, [&](const Vec3& u) { return maxDiff(A, u) <= tol; });
    }
    const Mat3 A = answerMatrix(a);
    Judgement j =
        judgeAgainst<Mat3>(R02, mistakes(f), [&](const Mat3& m) { return maxEntryDiff(A, m) <= tol; });
    if (!j.correct && j.misconception.empty() && !rotationDefect(A, 0.05).isRotation)
      j.misconception = "not-a-rotation";
    return j;
  }

 private:
  /// The products a student builds by mistake: the factors in the wrong order (¹R₂ ⁰R₁), one factor
  /// transposed (¹R₀ for ⁰R₁, or ²R₁ for ¹R₂), and the whole product transposed (²R₀, the way back from frame
  /// 0 to frame 2; applied to the point, the wrong direction).
  static std::vector<std::pair<std::string, Mat3>> mistakes(const Factors& f) {
    return {{"reversed-order", f.R12 * f.R01},
            {"factor-transposed", glm::transpose(f.R01) * f.R12},
            {"factor-transposed", f.R01 * glm::transpose(f.R12)},
            {"transposed", glm::transpose(f.R01 * f.R12)}};
  }
};
}  // namespace
std::unique_ptr<Kind> makeComposeFrames() { return std::make_unique<ComposeFrames>(); }
}  // namespace rot::exercise
