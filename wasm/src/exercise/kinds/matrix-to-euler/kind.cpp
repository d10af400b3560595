// The angles of a given matrix in a given sequence and kind. Any
// triple that builds the matrix is right — both solutions away from the lock, the whole family
// at it. Mistakes are other readings of the student's triple: the other kind, the triple
// reversed, radians typed for degrees.
#include "../kinds.hpp"
#include "rot/exercise/kind_tools.hpp"

namespace rot::exercise {
namespace {
class MatrixToEuler : public Kind {
 public:
  std::string name() const override { return "matrix-to-euler"; }
  std::vector<std::string> misconceptions() const override {
    return {"intrinsic-extrinsic", "reversed-triple", "degrees-radians"};
  }
  Value defaults() const override {
    return {{"sequence", "any"},
            {"kind", "any"},
            {"angleStepDeg", 30},
            {"lockProbability", 0.25},
            {"tolerance", 0.01}};
  }
  Variant generate(const Value& p, Rng& rng) const override {
    const EulerSequence s = pickSequence(p, rng);
    const EulerKind k = pickKind(p, rng);
    const bool lock = rng.uniform() < numberParam(p, "lockProbability");
    Vec3 deg = niceEulerDeg(rng, s, intParam(p, "angleStepDeg"));
    if (lock) deg.y = s.isProperEuler() ? (rng.integer(0, 1) ? 0 : 180) : (rng.integer(0, 1) ? 90 : -90);
    const Mat3 R = eulerMatrixDeg(s, k, deg);
    const EulerAngles e = eulerFromMatrix(s, k, R);
    return {
        {{"R", matrixValue(R)},
         {"sequence", textValue(s.name())},
         {"kind", textValue(kindName(k))},
         {"alternative", eulerValue(s, k, e.alternative / kDeg)}},
        {{"type", "euler"}, {"fields", 3}, {"unit", "deg"}, {"sequence", s.name()}, {"kind", kindName(k)}},
        fieldsOf(e.angles / kDeg),
        {{"R", rowMajorValue(R)}, {"sequence", s.name()}, {"kind", kindName(k)}, {"lock", e.gimbalLock}}};
  }
  Judgement judge(const Value& p, const Variant& v, const Answer& a) const override {
    const EulerSequence s = parseEulerSequence(v.hidden["sequence"].str());
    const EulerKind k = parseEulerKind(v.hidden["kind"].str());
    const Mat3 R = matrixFromValue(v.hidden["R"]);
    const Vec3 d = answerVector(a);
    const double tol = numberParam(p, "tolerance");
    auto builds = [&](const Mat3& m) { return maxEntryDiff(m, R) <= tol; };
    if (builds(eulerMatrixDeg(s, k, d))) return {true, ""};
    if (builds(eulerMatrixDeg(s, otherKind(k), d))) return {false, "intrinsic-extrinsic"};
    if (builds(eulerMatrixDeg(s, k, Vec3(d.z, d.y, d.x)))) return {false, "reversed-triple"};
    if (builds(matrixFromEuler(s, k, d))) return {false, "degrees-radians"};
    return {false, ""};
  }
};
}  // namespace
std::unique_ptr<Kind> makeMatrixToEuler() { return std::make_unique<MatrixToEuler>(); }
}  // namespace rot::exercise
