// Conversion glue between the JS boundary's plain values (arrays of 3, 4, 9 numbers; strings) and
// the core's GLM types. Every function here is one core call with its arguments converted; the
// binding table (bindings.cpp) exposes them as they are.
#pragma once

#include <array>
#include <string>

#include "rot/rot.hpp"

namespace glue {

using rot::Array3;
using rot::Array4;
using rot::Array9;

struct NumberReadingJS {
  bool ok;
  double value;          // 0 when refused
  std::string code;      // "" when read, else rot::readingErrorCode's
  std::string fragment;  // what the refusal is about ("45" of "2 45"), "" for the text as a whole
  int at;                // its position in characters, -1 for the text as a whole
};
struct RotationDefectJS {
  double orthogonality;
  double determinant;
  bool isRotation;
};
struct AxisAngleJS {
  Array3 axis;
  double angle;
};
struct RodriguesPartsJS {
  Array3 along, across, turned, image;
};
struct RodriguesTermsJS {
  Array9 cross, crossSquared, sinTerm, cosTerm, matrix;
};
struct AxisAngleByTraceJS {
  double angle;
  Array3 axis;
  bool axisDefined;
};
struct EulerJS {
  Array3 angles;
  Array3 alternative;
  bool gimbalLock;
};
struct EulerReadingJS {
  std::string sequence;
  std::string kind;
  Array3 angles;
};
struct LockFamilyMemberJS {
  Array3 angles;
  std::string relation;  // "sum" or "difference"
  double error;
};
using SequenceList = std::array<std::string, 12>;
struct DualQuatJS {
  Array4 real;
  Array4 dual;
};
struct QuatProductPartsJS {
  double scalar;
  Array3 sym, cross;
};
struct OperationCountRowJS {
  std::string operation, form, batch;
  int multiplications, additions;
};
using OperationCountRows = std::array<OperationCountRowJS, 5>;
struct DriftJS {
  double floatMatrixDefect, doubleMatrixDefect;
  double floatQuatNormError, doubleQuatNormError;
  double floatMatrixAngleError, doubleMatrixAngleError;
  double floatQuatAngleError, doubleQuatAngleError;
};

std::string version();

// Matrices
Array9 rotationX(double angle);
Array9 rotationY(double angle);
Array9 rotationZ(double angle);
Array9 matrixFromFrameAxes(const Array3& i1, const Array3& j1, const Array3& k1);
Array9 matMul(const Array9& a, const Array9& b);
Array3 matApply(const Array9& m, const Array3& v);
Array9 matTranspose(const Array9& m);
double matDeterminant(const Array9& m);
RotationDefectJS rotationDefect(const Array9& m, double tolerance);
Array9 nearestRotation(const Array9& m);
Array9 slideNormalization(const Array9& m);
Array9 crossMatrix(const Array3& u);

// Euler angles
Array9 matrixFromEuler(const std::string& seq, const std::string& kind, const Array3& angles);
EulerJS eulerFromMatrix(const std::string& seq, const std::string& kind, const Array9& m);
Array4 quatFromEuler(const std::string& seq, const std::string& kind, const Array3& angles);
EulerJS eulerFromQuat(const std::string& seq, const std::string& kind, const Array4& q);
double wrapAngle(double a);
SequenceList eulerSequences();
EulerReadingJS otherReading(const std::string& seq, const std::string& kind, const Array3& angles);
Array9 eulerPartialProduct(const std::string& seq, const std::string& kind, const Array3& angles,
                           double progress);
Array3 eulerStepAxis(const std::string& seq, const std::string& kind, const Array3& angles, int index);
LockFamilyMemberJS eulerLockFamilyMember(const std::string& seq, const std::string& kind, const Array9& m,
                                         const Array3& lockAngles, double free);

// Axis–angle and vectors
Array9 matrixFromAxisAngle(const Array3& axis, double angle);
AxisAngleJS axisAngleFromMatrix(const Array9& m);
RodriguesPartsJS rodriguesParts(const Array3& axis, double angle, const Array3& v);
RodriguesTermsJS rodriguesTerms(const Array3& axis, double angle);
AxisAngleByTraceJS axisAngleByTrace(const Array9& m);
AxisAngleJS axisAngleByAtan2(const Array9& m);
Array9 matrixFromRotationVector(const Array3& v);
Array3 rotationVectorFromMatrix(const Array9& m);
Array4 quatFromRotationVector(const Array3& v);
Array3 rotationVectorFromQuat(const Array4& q);
Array3 gibbsVectorFromQuat(const Array4& q);
Array4 quatFromGibbsVector(const Array3& g);
Array3 mrpFromQuat(const Array4& q);
Array4 quatFromMrp(const Array3& p);

// Quaternions
Array4 quatAdd(const Array4& a, const Array4& b);
Array4 quatMultiply(const Array4& a, const Array4& b);
Array4 quatConjugate(const Array4& q);
double quatNorm(const Array4& q);
Array4 quatInverse(const Array4& q);
Array4 quatNormalize(const Array4& q);
Array4 quatExp(const Array4& q);
Array4 quatLog(const Array4& q);
Array4 quatPow(const Array4& q, double t);
Array4 quatFromAxisAngle(const Array3& axis, double angle);
AxisAngleJS axisAngleFromQuat(const Array4& q);
Array9 matrixFromQuat(const Array4& q);
Array4 quatFromMatrix(const Array9& m);
Array3 quatRotate(const Array4& q, const Array3& p);
Array3 rotateAboutPoint(const Array4& q, const Array3& c, const Array3& p);
Array4 quatCanonical(const Array4& q);
double geodesicAngle(const Array4& a, const Array4& b);
Array4 quatShortestArc(const Array3& a, const Array3& b, const Array3& fallbackAxis);
double geodesicAngleMatrices(const Array9& a, const Array9& b);
bool isUnitQuat(const Array4& q, double tolerance);

// The space of rotations (rot/rotation_space.hpp)
Array3 stereographicFromQuat(const Array4& q);
Array4 quatFromStereographic(const Array3& p);
double angleFromQuatByAcos(const Array4& q);
double angleFromQuatByAtan2(const Array4& q);

// Lesson 5: the slides' readings of a quaternion, right and wrong (rot/quaternion_readings.hpp), and the
// cost table's counts (rot/operation_costs.hpp)
Array4 quatFromMatrixBySlide(const Array9& m);
Array4 quatFromMatrixByTrace(const Array9& m);
std::string quatFromMatrixBranch(const Array9& m);
double angleFromQuatBySlide(const Array4& q);
QuatProductPartsJS quatProductParts(const Array4& a, const Array4& b);
double quatCommutatorAngle(const Array4& a, const Array4& b);
OperationCountRows operationCounts();

// Interpolation
Array4 lerp(const Array4& q0, const Array4& q1, double t);
Array4 nlerp(const Array4& q0, const Array4& q1, double t);
Array4 slerp(const Array4& q0, const Array4& q1, double t, bool longWay);
Array4 slerpByPower(const Array4& q0, const Array4& q1, double t);
Array4 interpolate(const std::string& method, const Array4& q0, const Array4& q1, double t);
Array4 slerpNaive(const Array4& q0, const Array4& q1, double t);
double dampedSlerpFactor(double k, double dt);

// Drift, dual quaternions
DriftJS compositionDrift(const Array3& axis, double stepAngle, int steps);
DualQuatJS dualQuatFromRotationTranslation(const Array4& q, const Array3& t);
Array3 dualQuatTranslation(const DualQuatJS& dq);
DualQuatJS dualQuatMultiply(const DualQuatJS& a, const DualQuatJS& b);
Array3 dualQuatTransformPoint(const DualQuatJS& dq, const Array3& p);

// Reading a number typed by a person (rot/number_reader.hpp); unit "plain", "degrees" or "radians"
NumberReadingJS readNumber(const std::string& text, const std::string& unit);

}  // namespace glue
