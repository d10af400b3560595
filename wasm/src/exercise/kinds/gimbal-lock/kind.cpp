// Is this configuration at gimbal lock, and which freedom is lost? At the
// lock the first and third rotations turn about the same axis: only their sum (or difference)
// still acts. The answer is found by the core: by moving the first and third angles together.
#include "../kinds.hpp"
#include "rot/exercise/kind_tools.hpp"

namespace rot::exercise {
namespace {
// "sum" if only a + c matters, "difference" if only a − c does, "free" otherwise.
std::string lostFreedom(const EulerSequence& s, const Vec3& deg) {
  const Mat3 R = eulerMatrixDeg(s, EulerKind::Intrinsic, deg);
  const double delta = 20;
  if (maxEntryDiff(eulerMatrixDeg(s, EulerKind::Intrinsic, deg + Vec3(delta, 0, -delta)), R) < 1e-9)
    return "sum";
  if (maxEntryDiff(eulerMatrixDeg(s, EulerKind::Intrinsic, deg + Vec3(delta, 0, delta)), R) < 1e-9)
    return "difference";
  return "free";
}

class GimbalLock : public Kind {
 public:
  std::string name() const override { return "gimbal-lock"; }
  std::vector<std::string> misconceptions() const override {
    return {"false-lock", "missed-lock", "sum-difference"};
  }
  Value defaults() const override {
    return {{"sequence", "any"}, {"angleStepDeg", 15}, {"lockProbability", 0.6}};
  }
  Variant generate(const Value& p, Rng& rng) const override {
    const EulerSequence s = pickSequence(p, rng);
    Vec3 deg = niceEulerDeg(rng, s, intParam(p, "angleStepDeg"));
    if (rng.uniform() < numberParam(p, "lockProbability"))
      deg.y = s.isProperEuler() ? (rng.integer(0, 1) ? 0 : 180) : (rng.integer(0, 1) ? 90 : -90);
    const std::string truth = lostFreedom(s, deg);
    return {{{"euler", eulerValue(s, EulerKind::Intrinsic, deg)}, {"sequence", textValue(s.name())}},
            {{"type", "choice"}, {"options", {"free", "sum", "difference"}}},
            {{"choice", truth}},
            {{"truth", truth}}};
  }
  Judgement judge(const Value&, const Variant& v, const Answer& a) const override {
    const std::string truth = v.hidden["truth"].str();
    if (a.choice == truth) return {true, ""};
    if (truth == "free") return {false, "false-lock"};
    if (a.choice == "free") return {false, "missed-lock"};
    return {false, "sum-difference"};
  }
};
}  // namespace
std::unique_ptr<Kind> makeGimbalLock() { return std::make_unique<GimbalLock>(); }
}  // namespace rot::exercise
