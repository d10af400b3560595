#include "rot/exercise/kind_tools.hpp"

#include <algorithm>
#include <cmath>

#include "rot/checks.hpp"

namespace rot::exercise {

int niceAngleDeg(Rng& rng, int stepDeg, bool allowZero) {
  if (stepDeg <= 0 || stepDeg > 180 || 180 % stepDeg != 0)
    throw InvalidInput("angleStepDeg must divide 180, got " + std::to_string(stepDeg));
  const int steps = 180 / stepDeg;
  for (;;) {
    const int k = rng.integer(-steps + 1, steps);
    if (k != 0 || allowZero) return k * stepDeg;
  }
}

Vec3 niceDirection(Rng& rng) {
  static const std::vector<Vec3> kLengthIsAnInteger = {Vec3(1, 2, 2), Vec3(2, 3, 6), Vec3(1, 4, 8),
                                                       Vec3(4, 4, 7), Vec3(2, 6, 9)};
  const Vec3 base = rng.pick(kLengthIsAnInteger);
  static const int kOrders[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  const int* order = kOrders[rng.integer(0, 5)];
  Vec3 d;
  for (int i = 0; i < 3; ++i) d[i] = base[order[i]] * (rng.integer(0, 1) ? 1.0 : -1.0);
  return d;
}

int niceTurnDeg(Rng& rng, int stepDeg) {
  if (stepDeg >= 180) throw InvalidInput("angleStepDeg must be below 180 for a turn that is not a half turn");
  for (;;) {
    const int deg = std::abs(niceAngleDeg(rng, stepDeg));
    if (deg != 180) return deg;
  }
}

Mat3 niceRotation(Rng& rng, int stepDeg) {
  const int first = rng.integer(0, 2);
  const int second = (first + rng.integer(1, 2)) % 3;
  const int a = niceAngleDeg(rng, stepDeg);
  const int b = niceAngleDeg(rng, stepDeg);
  return rotationAboutPrincipalAxis(first, a * kDeg) * rotationAboutPrincipalAxis(second, b * kDeg);
}

Mat3 niceAsymmetricRotation(Rng& rng, int stepDeg) {
  return generateDistinct<Mat3>([&] { return niceRotation(rng, stepDeg); },
                                [](const Mat3& m) { return maxEntryDiff(m, glm::transpose(m)) > 0.1; });
}

double clean(double x) {
  const double r = std::round(x * 1e12) / 1e12;
  return r == 0 ? 0.0 : r;  // no −0 in statements
}

Value matrixValue(const Mat3& m) {
  Value rows = Value::array();
  const Array9 a = toRowMajor(m);
  for (double x : a) rows.push_back(clean(x));
  return {{"type", "matrix"}, {"value", rows}};
}
Value vectorValue(const Vec3& v) {
  return {{"type", "vector"}, {"value", {clean(v.x), clean(v.y), clean(v.z)}}};
}
Value quaternionValue(const Quat& q) {
  return {{"type", "quaternion"}, {"value", {clean(q.w), clean(q.x), clean(q.y), clean(q.z)}}};
}
Value numberValue(double x, const std::string& unit) {
  Value j = {{"type", "number"}, {"value", clean(x)}};
  if (!unit.empty()) j["unit"] = unit;
  return j;
}
Value textValue(const std::string& s) { return {{"type", "text"}, {"value", s}}; }

Value fieldsOf(const std::vector<double>& numbers) {
  Value f = Value::array();
  for (double x : numbers) f.push_back(formatNumber(clean(x)));
  return {{"fields", f}};
}
Value fieldsOf(const Mat3& m) {
  const Array9 a = toRowMajor(m);
  return fieldsOf(std::vector<double>(a.begin(), a.end()));
}
Value fieldsOf(const Vec3& v) { return fieldsOf(std::vector<double>{v.x, v.y, v.z}); }
Value fieldsOf(const Quat& q) { return fieldsOf(std::vector<double>{q.w, q.x, q.y, q.z}); }
Value rowMajorValue(const Mat3& m) {
  const Array9 a = toRowMajor(m);
  return Value(std::vector<double>(a.begin(), a.end()));
}
Mat3 matrixFromValue(const Value& j) {
  Array9 a{};
  for (size_t i = 0; i < 9; ++i) a[i] = j[i].get<double>();
  return fromRowMajor(a);
}

Mat3 answerMatrix(const Answer& a) {
  Array9 m{};
  for (size_t i = 0; i < 9 && i < a.numbers.size(); ++i) m[i] = a.numbers[i];
  return fromRowMajor(m);
}
Vec3 answerVector(const Answer& a, size_t offset) {
  return Vec3(a.numbers.at(offset), a.numbers.at(offset + 1), a.numbers.at(offset + 2));
}
Quat answerQuat(const Answer& a) {
  return quat(a.numbers.at(0), a.numbers.at(1), a.numbers.at(2), a.numbers.at(3));
}

double maxEntryDiff(const Mat3& a, const Mat3& b) {
  double d = 0;
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) d = std::max(d, std::abs(a[c][r] - b[c][r]));
  return d;
}
double maxDiff(const Vec3& a, const Vec3& b) {
  return std::max({std::abs(a.x - b.x), std::abs(a.y - b.y), std::abs(a.z - b.z)});
}
double quatDiffUpToSign(const Quat& a, const Quat& b) {
  auto diff = [](const Quat& p, const Quat& q, double s) {
    return std::max(
        {std::abs(p.w - s * q.w), std::abs(p.x - s * q.x), std::abs(p.y - s * q.y), std::abs(p.z - s * q.z)});
  };
  return std::min(diff(a, b, 1), diff(a, b, -1));
}
double angleDiffDeg(double a, double b) {
  const double d = std::fmod(std::abs(a - b), 360.0);
  return std::min(d, 360.0 - d);
}

int intParam(const Value& params, const char* key) { return params[key].get<int>(); }
double numberParam(const Value& params, const char* key) { return params[key].get<double>(); }
std::string stringParam(const Value& params, const char* key) { return params[key].get<std::string>(); }

EulerSequence pickSequence(const Value& params, Rng& rng) {
  static const std::vector<std::string> all = {"XYX", "XYZ", "XZX", "XZY", "YXY", "YXZ",
                                               "YZX", "YZY", "ZXY", "ZXZ", "ZYX", "ZYZ"};
  const std::string name = stringParam(params, "sequence");
  return parseEulerSequence(name == "any" ? rng.pick(all) : name);
}
EulerKind pickKind(const Value& params, Rng& rng) {
  const std::string name = stringParam(params, "kind");
  if (name == "any") return rng.integer(0, 1) ? EulerKind::Intrinsic : EulerKind::Extrinsic;
  return parseEulerKind(name);
}
std::string kindName(EulerKind k) { return k == EulerKind::Intrinsic ? "intrinsic" : "extrinsic"; }
EulerKind otherKind(EulerKind k) {
  return k == EulerKind::Intrinsic ? EulerKind::Extrinsic : EulerKind::Intrinsic;
}

Vec3 niceEulerDeg(Rng& rng, const EulerSequence& s, int stepDeg) {
  const int a = niceAngleDeg(rng, stepDeg), c = niceAngleDeg(rng, stepDeg);
  int b;
  if (s.isProperEuler()) {  // middle in (0°, 180°), the lock at 0° and 180°
    b = generateDistinct<int>([&] { return std::abs(niceAngleDeg(rng, stepDeg)); },
                              [&](const int& x) { return x >= stepDeg && x <= 180 - stepDeg; });
  } else {  // middle in (−90°, 90°), the lock at ±90°
    b = generateDistinct<int>([&] { return niceAngleDeg(rng, stepDeg, true); },
                              [&](const int& x) { return std::abs(x) <= 90 - stepDeg; });
  }
  return Vec3(a, b, c);
}
Mat3 eulerMatrixDeg(const EulerSequence& s, EulerKind k, const Vec3& deg) {
  return matrixFromEuler(s, k, deg * kDeg);
}
Value eulerValue(const EulerSequence& s, EulerKind k, const Vec3& deg) {
  return {{"type", "euler"},
          {"sequence", s.name()},
          {"kind", kindName(k)},
          {"value", {clean(deg.x), clean(deg.y), clean(deg.z)}},
          {"unit", "deg"}};
}

int axisIndex(const std::string& name) {
  if (name == "x") return 0;
  if (name == "y") return 1;
  if (name == "z") return 2;
  throw InvalidInput("axis must be \"x\", \"y\" or \"z\", got \"" + name + "\"");
}
std::string axisName(int axis) { return std::string(1, static_cast<char>('x' + axis)); }

}  // namespace rot::exercise
