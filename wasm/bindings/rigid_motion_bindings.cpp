// Lesson 7's entries of the core (rigid motions, dual numbers, the dual-quaternion algebra, screws,
// ScLERP): plain arrays and objects in and out, converted by value as glue.cpp does, each call wrapped so
// that a C++ exception reaches JS as an Error with its message. Two entries take or give lists
// (linearBlendRigid, rigidInterpolationPath): Float64Arrays, wrapped by web/core/rigid-motion-functions.js.
#include <emscripten/bind.h>
#include <emscripten/val.h>

#include <exception>
#include <string>
#include <vector>

#include "glue.hpp"
#include "rot/dual_number.hpp"
#include "rot/dual_quaternion_algebra.hpp"
#include "rot/rigid_motion.hpp"

namespace {

using emscripten::val;
using glue::Array3;
using glue::Array4;
using glue::DualQuatJS;
using rot::Array16;
using Array2 = std::array<double, 2>;  // a dual number [a, b] = a + εb

struct RigidMotionJS {
  Array4 q;
  Array3 t;
};
struct DualQuatNormJS {
  double real, dual;
};
struct ScrewJS {
  double angle, slide;
  Array3 direction, moment, point;
  double pitch;
  bool pureTranslation;
};
struct LinearBlendRigidJS {
  Array16 matrix;
  double determinant, orthogonalityError;
};

rot::DualQuat D(const DualQuatJS& d) { return {rot::toQuat(d.real), rot::toQuat(d.dual)}; }
DualQuatJS DJ(const rot::DualQuat& d) { return {rot::toArray(d.real), rot::toArray(d.dual)}; }
rot::RigidMotion M(const RigidMotionJS& m) { return {rot::toQuat(m.q), rot::toVec3(m.t)}; }
RigidMotionJS MJ(const rot::RigidMotion& m) { return {rot::toArray(m.q), rot::toArray(m.t)}; }

Array16 rigidMotionMatrix(const Array4& q, const Array3& t) {
  return rot::rigidMotionMatrix(rot::toQuat(q), rot::toVec3(t));
}
RigidMotionJS rigidMotionFromMatrix(const Array16& m) { return MJ(rot::rigidMotionFromMatrix(m)); }
RigidMotionJS rigidMotionCompose(const RigidMotionJS& a, const RigidMotionJS& b) {
  return MJ(rot::rigidMotionCompose(M(a), M(b)));
}
RigidMotionJS rotationAboutPoint(const Array4& q, const Array3& c) {
  return MJ(rot::rotationAboutPoint(rot::toQuat(q), rot::toVec3(c)));
}
Array2 dualNumberProduct(const Array2& x, const Array2& y) {
  const rot::DualNumber r = rot::dualNumberProduct({x[0], x[1]}, {y[0], y[1]});
  return {r.real, r.dual};
}
Array2 dualNumberApply(const std::string& name, const Array2& x) {
  const rot::DualNumber r = rot::dualNumberApply(name, {x[0], x[1]});
  return {r.real, r.dual};
}
DualQuatJS dualQuatConjugate(const DualQuatJS& dq) { return DJ(rot::dualQuatConjugate(D(dq))); }
DualQuatJS dualQuatConjugateCombined(const DualQuatJS& dq) {
  return DJ(rot::dualQuatConjugateCombined(D(dq)));
}
DualQuatNormJS dualQuatNorm(const DualQuatJS& dq) {
  const rot::DualQuatNorm n = rot::dualQuatNorm(D(dq));
  return {n.real, n.dual};
}
DualQuatJS dualQuatNormalize(const DualQuatJS& dq) { return DJ(rot::dualQuatNormalize(D(dq))); }
Array16 dualQuatToMatrix(const DualQuatJS& dq) { return rot::dualQuatToMatrix(D(dq)); }
DualQuatJS dualQuatFromMatrix(const Array16& m) { return DJ(rot::dualQuatFromMatrix(m)); }
ScrewJS dualQuatScrew(const DualQuatJS& dq) {
  const rot::Screw s = rot::dualQuatScrew(D(dq));
  return {s.angle, s.slide,          rot::toArray(s.direction), rot::toArray(s.moment), rot::toArray(s.point),
          s.pitch, s.pureTranslation};
}
DualQuatJS dualQuatFromScrew(const ScrewJS& s) {
  return DJ(rot::dualQuatFromScrew({s.angle, s.slide, rot::toVec3(s.direction), rot::toVec3(s.moment),
                                    rot::toVec3(s.point), s.pitch, s.pureTranslation}));
}
DualQuatJS sclerp(const DualQuatJS& dq0, const DualQuatJS& dq1, double t) {
  return DJ(rot::sclerp(D(dq0), D(dq1), t));
}

std::vector<double> numbers(const val& array, const char* what) {
  if (!array.instanceof (val::global("Float64Array")))
    throw rot::InvalidInput(std::string(what) + " must be a Float64Array");
  return emscripten::convertJSArrayToNumberVector<double>(array);
}

/// motions: 7 numbers each (q w x y z, t x y z); weights: one each.
LinearBlendRigidJS linearBlendRigid(const val& motions, const val& weights) {
  const std::vector<double> m = numbers(motions, "motions");
  if (m.size() % 7 != 0) throw rot::InvalidInput("motions must hold 7 numbers per motion (q then t)");
  std::vector<rot::RigidMotion> list(m.size() / 7);
  for (size_t i = 0; i < list.size(); ++i)
    list[i] = {rot::quat(m[7 * i], m[7 * i + 1], m[7 * i + 2], m[7 * i + 3]),
               rot::Vec3(m[7 * i + 4], m[7 * i + 5], m[7 * i + 6])};
  const rot::LinearBlendRigid b = rot::linearBlendRigid(list, numbers(weights, "weights"));
  return {b.matrix, b.determinant, b.orthogonalityError};
}

std::vector<double> pathNumbers;  // kept until the next call; the facade copies it at once

/// quats 4n | translations 3n.
val rigidInterpolationPath(const std::string& method, const DualQuatJS& dq0, const DualQuatJS& dq1, int n) {
  const rot::RigidInterpolationPath path =
      rot::rigidInterpolationPath(rot::parseRigidPathMethod(method), D(dq0), D(dq1), n);
  pathNumbers.clear();
  for (const rot::Quat& q : path.quats) pathNumbers.insert(pathNumbers.end(), {q.w, q.x, q.y, q.z});
  for (const rot::Vec3& t : path.translations) pathNumbers.insert(pathNumbers.end(), {t.x, t.y, t.z});
  return val(emscripten::typed_memory_view(pathNumbers.size(), pathNumbers.data()));
}

template <auto Fn>
struct Guarded;

template <typename R, typename... Args, R (*Fn)(Args...)>
struct Guarded<Fn> {
  static R call(Args... args) {
    try {
      return Fn(args...);
    } catch (const std::exception& e) {
      val::global("Error").new_(std::string(e.what())).throw_();
    }
  }
};

}  // namespace

