// The binding table, and nothing else: every entry is a glue or batch function wrapped by
// Guarded, which turns a C++ exception into a JS Error carrying its message, so bad input never
// aborts the module and callers get `err.message` instead of a bare pointer.
#include <emscripten/bind.h>
#include <emscripten/val.h>

#include <exception>
#include <string>

#include "batch.hpp"
#include "glue.hpp"

namespace {

// Out of line: each wrapper's catch block is then one call, the same bytes in every wrapper (which gzip
// folds).
[[noreturn]] __attribute__((noinline)) void throwAsJsError(const std::exception& e) {
  emscripten::val::global("Error").new_(std::string(e.what())).throw_();
}

template <auto Fn>
struct Guarded;

template <typename R, typename... Args, R (*Fn)(Args...)>
struct Guarded<Fn> {
  static R call(Args... args) {
    try {
      return Fn(args...);
    } catch (const std::exception& e) {
      throwAsJsError(e);
    }
  }
};

}  // namespace

#define BIND(name) emscripten::function(#name, &Guarded<&glue::name>::call)
#define BIND_BATCH(name) emscripten::function("batch_" #name, &Guarded<&batch::name>::call)

EMSCRIPTEN_BINDINGS(rotcore) {
  using namespace emscripten;
  using glue::Array3;
  using glue::Array4;
  using glue::Array9;

  value_array<Array3>("Array3")
      .element(emscripten::index<0>())
      .element(emscripten::index<1>())
      .element(emscripten::index<2>());
  value_array<Array4>("Array4")
      .element(emscripten::index<0>())
      .element(emscripten::index<1>())
      .element(emscripten::index<2>())
      .element(emscripten::index<3>());
  {
    auto a9 = value_array<Array9>("Array9");
    a9.element(emscripten::index<0>()).element(emscripten::index<1>()).element(emscripten::index<2>());
    a9.element(emscripten::index<3>()).element(emscripten::index<4>()).element(emscripten::index<5>());
    a9.element(emscripten::index<6>()).element(emscripten::index<7>()).element(emscripten::index<8>());
  }
  {
    auto names = value_array<glue::SequenceList>("EulerSequenceList");
    names.element(emscripten::index<0>()).element(emscripten::index<1>()).element(emscripten::index<2>());
    names.element(emscripten::index<3>()).element(emscripten::index<4>()).element(emscripten::index<5>());
    names.element(emscripten::index<6>()).element(emscripten::index<7>()).element(emscripten::index<8>());
    names.element(emscripten::index<9>()).element(emscripten::index<10>()).element(emscripten::index<11>());
  }
  value_object<glue::EulerReadingJS>("EulerReading")
      .field("sequence", &glue::EulerReadingJS::sequence)
      .field("kind", &glue::EulerReadingJS::kind)
      .field("angles", &glue::EulerReadingJS::angles);
  value_object<glue::LockFamilyMemberJS>("LockFamilyMember")
      .field("angles", &glue::LockFamilyMemberJS::angles)
      .field("relation", &glue::LockFamilyMemberJS::relation)
      .field("error", &glue::LockFamilyMemberJS::error);
  value_object<glue::RotationDefectJS>("RotationDefect")
      .field("orthogonality", &glue::RotationDefectJS::orthogonality)
      .field("determinant", &glue::RotationDefectJS::determinant)
      .field("isRotation", &glue::RotationDefectJS::isRotation);
  value_object<glue::AxisAngleJS>("AxisAngle")
      .field("axis", &glue::AxisAngleJS::axis)
      .field("angle", &glue::AxisAngleJS::angle);
  value_object<glue::RodriguesPartsJS>("RodriguesParts")
      .field("along", &glue::RodriguesPartsJS::along)
      .field("across", &glue::RodriguesPartsJS::across)
      .field("turned", &glue::RodriguesPartsJS::turned)
      .field("image", &glue::RodriguesPartsJS::image);
  value_object<glue::RodriguesTermsJS>("RodriguesTerms")
      .field("cross", &glue::RodriguesTermsJS::cross)
      .field("crossSquared", &glue::RodriguesTermsJS::crossSquared)
      .field("sinTerm", &glue::RodriguesTermsJS::sinTerm)
      .field("cosTerm", &glue::RodriguesTermsJS::cosTerm)
      .field("matrix", &glue::RodriguesTermsJS::matrix);
  value_object<glue::AxisAngleByTraceJS>("AxisAngleByTrace")
      .field("angle", &glue::AxisAngleByTraceJS::angle)
      .field("axis", &glue::AxisAngleByTraceJS::axis)
      .field("axisDefined", &glue::AxisAngleByTraceJS::axisDefined);
  value_object<glue::EulerJS>("EulerAngles")
      .field("angles", &glue::EulerJS::angles)
      .field("alternative", &glue::EulerJS::alternative)
      .field("gimbalLock", &glue::EulerJS::gimbalLock);
  value_object<glue::DualQuatJS>("DualQuat")
      .field("real", &glue::DualQuatJS::real)
      .field("dual", &glue::DualQuatJS::dual);
  value_object<glue::NumberReadingJS>("NumberReading")
      .field("ok", &glue::NumberReadingJS::ok)
      .field("value", &glue::NumberReadingJS::value)
      .field("code", &glue::NumberReadingJS::code)
      .field("fragment", &glue::NumberReadingJS::fragment)
      .field("at", &glue::NumberReadingJS::at);
  value_object<glue::QuatProductPartsJS>("QuatProductParts")
      .field("scalar", &glue::QuatProductPartsJS::scalar)
      .field("sym", &glue::QuatProductPartsJS::sym)
      .field("cross", &glue::QuatProductPartsJS::cross);
  value_object<glue::OperationCountRowJS>("OperationCountRow")
      .field("operation", &glue::OperationCountRowJS::operation)
      .field("form", &glue::OperationCountRowJS::form)
      .field("batch", &glue::OperationCountRowJS::batch)
      .field("multiplications", &glue::OperationCountRowJS::multiplications)
      .field("additions", &glue::OperationCountRowJS::additions);
  {
    auto rows = value_array<glue::OperationCountRows>("OperationCountRows");
    rows.element(emscripten::index<0>()).element(emscripten::index<1>()).element(emscripten::index<2>());
    rows.element(emscripten::index<3>()).element(emscripten::index<4>());
  }
  value_object<glue::DriftJS>("DriftReport")
      .field("floatMatrixDefect", &glue::DriftJS::floatMatrixDefect)
      .field("doubleMatrixDefect", &glue::DriftJS::doubleMatrixDefect)
      .field("floatQuatNormError", &glue::DriftJS::floatQuatNormError)
      .field("doubleQuatNormError", &glue::DriftJS::doubleQuatNormError)
      .field("floatMatrixAngleError", &glue::DriftJS::floatMatrixAngleError)
      .field("doubleMatrixAngleError", &glue::DriftJS::doubleMatrixAngleError)
      .field("floatQuatAngleError", &glue::DriftJS::floatQuatAngleError)
      .field("doubleQuatAngleError", &glue::DriftJS::doubleQuatAngleError);

  BIND(version);
  BIND(rotationX);
  BIND(rotationY);
  BIND(rotationZ);
  BIND(matrixFromFrameAxes);
  BIND(matMul);
  BIND(matApply);
  BIND(matTranspose);
  BIND(matDeterminant);
  BIND(rotationDefect);
  BIND(nearestRotation);
  BIND(slideNormalization);
  BIND(crossMatrix);
  BIND(matrixFromEuler);
  BIND(eulerFromMatrix);
  BIND(quatFromEuler);
  BIND(eulerFromQuat);
  BIND(wrapAngle);
  BIND(eulerSequences);
  BIND(otherReading);
  BIND(eulerPartialProduct);
  BIND(eulerStepAxis);
  BIND(eulerLockFamilyMember);
  BIND(matrixFromAxisAngle);
  BIND(axisAngleFromMatrix);
  BIND(rodriguesParts);
  BIND(rodriguesTerms);
  BIND(axisAngleByTrace);
  BIND(axisAngleByAtan2);
  BIND(matrixFromRotationVector);
  BIND(rotationVectorFromMatrix);
  BIND(quatFromRotationVector);
  BIND(rotationVectorFromQuat);
  BIND(gibbsVectorFromQuat);
  BIND(quatFromGibbsVector);
  BIND(mrpFromQuat);
  BIND(quatFromMrp);
  BIND(quatAdd);
  BIND(quatMultiply);
  BIND(quatConjugate);
  BIND(quatNorm);
  BIND(quatInverse);
  BIND(quatNormalize);
  BIND(quatExp);
  BIND(quatLog);
  BIND(quatPow);
  BIND(quatFromAxisAngle);
  BIND(axisAngleFromQuat);
  BIND(matrixFromQuat);
  BIND(quatFromMatrix);
  BIND(quatRotate);
  BIND(rotateAboutPoint);
  BIND(quatCanonical);
  BIND(geodesicAngle);
  BIND(geodesicAngleMatrices);
  BIND(quatShortestArc);
  BIND(isUnitQuat);
  BIND(stereographicFromQuat);
  BIND(quatFromStereographic);
  BIND(angleFromQuatByAcos);
  BIND(angleFromQuatByAtan2);
  // Lesson 5
  BIND(quatFromMatrixBySlide);
  BIND(quatFromMatrixByTrace);
  BIND(quatFromMatrixBranch);
  BIND(angleFromQuatBySlide);
  BIND(quatProductParts);
  BIND(quatCommutatorAngle);
  BIND(operationCounts);
  BIND(lerp);
  BIND(nlerp);
  BIND(slerp);
  BIND(slerpByPower);
  BIND(interpolate);
  BIND(slerpNaive);
  BIND(dampedSlerpFactor);
  BIND(compositionDrift);
  BIND(dualQuatFromRotationTranslation);
  BIND(dualQuatTranslation);
  BIND(dualQuatMultiply);
  BIND(dualQuatTransformPoint);
  // Reading a number typed by a person
  BIND(readNumber);

  BIND_BATCH(quatMultiply);
  BIND_BATCH(matrixFromQuat);
  BIND_BATCH(quatFromMatrix);
  BIND_BATCH(matrixFromEuler);
  BIND_BATCH(slerp);
  BIND_BATCH(quatRotate);
  BIND_BATCH(stereographicFromQuats);
  BIND_BATCH(randomQuatsUniform);
  BIND_BATCH(randomQuatsEulerUniform);
  BIND_BATCH(angularSpeedAlong);
  BIND_BATCH(dualQuatBlend);
  BIND_BATCH(interpolationPath);
  BIND_BATCH(alignKeySigns);
  BIND_BATCH(squadControlPoints);
  BIND_BATCH(squad);
  BIND_BATCH(piecewiseSlerp);
  BIND_BATCH(keyframePath);
  BIND_BATCH(keyframeAngularVelocity);
  BIND_BATCH(turnTowards);
  BIND_BATCH(matMul);
  BIND_BATCH(matApply);
  BIND_BATCH(compositionDriftFloat);
}
