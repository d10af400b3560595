// What the kinds share: nice random rotations, conversions to the JSON the statement shows, and
// the comparison of an answer against the expected value and against each misconception's
// wrong value.
#pragma once

#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "rot/exercise/kind.hpp"
#include "rot/rot.hpp"

namespace rot::exercise {

inline constexpr double kDeg = kPi / 180;

/// A rotation whose entries a student can compute by hand: two elementary rotations about
/// distinct axes, by non-zero multiples of `stepDeg` degrees.
Mat3 niceRotation(Rng& rng, int stepDeg);
/// A nice rotation that differs from its transpose (not a half turn), so that the transposed
/// answer is a mistake the grader can name.
Mat3 niceAsymmetricRotation(Rng& rng, int stepDeg);
/// A non-zero multiple of `stepDeg` in (−180°, 180°], in degrees.
int niceAngleDeg(Rng& rng, int stepDeg, bool allowZero = false);

/// A direction with non-zero integer coordinates and an integer length, signs and order at random:
/// (1, 2, 2)/3, (2, 3, 6)/7, (1, 4, 8)/9, (4, 4, 7)/9, (2, 6, 9)/11 and their permutations. Never
/// along a coordinate axis nor in a coordinate plane, and its unit vector is exact by hand.
Vec3 niceDirection(Rng& rng);
/// A multiple of `stepDeg` strictly between 0° and 180° (neither the identity nor a half turn).
int niceTurnDeg(Rng& rng, int stepDeg);

/// Rounds to 12 digits so that cos 90° shows as 0, not 6.1e-17.
double clean(double x);

Value matrixValue(const Mat3& m);
Value vectorValue(const Vec3& v);
Value quaternionValue(const Quat& q);
Value numberValue(double x, const std::string& unit = "");
Value textValue(const std::string& s);

/// The fields of a submission that answers these numbers (the expected answer, for solutions).
Value fieldsOf(const std::vector<double>& numbers);
Value fieldsOf(const Mat3& m);
Value fieldsOf(const Vec3& v);
Value fieldsOf(const Quat& q);
/// A matrix stored in Variant::hidden (row-major array) and back.
Value rowMajorValue(const Mat3& m);
Mat3 matrixFromValue(const Value& j);

/// The answer's numbers read as a matrix (row-major), a vector, a quaternion.
Mat3 answerMatrix(const Answer& a);
Vec3 answerVector(const Answer& a, size_t offset = 0);
Quat answerQuat(const Answer& a);

double maxEntryDiff(const Mat3& a, const Mat3& b);
double maxDiff(const Vec3& a, const Vec3& b);
/// Max component difference up to sign (q ≡ −q).
double quatDiffUpToSign(const Quat& a, const Quat& b);
/// |a − b| in degrees, modulo 360°.
double angleDiffDeg(double a, double b);

/// The parameter `key` of the merged params (defaults filled in by the engine).
int intParam(const Value& params, const char* key);
double numberParam(const Value& params, const char* key);
std::string stringParam(const Value& params, const char* key);

/// The sequence named by the parameter "sequence" ("any": one of the 12 at random) and the kind
/// named by "kind" ("any": either).
EulerSequence pickSequence(const Value& params, Rng& rng);
EulerKind pickKind(const Value& params, Rng& rng);
std::string kindName(EulerKind k);
EulerKind otherKind(EulerKind k);
/// Three nice angles (degrees) for a sequence, the middle one away from gimbal lock by ≥ stepDeg.
Vec3 niceEulerDeg(Rng& rng, const EulerSequence& s, int stepDeg);
Mat3 eulerMatrixDeg(const EulerSequence& s, EulerKind k, const Vec3& deg);
Value eulerValue(const EulerSequence& s, EulerKind k, const Vec3& deg);

/// The principal axis named "x", "y" or "z" (0, 1, 2).
int axisIndex(const std::string& name);
std::string axisName(int axis);

/// Regenerates until `distinct(candidate)` holds (at most 200 tries, then the last one): used so
/// that every misconception of a variant gives a different answer from the right one.
template <typename T>
T generateDistinct(const std::function<T()>& make, const std::function<bool(const T&)>& distinct) {
  T t = make();
  for (int i = 0; i < 200 && !distinct(t); ++i) t = make();
  return t;
}

/// Whether every two of `xs` are at least `minDistance` apart: a variant is kept only if the right
/// answer and each misconception's answer can be told apart.
template <typename T, typename Distance>
bool pairwiseApart(const std::vector<T>& xs, Distance distance, double minDistance) {
  for (size_t i = 0; i < xs.size(); ++i)
    for (size_t j = i + 1; j < xs.size(); ++j)
      if (distance(xs[i], xs[j]) < minDistance) return false;
  return true;
}

/// Judges `matches(expected)` first, then each (code, wrong value) in order: the first match
/// names the misconception. T is whatever the kind compares (a matrix, a vector, a number…).
template <typename T>
Judgement judgeAgainst(const T& expected, const std::vector<std::pair<std::string, T>>& mistakes,
                       const std::function<bool(const T&)>& matches) {
  if (matches(expected)) return {true, ""};
  for (const auto& [code, wrong] : mistakes)
    if (matches(wrong)) return {false, code};
  return {false, ""};
}

}  // namespace rot::exercise
