// From intrinsic to extrinsic: intrinsic ABC (a, b, c) is
// extrinsic CBA (c, b, a). The student picks the extrinsic sequence and types the angles; any
// extrinsic triple that builds the same rotation is right.
#include "../kinds.hpp"
#include "rot/exercise/kind_tools.hpp"

namespace rot::exercise {
namespace {
const std::vector<std::string> kAll = {"XYX", "XYZ", "XZX", "XZY", "YXY", "YXZ",
                                       "YZX", "YZY", "ZXY", "ZXZ", "ZYX", "ZYZ"};

class IntrinsicToExtrinsic : public Kind {
 public:
  std::string name() const override { return "intrinsic-to-extrinsic"; }
  std::vector<std::string> misconceptions() const override {
    return {"intrinsic-extrinsic", "reversed-triple", "degrees-radians"};
  }
  Value defaults() const override { return {{"sequence", "any"}, {"angleStepDeg", 30}, {"tolerance", 0.01}}; }
  Variant generate(const Value& p, Rng& rng) const override {
    const EulerSequence s = pickSequence(p, rng);
    // a ≠ c, so that the triple kept in order is a real mistake, not the same rotation.
    const Vec3 deg = generateDistinct<Vec3>(
        [&] { return niceEulerDeg(rng, s, intParam(p, "angleStepDeg")); },
        [&](const Vec3& d) {
          const Mat3 R = eulerMatrixDeg(s, EulerKind::Intrinsic, d);
          return maxEntryDiff(eulerMatrixDeg(s, EulerKind::Extrinsic, d), R) > 0.05 &&
                 maxEntryDiff(eulerMatrixDeg(reversed(s), EulerKind::Extrinsic, d), R) > 0.05;
        });
    return {{{"euler", eulerValue(s, EulerKind::Intrinsic, deg)}, {"sequence", textValue(s.name())}},
            {{"type", "euler"},
             {"fields", 3},
             {"unit", "deg"},
             {"kind", "extrinsic"},
             {"chooseSequence", true},
             {"options", kAll}},
            {{"choice", reversed(s).name()}, {"fields", fieldsOf(Vec3(deg.z, deg.y, deg.x))["fields"]}},
            {{"sequence", s.name()}, {"deg", {deg.x, deg.y, deg.z}}}};
  }
  Judgement judge(const Value& p, const Variant& v, const Answer& a) const override {
    const EulerSequence s = parseEulerSequence(v.hidden["sequence"].str());
    const Vec3 deg(v.hidden["deg"][0].get<double>(), v.hidden["deg"][1].get<double>(),
                   v.hidden["deg"][2].get<double>());
    const Mat3 R = eulerMatrixDeg(s, EulerKind::Intrinsic, deg);
    const EulerSequence chosen = parseEulerSequence(a.choice);
    const Vec3 d = answerVector(a);
    const double tol = numberParam(p, "tolerance");
    if (maxEntryDiff(eulerMatrixDeg(chosen, EulerKind::Extrinsic, d), R) <= tol) return {true, ""};
    // Same sequence, same angles: the kind changed, nothing else.
    if (chosen.name() == s.name() && maxDiff(d, deg) <= 0.5) return {false, "intrinsic-extrinsic"};
    // The sequence reversed but not the angles (Tait–Bryan only: a proper ABA reads the same both ways).
    if (!s.isProperEuler() && chosen.name() == reversed(s).name() && maxDiff(d, deg) <= 0.5)
      return {false, "reversed-triple"};
    if (maxEntryDiff(matrixFromEuler(chosen, EulerKind::Extrinsic, d), R) <= tol)
      return {false, "degrees-radians"};
    return {false, ""};
  }

 private:
  static EulerSequence reversed(const EulerSequence& s) { return {s.third, s.second, s.first}; }
};
}  // namespace
std::unique_ptr<Kind> makeIntrinsicToExtrinsic() { return std::make_unique<IntrinsicToExtrinsic>(); }
}  // namespace rot::exercise
