// Fuzz target: every checked function of the core's API, as JS calls it (the glue of the bindings),
// and the checked batches, over arbitrary doubles. What must hold for each call:
//  - it returns or throws rot::InvalidInput with a message; any other exception is a bug (libFuzzer
//    reports the uncaught exception);
//  - a NaN or ±∞ among its numbers, or a name it does not know, is refused;
//  - what it returns is finite, and where it is a rotation (a matrix, a unit quaternion, an axis), a
//    rotation within kRotationTolerance (fuzz_support.hpp);
//  - a checked batch gives the single-item function's bits, or refuses what the single item refuses.
#include <cstring>
#include <functional>

#include "fuzz_support.hpp"
#include "glue.hpp"
#include "rot/batch.hpp"
#include "rot/dual_quaternion.hpp"
#include "rot/interpolation.hpp"

namespace {

using namespace fuzz;

const std::vector<std::string> kSequences = {"XYX", "XZX", "YXY", "YZY", "ZXZ", "ZYZ",
                                             "XYZ", "XZY", "YXZ", "YZX", "ZXY", "zyx"};
const std::vector<std::string> kKinds = {"intrinsic", "extrinsic"};
const std::vector<std::string> kMethods = {"lerp", "nlerp", "slerp", "slerpByPower"};

// Runs one call: `body` calls the function and checks its result. A refusal must be an InvalidInput
// with a message; an acceptance of a non-finite number or an unknown name is a bug.
void check(const char* function, const Inputs& in, const std::function<void()>& body) {
  try {
    body();
  } catch (const rot::InvalidInput& e) {
    if (std::string(e.what()).empty()) fail(function, "refused with an empty message");
    return;
  }
  if (in.nonFinite) fail(function, "accepted a number that is not finite");
  if (in.badName) fail(function, "accepted a name it does not know");
}

// A step count, an index, a sample count: mostly small, sometimes far out of range.
int count(Inputs& in, int low, int high) {
  FuzzedDataProvider& p = in.provider();
  const uint8_t mode = p.ConsumeIntegral<uint8_t>();
  if (mode < 8) return p.ConsumeIntegral<int>();
  return p.ConsumeIntegralInRange<int>(low, high);
}

glue::DualQuatJS dualQuat(Inputs& in) {
  // Mostly a unit dual quaternion (rotation, then translation), else eight numbers.
  if (in.provider().ConsumeBool()) {
    const bool nonFiniteBefore = in.nonFinite;
    const Array4 q = in.quat();
    const Array3 t = in.vec();
    try {
      return glue::dualQuatFromRotationTranslation(q, t);
    } catch (const rot::InvalidInput&) {
      in.nonFinite = nonFiniteBefore;  // replaced by the identity: those numbers are not passed on
      return {{1, 0, 0, 0}, {0, 0, 0, 0}};
    }
  }
  return {in.quat(), in.quat()};
}

void requireSameBits(const char* function, const std::vector<double>& batch,
                     const std::vector<double>& single) {
  for (size_t k = 0; k < batch.size(); ++k)
    if (std::memcmp(&batch[k], &single[k], sizeof(double)) != 0)
      fail(function, "batch and single-item results differ at " + std::to_string(k));
}

// A checked batch of n items against the single-item function on each: same refusal, same bits.
void batchCase(Inputs& in) {
  FuzzedDataProvider& p = in.provider();
  const int which = p.ConsumeIntegralInRange(0, 5);
  const int n = p.ConsumeIntegralInRange(0, 6);
  std::vector<double> a, b, t, expected;
  const std::string seq = in.name(kSequences), kind = in.name(kKinds);
  bool singleRefused = false;
  for (int k = 0; k < n; ++k) {
    try {
      switch (which) {
        case 0: {
          const Array4 x = in.quat(), y = in.quat();
          a.insert(a.end(), x.begin(), x.end());
          b.insert(b.end(), y.begin(), y.end());
          const Array4 r = glue::quatMultiply(x, y);
          expected.insert(expected.end(), r.begin(), r.end());
          break;
        }
        case 1: {
          const Array4 x = in.quat();
          a.insert(a.end(), x.begin(), x.end());
          const Array9 r = glue::matrixFromQuat(x);
          expected.insert(expected.end(), r.begin(), r.end());
          break;
        }
        case 2: {
          const Array9 x = in.matrix();
          a.insert(a.end(), x.begin(), x.end());
          const Array4 r = glue::quatFromMatrix(x);
          expected.insert(expected.end(), r.begin(), r.end());
          break;
        }
        case 3: {
          const Array3 x = in.vec();
          a.insert(a.end(), x.begin(), x.end());
          const Array9 r = glue::matrixFromEuler(seq, kind, x);
          expected.insert(expected.end(), r.begin(), r.end());
          break;
        }
        case 4: {
          const Array4 x = in.quat(), y = in.quat();
          const double s = in.number();
          a.insert(a.end(), x.begin(), x.end());
          b.insert(b.end(), y.begin(), y.end());
          t.push_back(s);
          const Array4 r = glue::slerp(x, y, s, false);
          expected.insert(expected.end(), r.begin(), r.end());
          break;
        }
        default: {
          const Array4 x = in.quat();
          const Array3 v = in.vec();
          a.insert(a.end(), x.begin(), x.end());
          b.insert(b.end(), v.begin(), v.end());
          const Array3 r = glue::quatRotate(x, v);
          expected.insert(expected.end(), r.begin(), r.end());
          break;
        }
      }
    } catch (const rot::InvalidInput&) {
      singleRefused = true;
      break;
    }
  }
  if (singleRefused) return;  // the items drawn after the refusal are missing: nothing to compare
  if (which == 3 && n == 0) {
    // No item: no single call has checked the names.
    try {
      rot::parseEulerSequence(seq);
      rot::parseEulerKind(kind);
    } catch (const rot::InvalidInput&) {
      return;
    }
  }
  static const char* names[] = {"batch quatMultiply",    "batch matrixFromQuat", "batch quatFromMatrix",
                                "batch matrixFromEuler", "batch slerp",          "batch quatRotate"};
  const size_t width[] = {4, 9, 4, 9, 4, 3};
  std::vector<double> out(static_cast<size_t>(n) * width[which] + 1);
  try {
    switch (which) {
      case 0:
        rot::batch::quatMultiply(a.data(), b.data(), out.data(), n);
        break;
      case 1:
        rot::batch::matrixFromQuat(a.data(), out.data(), n);
        break;
      case 2:
        rot::batch::quatFromMatrix(a.data(), out.data(), n);
        break;
      case 3:
        rot::batch::matrixFromEuler(seq, kind, a.data(), out.data(), n);
        break;
      case 4:
        rot::batch::slerp(a.data(), b.data(), t.data(), out.data(), n);
        break;
      default:
        rot::batch::quatRotate(a.data(), b.data(), out.data(), n);
        break;
    }
  } catch (const rot::InvalidInput& e) {
    fail(names[which], std::string("refused what every single item accepted: ") + e.what());
  }
  out.pop_back();
  requireSameBits(names[which], out, expected);
}

void oneCall(Inputs& in) {
  FuzzedDataProvider& p = in.provider();
  switch (p.ConsumeIntegralInRange(0, 63)) {
    case 0: {
      const double a = in.number();
      check("rotationX", in, [&] { requireRotationResult("rotationX", glue::rotationX(a)); });
      break;
    }
    case 1: {
      const double a = in.number();
      check("rotationY", in, [&] { requireRotationResult("rotationY", glue::rotationY(a)); });
      break;
    }
    case 2: {
      const double a = in.number();
      check("rotationZ", in, [&] { requireRotationResult("rotationZ", glue::rotationZ(a)); });
      break;
    }
    case 3: {
      const Array9 m = in.matrix();
      const Array3 i{m[0], m[3], m[6]}, j{m[1], m[4], m[7]}, k{m[2], m[5], m[8]};
      // Any three axes make a frame matrix (a left-handed or skewed frame too: lesson 1 builds them), so the
      // property is a finite result, not a rotation.
      check("matrixFromFrameAxes", in,
            [&] { requireFiniteResult("matrixFromFrameAxes", glue::matrixFromFrameAxes(i, j, k)); });
      break;
    }
    case 4: {
      const Array9 a = in.matrix(), b = in.matrix();
      check("matMul", in, [&] { requireFiniteResult("matMul", glue::matMul(a, b)); });
      break;
    }
    case 5: {
      const Array9 m = in.matrix();
      const Array3 v = in.vec();
      check("matApply", in, [&] { requireFiniteResult("matApply", glue::matApply(m, v)); });
      break;
    }
    case 6: {
      const Array9 m = in.matrix();
      check("matTranspose", in, [&] { requireFiniteResult("matTranspose", glue::matTranspose(m)); });
      break;
    }
    case 7: {
      const Array9 m = in.matrix();
      check("matDeterminant", in, [&] { requireFiniteResult("matDeterminant", glue::matDeterminant(m)); });
      break;
    }
    case 8: {
      const Array9 m = in.matrix();
      const double tol = in.number();
      check("rotationDefect", in, [&] {
        const glue::RotationDefectJS d = glue::rotationDefect(m, tol);
        requireFiniteResult("rotationDefect", std::array<double, 2>{d.orthogonality, d.determinant});
      });
      break;
    }
    case 9: {
      const Array9 m = in.matrix();
      check("nearestRotation", in,
            [&] { requireRotationResult("nearestRotation", glue::nearestRotation(m)); });
      break;
    }
    case 10: {
      const Array9 m = in.matrix();
      // The slide's R(RᵀR)^(1/2) is the erratum the lessons show: it is not a rotation, only finite.
      check("slideNormalization", in,
            [&] { requireFiniteResult("slideNormalization", glue::slideNormalization(m)); });
      break;
    }
    case 11: {
      const Array3 u = in.vec();
      check("crossMatrix", in, [&] { requireFiniteResult("crossMatrix", glue::crossMatrix(u)); });
      break;
    }
    case 12: {
      const std::string seq = in.name(kSequences), kind = in.name(kKinds);
      const Array3 a = in.vec();
      check("matrixFromEuler", in,
            [&] { requireRotationResult("matrixFromEuler", glue::matrixFromEuler(seq, kind, a)); });
      break;
    }
    case 13: {
      const std::string seq = in.name(kSequences), kind = in.name(kKinds);
      const Array9 m = in.matrix();
      check("eulerFromMatrix", in, [&] {
        const glue::EulerJS e = glue::eulerFromMatrix(seq, kind, m);
        requireFiniteResult("eulerFromMatrix", e.angles);
        requireFiniteResult("eulerFromMatrix", e.alternative);
      });
      break;
    }
    case 14: {
      const std::string seq = in.name(kSequences), kind = in.name(kKinds);
      const Array3 a = in.vec();
      check("quatFromEuler", in,
            [&] { requireUnitResult("quatFromEuler", glue::quatFromEuler(seq, kind, a)); });
      break;
    }
    case 15: {
      const std::string seq = in.name(kSequences), kind = in.name(kKinds);
      const Array4 q = in.quat();
      check("eulerFromQuat", in, [&] {
        const glue::EulerJS e = glue::eulerFromQuat(seq, kind, q);
        requireFiniteResult("eulerFromQuat", e.angles);
        requireFiniteResult("eulerFromQuat", e.alternative);
      });
      break;
    }
    case 16: {
      const double a = in.number();
      check("wrapAngle", in, [&] {
        const double w = glue::wrapAngle(a);
        requireFiniteResult("wrapAngle", w);
        if (!(w > -rot::kPi - 1e-12 && w <= rot::kPi + 1e-12)) fail("wrapAngle", "result outside (−π, π]");
      });
      break;
    }
    case 17: {
      const std::string seq = in.name(kSequences), kind = in.name(kKinds);
      const Array3 a = in.vec();
      check("otherReading", in,
            [&] { requireFiniteResult("otherReading", glue::otherReading(seq, kind, a).angles); });
      break;
    }
    case 18: {
      const std::string seq = in.name(kSequences), kind = in.name(kKinds);
      const Array3 a = in.vec();
      const double progress = in.number();
      check("eulerPartialProduct", in, [&] {
        requireRotationResult("eulerPartialProduct", glue::eulerPartialProduct(seq, kind, a, progress));
      });
      break;
    }
    case 19: {
      const std::string seq = in.name(kSequences), kind = in.name(kKinds);
      const Array3 a = in.vec();
      const int index = count(in, -1, 3);
      check("eulerStepAxis", in,
            [&] { requireUnitResult("eulerStepAxis", glue::eulerStepAxis(seq, kind, a, index)); });
      break;
    }
    case 20: {
      const std::string seq = in.name(kSequences), kind = in.name(kKinds);
      const Array9 m = in.matrix();
      const Array3 lock = in.vec();
      const double free = in.number();
      check("eulerLockFamilyMember", in, [&] {
        const glue::LockFamilyMemberJS r = glue::eulerLockFamilyMember(seq, kind, m, lock, free);
        requireFiniteResult("eulerLockFamilyMember", r.angles);
        requireFiniteResult("eulerLockFamilyMember", r.error);
      });
      break;
    }
    case 21: {
      const Array3 u = in.vec();
      const double a = in.number();
      check("matrixFromAxisAngle", in,
            [&] { requireRotationResult("matrixFromAxisAngle", glue::matrixFromAxisAngle(u, a)); });
      break;
    }
    case 22: {
      const Array9 m = in.matrix();
      check("axisAngleFromMatrix", in, [&] {
        const glue::AxisAngleJS r = glue::axisAngleFromMatrix(m);
        requireUnitResult("axisAngleFromMatrix", r.axis);
        requireFiniteResult("axisAngleFromMatrix", r.angle);
      });
      break;
    }
    case 23: {
      const Array3 u = in.vec(), v = in.vec();
      const double a = in.number();
      check("rodriguesParts", in, [&] {
        const glue::RodriguesPartsJS r = glue::rodriguesParts(u, a, v);
        for (const Array3& x : {r.along, r.across, r.turned, r.image})
          requireFiniteResult("rodriguesParts", x);
      });
      break;
    }
    case 24: {
      const Array3 u = in.vec();
      const double a = in.number();
      check("rodriguesTerms", in, [&] {
        const glue::RodriguesTermsJS r = glue::rodriguesTerms(u, a);
        for (const Array9& x : {r.cross, r.crossSquared, r.sinTerm, r.cosTerm})
          requireFiniteResult("rodriguesTerms", x);
        requireRotationResult("rodriguesTerms", r.matrix);
      });
      break;
    }
    case 25: {
      const Array9 m = in.matrix();
      check("axisAngleByTrace", in, [&] {
        const glue::AxisAngleByTraceJS r = glue::axisAngleByTrace(m);
        requireFiniteResult("axisAngleByTrace", r.axis);
        requireFiniteResult("axisAngleByTrace", r.angle);
      });
      break;
    }
    case 26: {
      const Array9 m = in.matrix();
      check("axisAngleByAtan2", in, [&] {
        const glue::AxisAngleJS r = glue::axisAngleByAtan2(m);
        requireUnitResult("axisAngleByAtan2", r.axis);
        requireFiniteResult("axisAngleByAtan2", r.angle);
      });
      break;
    }
    case 27: {
      const Array3 v = in.vec();
      check("matrixFromRotationVector", in,
            [&] { requireRotationResult("matrixFromRotationVector", glue::matrixFromRotationVector(v)); });
      break;
    }
    case 28: {
      const Array9 m = in.matrix();
      check("rotationVectorFromMatrix", in,
            [&] { requireFiniteResult("rotationVectorFromMatrix", glue::rotationVectorFromMatrix(m)); });
      break;
    }
    case 29: {
      const Array3 v = in.vec();
      check("quatFromRotationVector", in,
            [&] { requireUnitResult("quatFromRotationVector", glue::quatFromRotationVector(v)); });
      break;
    }
    case 30: {
      const Array4 q = in.quat();
      check("rotationVectorFromQuat", in,
            [&] { requireFiniteResult("rotationVectorFromQuat", glue::rotationVectorFromQuat(q)); });
      break;
    }
    case 31: {
      const Array4 q = in.quat();
      check("gibbsVectorFromQuat", in,
            [&] { requireFiniteResult("gibbsVectorFromQuat", glue::gibbsVectorFromQuat(q)); });
      break;
    }
    case 32: {
      const Array3 g = in.vec();
      check("quatFromGibbsVector", in,
            [&] { requireUnitResult("quatFromGibbsVector", glue::quatFromGibbsVector(g)); });
      break;
    }
    case 33: {
      const Array4 q = in.quat();
      check("mrpFromQuat", in, [&] { requireFiniteResult("mrpFromQuat", glue::mrpFromQuat(q)); });
      break;
    }
    case 34: {
      const Array3 v = in.vec();
      check("quatFromMrp", in, [&] { requireUnitResult("quatFromMrp", glue::quatFromMrp(v)); });
      break;
    }
    case 35: {
      const Array4 a = in.quat(), b = in.quat();
      check("quatAdd", in, [&] { requireFiniteResult("quatAdd", glue::quatAdd(a, b)); });
      break;
    }
    case 36: {
      const Array4 a = in.quat(), b = in.quat();
      check("quatMultiply", in, [&] { requireFiniteResult("quatMultiply", glue::quatMultiply(a, b)); });
      break;
    }
    case 37: {
      const Array4 q = in.quat();
      check("quatConjugate", in, [&] { requireFiniteResult("quatConjugate", glue::quatConjugate(q)); });
      break;
    }
    case 38: {
      const Array4 q = in.quat();
      check("quatNorm", in, [&] { requireFiniteResult("quatNorm", glue::quatNorm(q)); });
      break;
    }
    case 39: {
      const Array4 q = in.quat();
      check("quatInverse", in, [&] { requireFiniteResult("quatInverse", glue::quatInverse(q)); });
      break;
    }
    case 40: {
      const Array4 q = in.quat();
      check("quatNormalize", in, [&] { requireUnitResult("quatNormalize", glue::quatNormalize(q)); });
      break;
    }
    case 41: {
      const Array4 q = in.quat();
      check("quatExp", in, [&] { requireFiniteResult("quatExp", glue::quatExp(q)); });
      break;
    }
    case 42: {
      const Array4 q = in.quat();
      check("quatLog", in, [&] { requireFiniteResult("quatLog", glue::quatLog(q)); });
      break;
    }
    case 43: {
      const Array4 q = in.quat();
      const double t = in.number();
      check("quatPow", in, [&] { requireFiniteResult("quatPow", glue::quatPow(q, t)); });
      break;
    }
    case 44: {
      const Array3 u = in.vec();
      const double a = in.number();
      check("quatFromAxisAngle", in,
            [&] { requireUnitResult("quatFromAxisAngle", glue::quatFromAxisAngle(u, a)); });
      break;
    }
    case 45: {
      const Array4 q = in.quat();
      check("axisAngleFromQuat", in, [&] {
        const glue::AxisAngleJS r = glue::axisAngleFromQuat(q);
        requireUnitResult("axisAngleFromQuat", r.axis);
        requireFiniteResult("axisAngleFromQuat", r.angle);
      });
      break;
    }
    case 46: {
      const Array4 q = in.quat();
      check("matrixFromQuat", in, [&] { requireRotationResult("matrixFromQuat", glue::matrixFromQuat(q)); });
      break;
    }
    case 47: {
      const Array9 m = in.matrix();
      check("quatFromMatrix", in, [&] { requireUnitResult("quatFromMatrix", glue::quatFromMatrix(m)); });
      break;
    }
    case 48: {
      const Array4 q = in.quat();
      const Array3 v = in.vec();
      check("quatRotate", in, [&] { requireFiniteResult("quatRotate", glue::quatRotate(q, v)); });
      break;
    }
    case 49: {
      const Array4 q = in.quat();
      const Array3 c = in.vec(), v = in.vec();
      check("rotateAboutPoint", in,
            [&] { requireFiniteResult("rotateAboutPoint", glue::rotateAboutPoint(q, c, v)); });
      break;
    }
    case 50: {
      const Array4 q = in.quat();
      check("quatCanonical", in, [&] { requireFiniteResult("quatCanonical", glue::quatCanonical(q)); });
      break;
    }
    case 51: {
      const Array4 a = in.quat(), b = in.quat();
      check("geodesicAngle", in, [&] {
        const double g = glue::geodesicAngle(a, b);
        requireFiniteResult("geodesicAngle", g);
        if (g < 0 || g > rot::kPi + 1e-12) fail("geodesicAngle", "angle outside [0, π]");
      });
      break;
    }
    case 52: {
      const Array3 a = in.vec(), b = in.vec(), f = in.vec();
      check("quatShortestArc", in,
            [&] { requireUnitResult("quatShortestArc", glue::quatShortestArc(a, b, f)); });
      break;
    }
    case 53: {
      const Array9 a = in.matrix(), b = in.matrix();
      check("geodesicAngleMatrices", in,
            [&] { requireFiniteResult("geodesicAngleMatrices", glue::geodesicAngleMatrices(a, b)); });
      break;
    }
    case 54: {
      const Array4 q = in.quat();
      const double tol = in.number();
      check("isUnitQuat", in, [&] { glue::isUnitQuat(q, tol); });
      break;
    }
    case 55: {
      const Array4 a = in.quat(), b = in.quat();
      const double t = in.number();
      check("lerp", in, [&] { requireFiniteResult("lerp", glue::lerp(a, b, t)); });
      break;
    }
    case 56: {
      const Array4 a = in.quat(), b = in.quat();
      const double t = in.number();
      const bool longWay = p.ConsumeBool();
      check("slerp", in, [&] { requireUnitResult("slerp", glue::slerp(a, b, t, longWay)); });
      check("nlerp", in, [&] { requireUnitResult("nlerp", glue::nlerp(a, b, t)); });
      check("slerpByPower", in, [&] { requireUnitResult("slerpByPower", glue::slerpByPower(a, b, t)); });
      break;
    }
    case 57: {
      const std::string method = in.name(kMethods);
      const Array4 a = in.quat(), b = in.quat();
      const double t = in.number();
      check("interpolate", in, [&] {
        const Array4 r = glue::interpolate(method, a, b, t);
        if (method == "lerp")
          requireFiniteResult("interpolate", r);
        else
          requireUnitResult("interpolate", r);
      });
      break;
    }
    case 58: {
      const Array3 u = in.vec();
      const double a = in.number();
      const int steps = count(in, -2, 300);
      check("compositionDrift", in, [&] {
        const glue::DriftJS d = glue::compositionDrift(u, a, steps);
        requireFiniteResult(
            "compositionDrift",
            std::array<double, 8>{d.floatMatrixDefect, d.doubleMatrixDefect, d.floatQuatNormError,
                                  d.doubleQuatNormError, d.floatMatrixAngleError, d.doubleMatrixAngleError,
                                  d.floatQuatAngleError, d.doubleQuatAngleError});
      });
      break;
    }
    case 59: {
      const Array4 q = in.quat();
      const Array3 t = in.vec();
      check("dualQuatFromRotationTranslation", in, [&] {
        const glue::DualQuatJS d = glue::dualQuatFromRotationTranslation(q, t);
        requireUnitResult("dualQuatFromRotationTranslation", d.real);
        requireFiniteResult("dualQuatFromRotationTranslation", d.dual);
      });
      break;
    }
    case 60: {
      const glue::DualQuatJS a = dualQuat(in);
      check("dualQuatTranslation", in,
            [&] { requireFiniteResult("dualQuatTranslation", glue::dualQuatTranslation(a)); });
      const Array3 v = in.vec();  // drawn after: the translation does not take it
      check("dualQuatTransformPoint", in,
            [&] { requireFiniteResult("dualQuatTransformPoint", glue::dualQuatTransformPoint(a, v)); });
      break;
    }
    case 62: {
      const glue::DualQuatJS a = dualQuat(in), b = dualQuat(in);
      check("dualQuatMultiply", in, [&] {
        const glue::DualQuatJS d = glue::dualQuatMultiply(a, b);
        requireFiniteResult("dualQuatMultiply", d.real);
        requireFiniteResult("dualQuatMultiply", d.dual);
      });
      break;
    }
    case 61: {
      const std::string method = in.name(kMethods);
      const Array4 a = in.quat(), b = in.quat();
      const int samples = count(in, 0, 40);
      check("angularSpeedAlong", in, [&] {
        const std::vector<double> s = rot::angularSpeedAlong(rot::parseInterpolationMethod(method),
                                                             rot::toQuat(a), rot::toQuat(b), samples);
        for (double x : s) requireFiniteResult("angularSpeedAlong", x);
      });
      break;
    }
    default: {
      const size_t n = p.ConsumeIntegralInRange<size_t>(0, 4);
      std::vector<rot::DualQuat> dqs;
      std::vector<double> weights;
      for (size_t k = 0; k < n; ++k) {
        const glue::DualQuatJS d = dualQuat(in);
        dqs.push_back({rot::toQuat(d.real), rot::toQuat(d.dual)});
        weights.push_back(in.number());
      }
      if (p.ConsumeBool() && !weights.empty()) weights.pop_back();
      check("dualQuatBlend", in, [&] {
        const rot::DualQuat d = rot::dualQuatBlend(dqs, weights);
        requireUnitResult("dualQuatBlend", rot::toArray(d.real));
        requireFiniteResult("dualQuatBlend", rot::toArray(d.dual));
      });
      break;
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  Inputs in(data, size);
  if (in.provider().ConsumeBool())
    batchCase(in);
  else
    oneCall(in);
  return 0;
}
