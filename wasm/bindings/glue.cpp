#include "glue.hpp"

#include "rot/number_reader.hpp"

namespace glue {

using namespace rot;

namespace {
Mat3 M(const Array9& m) { return fromRowMajor(m); }
Array9 A(const Mat3& m) { return toRowMajor(m); }
Vec3 V(const Array3& v) { return toVec3(v); }
Quat Q(const Array4& q) { return toQuat(q); }
EulerJS E(const EulerAngles& e) { return {toArray(e.angles), toArray(e.alternative), e.gimbalLock}; }
AxisAngleJS AA(const AxisAngle& a) { return {toArray(a.axis), a.angle}; }
DualQuat D(const DualQuatJS& d) { return {Q(d.real), Q(d.dual)}; }
DualQuatJS DJ(const DualQuat& d) { return {toArray(d.real), toArray(d.dual)}; }
const char* kindName(EulerKind k) { return k == EulerKind::Intrinsic ? "intrinsic" : "extrinsic"; }
}  // namespace

std::string version() { return kCoreVersion; }

Array9 rotationX(double angle) { return A(rot::rotationX(angle)); }
Array9 rotationY(double angle) { return A(rot::rotationY(angle)); }
Array9 rotationZ(double angle) { return A(rot::rotationZ(angle)); }
Array9 matrixFromFrameAxes(const Array3& i1, const Array3& j1, const Array3& k1) {
  return A(rot::matrixFromFrameAxes(V(i1), V(j1), V(k1)));
}
Array9 matMul(const Array9& a, const Array9& b) {
  requireFinite(M(a), "a");
  requireFinite(M(b), "b");
  return A(M(a) * M(b));
}
Array3 matApply(const Array9& m, const Array3& v) {
  requireFinite(M(m), "matrix");
  requireFinite(V(v), "v");
  return toArray(M(m) * V(v));
}
Array9 matTranspose(const Array9& m) {
  requireFinite(M(m), "matrix");
  return A(glm::transpose(M(m)));
}
double matDeterminant(const Array9& m) {
  requireFinite(M(m), "matrix");
  return glm::determinant(M(m));
}
RotationDefectJS rotationDefect(const Array9& m, double tolerance) {
  const RotationDefect d = rot::rotationDefect(M(m), tolerance);
  return {d.orthogonality, d.determinant, d.isRotation};
}
Array9 nearestRotation(const Array9& m) { return A(rot::nearestRotation(M(m))); }
Array9 slideNormalization(const Array9& m) { return A(rot::slideNormalization(M(m))); }
Array9 crossMatrix(const Array3& u) {
  requireFinite(V(u), "u");
  return A(rot::crossMatrix(V(u)));
}

Array9 matrixFromEuler(const std::string& seq, const std::string& kind, const Array3& angles) {
  return A(rot::matrixFromEuler(parseEulerSequence(seq), parseEulerKind(kind), V(angles)));
}
EulerJS eulerFromMatrix(const std::string& seq, const std::string& kind, const Array9& m) {
  return E(rot::eulerFromMatrix(parseEulerSequence(seq), parseEulerKind(kind), M(m)));
}
Array4 quatFromEuler(const std::string& seq, const std::string& kind, const Array3& angles) {
  return toArray(rot::quatFromEuler(parseEulerSequence(seq), parseEulerKind(kind), V(angles)));
}
EulerJS eulerFromQuat(const std::string& seq, const std::string& kind, const Array4& q) {
  return E(rot::eulerFromQuat(parseEulerSequence(seq), parseEulerKind(kind), Q(q)));
}
double wrapAngle(double a) { return rot::wrapAngle(a); }
SequenceList eulerSequences() {
  SequenceList names;
  for (size_t n = 0; n < names.size(); ++n) names[n] = kEulerSequences[n].name();
  return names;
}
EulerReadingJS otherReading(const std::string& seq, const std::string& kind, const Array3& angles) {
  const EulerReading r = rot::otherReading(parseEulerSequence(seq), parseEulerKind(kind), V(angles));
  return {r.seq.name(), kindName(r.kind), toArray(r.angles)};
}
Array9 eulerPartialProduct(const std::string& seq, const std::string& kind, const Array3& angles,
                           double progress) {
  return A(rot::eulerPartialProduct(parseEulerSequence(seq), parseEulerKind(kind), V(angles), progress));
}
Array3 eulerStepAxis(const std::string& seq, const std::string& kind, const Array3& angles, int index) {
  return toArray(rot::eulerStepAxis(parseEulerSequence(seq), parseEulerKind(kind), V(angles), index));
}
LockFamilyMemberJS eulerLockFamilyMember(const std::string& seq, const std::string& kind, const Array9& m,
                                         const Array3& lockAngles, double free) {
  const LockFamilyMember r =
      rot::eulerLockFamilyMember(parseEulerSequence(seq), parseEulerKind(kind), M(m), V(lockAngles), free);
  return {toArray(r.angles), r.relation == LockRelation::Sum ? "sum" : "difference", r.error};
}

Array9 matrixFromAxisAngle(const Array3& axis, double angle) {
  return A(rot::matrixFromAxisAngle(V(axis), angle));
}
AxisAngleJS axisAngleFromMatrix(const Array9& m) { return AA(rot::axisAngleFromMatrix(M(m))); }
RodriguesPartsJS rodriguesParts(const Array3& axis, double angle, const Array3& v) {
  const RodriguesParts p = rot::rodriguesParts(V(axis), angle, V(v));
  return {toArray(p.along), toArray(p.across), toArray(p.turned), toArray(p.image)};
}
RodriguesTermsJS rodriguesTerms(const Array3& axis, double angle) {
  const RodriguesTerms t = rot::rodriguesTerms(V(axis), angle);
  return {A(t.cross), A(t.crossSquared), A(t.sinTerm), A(t.cosTerm), A(t.matrix)};
}
AxisAngleByTraceJS axisAngleByTrace(const Array9& m) {
  const AxisAngleByTrace a = rot::axisAngleByTrace(M(m));
  return {a.angle, toArray(a.axis), a.axisDefined};
}
AxisAngleJS axisAngleByAtan2(const Array9& m) { return AA(rot::axisAngleByAtan2(M(m))); }
Array9 matrixFromRotationVector(const Array3& v) { return A(rot::matrixFromRotationVector(V(v))); }
Array3 rotationVectorFromMatrix(const Array9& m) { return toArray(rot::rotationVectorFromMatrix(M(m))); }
Array4 quatFromRotationVector(const Array3& v) { return toArray(rot::quatFromRotationVector(V(v))); }
Array3 rotationVectorFromQuat(const Array4& q) { return toArray(rot::rotationVectorFromQuat(Q(q))); }
Array3 gibbsVectorFromQuat(const Array4& q) { return toArray(rot::gibbsVectorFromQuat(Q(q))); }
Array4 quatFromGibbsVector(const Array3& g) { return toArray(rot::quatFromGibbsVector(V(g))); }
Array3 mrpFromQuat(const Array4& q) { return toArray(rot::mrpFromQuat(Q(q))); }
Array4 quatFromMrp(const Array3& p) { return toArray(rot::quatFromMrp(V(p))); }

Array4 quatAdd(const Array4& a, const Array4& b) { return toArray(rot::quatAdd(Q(a), Q(b))); }
Array4 quatMultiply(const Array4& a, const Array4& b) { return toArray(rot::quatMultiply(Q(a), Q(b))); }
Array4 quatConjugate(const Array4& q) { return toArray(rot::quatConjugate(Q(q))); }
double quatNorm(const Array4& q) { return rot::quatNorm(Q(q)); }
Array4 quatInverse(const Array4& q) { return toArray(rot::quatInverse(Q(q))); }
Array4 quatNormalize(const Array4& q) { return toArray(rot::quatNormalize(Q(q))); }
Array4 quatExp(const Array4& q) { return toArray(rot::quatExp(Q(q))); }
Array4 quatLog(const Array4& q) { return toArray(rot::quatLog(Q(q))); }
Array4 quatPow(const Array4& q, double t) { return toArray(rot::quatPow(Q(q), t)); }
Array4 quatFromAxisAngle(const Array3& axis, double angle) {
  return toArray(rot::quatFromAxisAngle(V(axis), angle));
}
AxisAngleJS axisAngleFromQuat(const Array4& q) { return AA(rot::axisAngleFromQuat(Q(q))); }
Array9 matrixFromQuat(const Array4& q) { return A(rot::matrixFromQuat(Q(q))); }
Array4 quatFromMatrix(const Array9& m) { return toArray(rot::quatFromMatrix(M(m))); }
Array3 quatRotate(const Array4& q, const Array3& p) { return toArray(rot::quatRotate(Q(q), V(p))); }
Array3 rotateAboutPoint(const Array4& q, const Array3& c, const Array3& p) {
  return toArray(rot::rotateAboutPoint(Q(q), V(c), V(p)));
}
Array4 quatCanonical(const Array4& q) { return toArray(rot::quatCanonical(Q(q))); }
double geodesicAngle(const Array4& a, const Array4& b) { return rot::geodesicAngle(Q(a), Q(b)); }
Array4 quatShortestArc(const Array3& a, const Array3& b, const Array3& fallbackAxis) {
  return toArray(rot::quatShortestArc(V(a), V(b), V(fallbackAxis)));
}
double geodesicAngleMatrices(const Array9& a, const Array9& b) {
  return rot::geodesicAngle(rot::quatFromMatrix(M(a)), rot::quatFromMatrix(M(b)));
}
bool isUnitQuat(const Array4& q, double tolerance) {
  requireFinite(tolerance, "tolerance");
  return std::abs(rot::quatNorm(Q(q)) - 1.0) <= tolerance;
}

Array3 stereographicFromQuat(const Array4& q) { return toArray(rot::stereographicFromQuat(Q(q))); }
Array4 quatFromStereographic(const Array3& p) { return toArray(rot::quatFromStereographic(V(p))); }
double angleFromQuatByAcos(const Array4& q) { return rot::angleFromQuatByAcos(Q(q)); }
double angleFromQuatByAtan2(const Array4& q) { return rot::angleFromQuatByAtan2(Q(q)); }

Array4 quatFromMatrixBySlide(const Array9& m) { return toArray(rot::quatFromMatrixBySlide(M(m))); }
Array4 quatFromMatrixByTrace(const Array9& m) { return toArray(rot::quatFromMatrixByTrace(M(m))); }
std::string quatFromMatrixBranch(const Array9& m) { return rot::quatFromMatrixBranch(M(m)); }
double angleFromQuatBySlide(const Array4& q) { return rot::angleFromQuatBySlide(Q(q)); }
QuatProductPartsJS quatProductParts(const Array4& a, const Array4& b) {
  const rot::QuatProductParts p = rot::quatProductParts(Q(a), Q(b));
  return {p.scalar, toArray(p.sym), toArray(p.cross)};
}
double quatCommutatorAngle(const Array4& a, const Array4& b) { return rot::quatCommutatorAngle(Q(a), Q(b)); }
OperationCountRows operationCounts() {
  OperationCountRows rows;
  const auto counted = rot::operationCounts();
  for (size_t i = 0; i < rows.size(); ++i) {
    const rot::OperationCountRow& r = counted[i];
    rows[i] = {r.operation, r.form, r.batch, r.count.multiplications, r.count.additions};
  }
  return rows;
}

Array4 lerp(const Array4& q0, const Array4& q1, double t) { return toArray(rot::lerp(Q(q0), Q(q1), t)); }
Array4 nlerp(const Array4& q0, const Array4& q1, double t) { return toArray(rot::nlerp(Q(q0), Q(q1), t)); }
Array4 slerp(const Array4& q0, const Array4& q1, double t, bool longWay) {
  return toArray(rot::slerp(Q(q0), Q(q1), t, longWay ? Path::Long : Path::Short));
}
Array4 slerpByPower(const Array4& q0, const Array4& q1, double t) {
  return toArray(rot::slerpByPower(Q(q0), Q(q1), t));
}
Array4 interpolate(const std::string& method, const Array4& q0, const Array4& q1, double t) {
  return toArray(rot::interpolate(parseInterpolationMethod(method), Q(q0), Q(q1), t));
}
Array4 slerpNaive(const Array4& q0, const Array4& q1, double t) {
  return toArray(rot::slerpNaive(Q(q0), Q(q1), t));
}
double dampedSlerpFactor(double k, double dt) { return rot::dampedSlerpFactor(k, dt); }

DriftJS compositionDrift(const Array3& axis, double stepAngle, int steps) {
  const DriftReport r = rot::compositionDrift(V(axis), stepAngle, steps);
  return {r.floatMatrixDefect,     r.doubleMatrixDefect,     r.floatQuatNormError,  r.doubleQuatNormError,
          r.floatMatrixAngleError, r.doubleMatrixAngleError, r.floatQuatAngleError, r.doubleQuatAngleError};
}
DualQuatJS dualQuatFromRotationTranslation(const Array4& q, const Array3& t) {
  return DJ(rot::dualQuatFromRotationTranslation(Q(q), V(t)));
}
Array3 dualQuatTranslation(const DualQuatJS& dq) { return toArray(rot::dualQuatTranslation(D(dq))); }
DualQuatJS dualQuatMultiply(const DualQuatJS& a, const DualQuatJS& b) {
  return DJ(rot::dualQuatMultiply(D(a), D(b)));
}
Array3 dualQuatTransformPoint(const DualQuatJS& dq, const Array3& p) {
  return toArray(rot::dualQuatTransformPoint(D(dq), V(p)));
}

// Reading a number typed by a person
NumberReadingJS readNumber(const std::string& text, const std::string& unit) {
  const NumberReading r = rot::readNumber(text, numberUnitFromName(unit));
  if (r.ok) return {true, r.value, "", "", -1};
  return {false, 0, readingErrorCode(r.error), r.fragment, r.at};
}

}  // namespace glue