#define BIND_RIGID(name) emscripten::function(#name, &Guarded<&name>::call)

EMSCRIPTEN_BINDINGS(rigid_motion) {
  using namespace emscripten;
  {
    auto a16 = value_array<Array16>("Array16");
    a16.element(emscripten::index<0>())
        .element(emscripten::index<1>())
        .element(emscripten::index<2>())
        .element(emscripten::index<3>());
    a16.element(emscripten::index<4>())
        .element(emscripten::index<5>())
        .element(emscripten::index<6>())
        .element(emscripten::index<7>());
    a16.element(emscripten::index<8>())
        .element(emscripten::index<9>())
        .element(emscripten::index<10>())
        .element(emscripten::index<11>());
    a16.element(emscripten::index<12>())
        .element(emscripten::index<13>())
        .element(emscripten::index<14>())
        .element(emscripten::index<15>());
  }
  value_array<Array2>("DualNumber").element(emscripten::index<0>()).element(emscripten::index<1>());
  value_object<RigidMotionJS>("RigidMotion").field("q", &RigidMotionJS::q).field("t", &RigidMotionJS::t);
  value_object<DualQuatNormJS>("DualQuatNorm")
      .field("real", &DualQuatNormJS::real)
      .field("dual", &DualQuatNormJS::dual);
  value_object<ScrewJS>("Screw")
      .field("angle", &ScrewJS::angle)
      .field("slide", &ScrewJS::slide)
      .field("direction", &ScrewJS::direction)
      .field("moment", &ScrewJS::moment)
      .field("point", &ScrewJS::point)
      .field("pitch", &ScrewJS::pitch)
      .field("pureTranslation", &ScrewJS::pureTranslation);
  value_object<LinearBlendRigidJS>("LinearBlendRigid")
      .field("matrix", &LinearBlendRigidJS::matrix)
      .field("determinant", &LinearBlendRigidJS::determinant)
      .field("orthogonalityError", &LinearBlendRigidJS::orthogonalityError);

  BIND_RIGID(rigidMotionMatrix);
  BIND_RIGID(rigidMotionFromMatrix);
  BIND_RIGID(rigidMotionCompose);
  BIND_RIGID(rotationAboutPoint);
  BIND_RIGID(dualNumberProduct);
  BIND_RIGID(dualNumberApply);
  BIND_RIGID(dualQuatConjugate);
  BIND_RIGID(dualQuatConjugateCombined);
  BIND_RIGID(dualQuatNorm);
  BIND_RIGID(dualQuatNormalize);
  BIND_RIGID(dualQuatToMatrix);
  BIND_RIGID(dualQuatFromMatrix);
  BIND_RIGID(dualQuatScrew);
  BIND_RIGID(dualQuatFromScrew);
  BIND_RIGID(sclerp);
  function("batch_linearBlendRigid", &Guarded<&linearBlendRigid>::call);
  function("batch_rigidInterpolationPath", &Guarded<&rigidInterpolationPath>::call);
}
