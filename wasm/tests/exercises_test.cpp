// The exercise engine over thousands of seeded variants of every kind: the expected answer and
// its equivalent forms grade correct, perturbed answers grade wrong, each misconception's mistake
// (built here from what the statement shows, with the reference maths) fires its detector, and bad
// input is reported, never thrown.
#include <gtest/gtest.h>

#include <functional>
#include <map>
#include <set>

#include "reference.hpp"
#include "rot/exercise/exercise.hpp"
#include "rot/exercise/parse.hpp"

using namespace rot;
using namespace rot::exercise;

namespace {
constexpr int kVariants = 2000;
const double kDegToRad = ref::kPi / 180;

std::string seedOf(const std::string& kind, int n) {
  return seedToHex(deriveSeed("test-course", "student-" + std::to_string(n), kind, 0));
}

Json submit(const std::vector<double>& numbers) {
  Json f = Json::array();
  for (double x : numbers) f.push_back(formatNumber(x));
  return {{"fields", f}};
}
std::vector<double> numbersOf(const Json& submission) {
  std::vector<double> v;
  for (const Json& f : submission["fields"]) v.push_back(parseNumber(f.get<std::string>()).value);
  return v;
}
ref::M3 matrixOf(const std::vector<double>& a) {
  return {{{a[0], a[1], a[2]}, {a[3], a[4], a[5]}, {a[6], a[7], a[8]}}};
}
std::vector<double> flat(const ref::M3& m) {
  return {m[0][0], m[0][1], m[0][2], m[1][0], m[1][1], m[1][2], m[2][0], m[2][1], m[2][2]};
}
ref::M3 valueMatrix(const Json& values, const char* name) {
  return matrixOf(values[name]["value"].get<std::vector<double>>());
}
ref::V3 valueVector(const Json& values, const char* name) {
  const auto v = values[name]["value"].get<std::vector<double>>();
  return {v[0], v[1], v[2]};
}
ref::V3 radians(const ref::V3& deg) { return {deg[0] * kDegToRad, deg[1] * kDegToRad, deg[2] * kDegToRad}; }

struct Case {
  Json variant;
  std::string seed;
};

// Each kind's equivalent forms (must grade correct) and constructed mistakes (code → submission).
struct KindSpec {
  std::function<std::vector<Json>(const Json& variant)> equivalents;
  std::function<std::map<std::string, Json>(const Json& variant)> mistakes;
};

Json withFields(Json s, const std::vector<double>& numbers) {
  s["fields"] = submit(numbers)["fields"];
  return s;
}

std::map<std::string, KindSpec> specs() {
  std::map<std::string, KindSpec> s;
  auto nearby = [](const Json& v) {
    std::vector<double> n = numbersOf(v["expected"]);
    for (double& x : n) x += 0.004;  // within the tolerance
    return withFields(v["expected"], n);
  };
  s["frame-matrix"] = {[&](const Json& v) { return std::vector<Json>{nearby(v)}; },
                       [](const Json& v) {
                         // The axes written as rows, as on the slide.
                         const ref::V3 i = valueVector(v["values"], "i1"), j = valueVector(v["values"], "j1"),
                                       k = valueVector(v["values"], "k1");
                         return std::map<std::string, Json>{
                             {"transposed", submit({i[0], i[1], i[2], j[0], j[1], j[2], k[0], k[1], k[2]})},
                             {"not-a-rotation", submit({1, 2, 3, 4, 5, 6, 7, 8, 10})}};
                       }};
  s["change-of-frame"] = {
      [&](const Json& v) { return std::vector<Json>{nearby(v)}; },
      [](const Json& v) {
        const ref::M3 R = valueMatrix(v["values"], "R");
        const ref::V3 p = valueVector(v["values"], "p");
        const bool toFrame0 = v["values"]["to"]["value"] == "0";
        const ref::V3 wrong = ref::apply(toFrame0 ? ref::transpose(R) : R, p);
        return std::map<std::string, Json>{{"wrong-frame-direction", submit({wrong[0], wrong[1], wrong[2]})}};
      }};
  s["inverse-rotation"] = {[&](const Json& v) { return std::vector<Json>{nearby(v)}; },
                           [](const Json& v) {
                             return std::map<std::string, Json>{
                                 {"inverse-not-taken", submit(flat(valueMatrix(v["values"], "R")))}};
                           }};
  s["identify-elementary"] = {[](const Json& v) {
                                const double deg = numbersOf(v["expected"])[0];
                                return std::vector<Json>{withFields(v["expected"], {deg + 360}),
                                                         withFields(v["expected"], {deg - 360})};
                              },
                              [](const Json& v) {
                                const double deg = numbersOf(v["expected"])[0];
                                return std::map<std::string, Json>{
                                    {"angle-sign", withFields(v["expected"], {-deg})},
                                    {"degrees-radians", withFields(v["expected"], {deg * kDegToRad})}};
                              }};
  s["is-rotation"] = {[](const Json&) { return std::vector<Json>{}; },
                      [](const Json& v) {
                        const ref::M3 M = valueMatrix(v["values"], "M");
                        const double det = M[0][0] * (M[1][1] * M[2][2] - M[1][2] * M[2][1]) -
                                           M[0][1] * (M[1][0] * M[2][2] - M[1][2] * M[2][0]) +
                                           M[0][2] * (M[1][0] * M[2][1] - M[1][1] * M[2][0]);
                        const ref::M3 MtM = ref::mul(ref::transpose(M), M);
                        const bool orthogonal = ref::maxDiff(MtM, ref::Rx(0)) < 1e-9;
                        std::map<std::string, Json> m;
                        if (orthogonal && det < 0) m["determinant-ignored"] = {{"choice", "rotation"}};
                        if (!orthogonal) m["not-a-rotation"] = {{"choice", "rotation"}};
                        return m;
                      }};
  s["cosine-entry"] = {
      [](const Json&) { return std::vector<Json>{}; },
      [](const Json& v) {
        const ref::M3 R = valueMatrix(v["values"], "R");
        const std::string a0 = v["values"]["axis0"]["value"], a1 = v["values"]["axis1"]["value"];
        const int r = a0[0] - 'i', c = a1[0] - 'i';
        return std::map<std::string, Json>{{"transposed", submit({std::acos(R[c][r]) / kDegToRad})}};
      }};
  s["euler-to-matrix"] = {
      [&](const Json& v) { return std::vector<Json>{nearby(v)}; },
      [](const Json& v) {
        const Json& e = v["values"]["euler"];
        const std::string seq = e["sequence"];
        const bool intrinsic = e["kind"] == "intrinsic";
        const auto d = e["value"].get<std::vector<double>>();
        const ref::V3 deg{d[0], d[1], d[2]};
        const ref::M3 R = ref::eulerMatrix(seq, intrinsic, radians(deg));
        return std::map<std::string, Json>{
            {"intrinsic-extrinsic", submit(flat(ref::eulerMatrix(seq, !intrinsic, radians(deg))))},
            {"transposed", submit(flat(ref::transpose(R)))},
            {"degrees-radians", submit(flat(ref::eulerMatrix(seq, intrinsic, deg)))}};
      }};
  s["matrix-to-euler"] = {
      [](const Json& v) {
        // The other solution (away from the lock) or another member of the family (at it).
        const std::string seq = v["answer"]["sequence"];
        const bool proper = seq[0] == seq[2];
        std::vector<double> d = numbersOf(v["expected"]);
        const ref::M3 R = valueMatrix(v["values"], "R");
        const double sinMiddle = proper ? std::sin(d[1] * kDegToRad) : std::cos(d[1] * kDegToRad);
        std::vector<Json> eq = {withFields(v["expected"], {d[0] + 360, d[1], d[2] - 360})};
        if (std::abs(sinMiddle) > 1e-6) {
          eq.push_back(withFields(v["expected"], {d[0] + 180, proper ? -d[1] : 180 - d[1], d[2] + 180}));
        } else {
          // At the lock: shift the first and third angles against each other.
          const bool intrinsic = v["answer"]["kind"] == "intrinsic";
          for (double s2 : {1.0, -1.0}) {
            const ref::V3 t{d[0] + 40, d[1], d[2] - s2 * 40};
            if (ref::maxDiff(ref::eulerMatrix(seq, intrinsic, radians(t)), R) < 1e-9)
              eq.push_back(withFields(v["expected"], {t[0], t[1], t[2]}));
          }
          EXPECT_EQ(eq.size(), 2u) << "a lock variant must have a family of solutions";
        }
        return eq;
      },
      [](const Json& v) {
        const std::string seq = v["answer"]["sequence"];
        const bool intrinsic = v["answer"]["kind"] == "intrinsic";
        const ref::M3 R = valueMatrix(v["values"], "R");
        std::map<std::string, Json> m;
        // Angles of the other kind: extracted with the reference for the other reading.
        const Mat3 core = ref::toCore(R);
        const EulerAngles other = eulerFromMatrix(
            parseEulerSequence(seq), intrinsic ? EulerKind::Extrinsic : EulerKind::Intrinsic, core);
        const ref::V3 od{other.angles.x / kDegToRad, other.angles.y / kDegToRad, other.angles.z / kDegToRad};
        if (ref::maxDiff(ref::eulerMatrix(seq, intrinsic, radians(od)), R) > 0.05)
          m["intrinsic-extrinsic"] = submit({od[0], od[1], od[2]});
        const std::vector<double> d = numbersOf(v["expected"]);
        if (ref::maxDiff(ref::eulerMatrix(seq, intrinsic, radians({d[2], d[1], d[0]})), R) > 0.05 &&
            ref::maxDiff(ref::eulerMatrix(seq, !intrinsic, radians({d[2], d[1], d[0]})), R) > 0.05)
          m["reversed-triple"] = submit({d[2], d[1], d[0]});
        const ref::V3 rad = radians({d[0], d[1], d[2]});
        if (ref::maxDiff(ref::eulerMatrix(seq, intrinsic, radians(rad)), R) > 0.05)
          m["degrees-radians"] = submit({rad[0], rad[1], rad[2]});
        return m;
      }};
  s["gimbal-lock"] = {[](const Json&) { return std::vector<Json>{}; },
                      [](const Json& v) {
                        const std::string truth = v["expected"]["choice"];
                        std::map<std::string, Json> m;
                        if (truth == "free")
                          m["false-lock"] = {{"choice", "sum"}};
                        else
                          m["missed-lock"] = {{"choice", "free"}};
                        if (truth == "sum") m["sum-difference"] = {{"choice", "difference"}};
                        return m;
                      }};
  s["which-sequence"] = {[](const Json&) { return std::vector<Json>{}; },
                         [](const Json& v) {
                           const std::string seq = v["expected"]["choice"];
                           const std::string rev{seq[2], seq[1], seq[0]};
                           std::map<std::string, Json> m;
                           for (const Json& o : v["answer"]["options"])
                             if (o == rev && rev != seq) m["reversed-order"] = {{"choice", rev}};
                           return m;
                         }};
  s["intrinsic-to-extrinsic"] = {
      [](const Json& v) {
        std::vector<double> d = numbersOf(v["expected"]);
        const std::string seq = v["expected"]["choice"];
        const bool proper = seq[0] == seq[2];
        return std::vector<Json>{
            withFields(v["expected"], {d[0] + 180, proper ? -d[1] : 180 - d[1], d[2] + 180})};
      },
      [](const Json& v) {
        const Json& e = v["values"]["euler"];
        const auto d = e["value"].get<std::vector<double>>();
        const std::string seq = e["sequence"];
        const std::string rev{seq[2], seq[1], seq[0]};
        std::map<std::string, Json> m = {
            {"intrinsic-extrinsic", {{"choice", seq}, {"fields", submit(d)["fields"]}}}};
        if (rev != seq) m["reversed-triple"] = {{"choice", rev}, {"fields", submit(d)["fields"]}};
        return m;
      }};
  s["axis-after-sequence"] = {
      [&](const Json& v) { return std::vector<Json>{nearby(v)}; },
      [](const Json& v) {
        const Json& e = v["values"]["euler"];
        const auto d = e["value"].get<std::vector<double>>();
        const bool intrinsic = e["kind"] == "intrinsic";
        const int axis = std::string(v["values"]["axis"]["value"])[0] - 'x';
        const ref::M3 other = ref::eulerMatrix(e["sequence"], !intrinsic, radians({d[0], d[1], d[2]}));
        const ref::M3 R = ref::eulerMatrix(e["sequence"], intrinsic, radians({d[0], d[1], d[2]}));
        return std::map<std::string, Json>{
            {"intrinsic-extrinsic", submit({other[0][axis], other[1][axis], other[2][axis]})},
            {"transposed", submit({R[axis][0], R[axis][1], R[axis][2]})}};
      }};
  s["euler-product-order"] = {
      [](const Json&) { return std::vector<Json>{}; },
      [](const Json& v) {
        std::vector<std::string> o = v["expected"]["order"];
        std::reverse(o.begin(), o.end());
        std::swap(o[0], o[2]);  // the angle names stay: swap the outer factors' axes back
        // The other kind: first and last factors exchanged.
        std::vector<std::string> right = v["expected"]["order"];
        std::swap(right[0], right[2]);
        return std::map<std::string, Json>{{"intrinsic-extrinsic", {{"order", right}}}};
      }};
  s["axis-angle-from-matrix"] = {
      [](const Json& v) {
        // (−θ, −u), θ + 360°, and the same axis typed with a rounding error.
        const std::vector<double> e = numbersOf(v["expected"]);
        return std::vector<Json>{withFields(v["expected"], {-e[0], -e[1], -e[2], -e[3]}),
                                 withFields(v["expected"], {e[0], e[1], e[2], e[3] + 360}),
                                 withFields(v["expected"], {e[0] * 1.001, e[1], e[2], e[3]})};
      },
      [](const Json& v) {
        const std::vector<double> e = numbersOf(v["expected"]);
        const double rad = e[3] * kDegToRad;
        std::map<std::string, Json> m = {
            {"angle-sign", withFields(v["expected"], {e[0], e[1], e[2], -e[3]})},
            {"unnormalized", withFields(v["expected"], {3 * e[0], 3 * e[1], 3 * e[2], e[3]})}};
        // Radians typed in the degrees box: only a mistake the grader can name when it
        // does not happen to build the same rotation.
        const ref::M3 R = valueMatrix(v["values"], "R");
        const double n = std::sqrt(e[0] * e[0] + e[1] * e[1] + e[2] * e[2]);
        const ref::M3 asDegrees = ref::matrixAxisAngle({e[0] / n, e[1] / n, e[2] / n}, rad * kDegToRad);
        if (ref::maxDiff(asDegrees, R) > 0.05)
          m["degrees-radians"] = withFields(v["expected"], {e[0], e[1], e[2], rad});
        return m;
      }};
  s["quat-from-axis-angle"] = {
      [](const Json& v) {
        std::vector<double> q = numbersOf(v["expected"]);
        return std::vector<Json>{withFields(v["expected"], {-q[0], -q[1], -q[2], -q[3]})};
      },
      [](const Json& v) {
        const ref::V3 dir = valueVector(v["values"], "direction");
        const double deg = v["values"]["angle"]["value"],
                     n = std::sqrt(dir[0] * dir[0] + dir[1] * dir[1] + dir[2] * dir[2]);
        const ref::V3 u{dir[0] / n, dir[1] / n, dir[2] / n};
        const ref::Q4 q = ref::qaxis(u, deg * kDegToRad);
        const ref::Q4 full = ref::qaxis(u, 2 * deg * kDegToRad);
        const double h = deg * kDegToRad / 2;
        return std::map<std::string, Json>{
            {"half-angle", submit({full[0], full[1], full[2], full[3]})},
            {"conjugate", submit({q[0], -q[1], -q[2], -q[3]})},
            {"scalar-last", submit({q[1], q[2], q[3], q[0]})},
            {"unnormalized",
             submit({std::cos(h), std::sin(h) * dir[0], std::sin(h) * dir[1], std::sin(h) * dir[2]})},
            {"degrees-radians", submit({std::cos(deg / 2), std::sin(deg / 2) * u[0], std::sin(deg / 2) * u[1],
                                        std::sin(deg / 2) * u[2]})}};
      }};
  s["compose-quaternions"] = {
      [](const Json& v) {
        std::vector<double> q = numbersOf(v["expected"]);
        return std::vector<Json>{withFields(v["expected"], {-q[0], -q[1], -q[2], -q[3]})};
      },
      [](const Json& v) {
        const auto a = v["values"]["q1"]["value"].get<std::vector<double>>();
        const auto b = v["values"]["q2"]["value"].get<std::vector<double>>();
        const ref::Q4 r = ref::qmul({a[0], a[1], a[2], a[3]}, {b[0], b[1], b[2], b[3]});
        return std::map<std::string, Json>{{"reversed-order", submit({r[0], r[1], r[2], r[3]})}};
      }};
  return s;
}

// A wrong answer: the first number moved well past the tolerance (or a choice changed).
Json perturbed(const Json& expected, const Json& answer) {
  Json p = expected;
  if (expected.contains("fields") && !expected["fields"].empty()) {
    std::vector<double> n = numbersOf(expected);
    n[0] += answer.value("unit", "") == "deg" ? 5.0 : 0.37;  // well past the tolerance
    p = withFields(expected, n);
  } else if (expected.contains("choice")) {
    for (const Json& o : answer["options"])
      if (o != expected["choice"]) {
        p["choice"] = o;
        break;
      }
  } else if (expected.contains("order")) {
    std::vector<std::string> o = expected["order"];
    std::swap(o[0], o[1]);
    p["order"] = o;
  }
  return p;
}
}  // namespace

TEST(Exercises, EveryKindHasASpec) {
  const auto s = specs();
  for (const auto& k : allKinds()) EXPECT_TRUE(s.count(k->name())) << k->name();
}

TEST(Exercises, ExpectedEquivalentPerturbedAndMisconceptionsOverThousandsOfVariants) {
  const auto s = specs();
  for (const auto& k : allKinds()) {
    const KindSpec& spec = s.at(k->name());
    std::map<std::string, int> fired;
    for (int n = 0; n < kVariants; ++n) {
      const std::string seed = seedOf(k->name(), n);
      const Json v = generate(k->name(), Json::object(), seed);
      auto gradeOf = [&](const Json& sub) {
        return grade(k->name(), Json::object(), seed, sub, Json::object());
      };
      const Json right = gradeOf(v["expected"]);
      ASSERT_EQ(right["status"], "graded") << k->name() << " " << seed;
      EXPECT_TRUE(right["correct"].get<bool>()) << k->name() << " " << seed << " " << v.dump();
      EXPECT_TRUE(right["misconception"].is_null()) << k->name() << " " << seed;
      for (const Json& eq : spec.equivalents(v)) {
        const Json g = gradeOf(eq);
        EXPECT_TRUE(g["correct"].get<bool>()) << k->name() << " " << seed << " equivalent " << eq.dump();
      }
      const Json wrong = gradeOf(perturbed(v["expected"], v["answer"]));
      EXPECT_FALSE(wrong["correct"].get<bool>()) << k->name() << " " << seed << " perturbed";
      for (const auto& [code, sub] : spec.mistakes(v)) {
        const Json g = gradeOf(sub);
        EXPECT_FALSE(g["correct"].get<bool>()) << k->name() << " " << seed << " " << code;
        EXPECT_EQ(g["misconception"], code)
            << k->name() << " " << seed << " " << sub.dump() << " in " << v.dump();
        ++fired[code];
      }
    }
    // Every detector of the kind was exercised on many variants.
    for (const auto& [code, count] : fired) EXPECT_GT(count, kVariants / 20) << k->name() << " " << code;
  }
}

TEST(Exercises, PartialCreditComesFromTheLessonData) {
  const std::string seed = seedOf("quat-from-axis-angle", 1);
  const Json v = generate("quat-from-axis-angle", Json::object(), seed);
  const auto mistakes = specs().at("quat-from-axis-angle").mistakes(v);
  const Json g = grade("quat-from-axis-angle", Json::object(), seed, mistakes.at("unnormalized"),
                       {{"unnormalized", 0.5}});
  EXPECT_EQ(g["score"], 0.5);
  const Json none =
      grade("quat-from-axis-angle", Json::object(), seed, mistakes.at("conjugate"), {{"unnormalized", 0.5}});
  EXPECT_EQ(none["score"], 0.0);
  EXPECT_THROW(
      grade("quat-from-axis-angle", Json::object(), seed, mistakes.at("unnormalized"), {{"unnormalized", 2}}),
      InvalidInput);
}

TEST(Exercises, BadInputIsReportedNotThrownAndNotCounted) {
  const std::string seed = seedOf("frame-matrix", 3);
  auto g = [&](const Json& sub) { return grade("frame-matrix", Json::object(), seed, sub, Json::object()); };
  Json nine = Json::array();
  for (int i = 0; i < 9; ++i) nine.push_back("0");
  Json abc = nine, empty = nine, nan = nine;
  abc[4] = "abc";
  empty[0] = "  ";
  nan[8] = "NaN";
  EXPECT_EQ(g({{"fields", abc}}), (Json{{"status", "invalid"}, {"code", "not-a-number"}, {"field", 4}}));
  EXPECT_EQ(g({{"fields", empty}})["code"], "empty");
  EXPECT_EQ(g({{"fields", nan}})["code"], "not-a-number");
  EXPECT_EQ(g({{"fields", {"1", "2"}}})["code"], "wrong-count");
  EXPECT_EQ(g(Json("a string"))["code"], "malformed");
  EXPECT_EQ(g({{"fields", {nullptr, "0", "0", "0", "0", "0", "0", "0", "0"}}})["code"], "empty");
  EXPECT_EQ(grade("is-rotation", Json::object(), seed, {{"choice", "maybe"}}, Json::object())["code"],
            "unknown-choice");
  EXPECT_EQ(
      grade("euler-product-order", Json::object(), seed, {{"order", {"X:phi"}}}, Json::object())["code"],
      "not-a-permutation");
  EXPECT_THROW(generate("no-such-kind", Json::object(), seed), InvalidInput);
  EXPECT_THROW(generate("frame-matrix", {{"angleStep", 30}}, seed), InvalidInput);
  EXPECT_THROW(generate("frame-matrix", {{"angleStepDeg", "30"}}, seed), InvalidInput);
  EXPECT_THROW(generate("frame-matrix", Json::object(), "xyz"), InvalidInput);
}

TEST(Exercises, SeedsAreDeterministicAndDifferBetweenStudents) {
  EXPECT_EQ(deriveSeed("c", "alice", "e", 0), deriveSeed("c", "alice", "e", 0));
  EXPECT_NE(deriveSeed("c", "alice", "e", 0), deriveSeed("c", "alice", "e", 1));
  EXPECT_NE(deriveSeed("ab", "c", "e", 0), deriveSeed("a", "bc", "e", 0));
  std::set<std::string> variants;
  for (int n = 0; n < 100; ++n)
    variants.insert(
        generate("euler-to-matrix", Json::object(), seedOf("euler-to-matrix", n))["expected"].dump());
  EXPECT_GT(variants.size(), 90u);
  // A frozen value: the derivation must never change, or every student's variants would.
  EXPECT_EQ(seedToHex(deriveSeed("mouvements-3d", "alice", "frame-matrix", 0)), "5447a619030fb642");
  EXPECT_EQ(seedFromHex(seedToHex(0x0123456789abcdefULL)), 0x0123456789abcdefULL);
}

TEST(Exercises, TheRngIsUniformEnoughAndItsIntegersUnbiased) {
  Rng rng(42);
  std::vector<int> counts(6, 0);
  for (int i = 0; i < 60000; ++i) ++counts[rng.integer(0, 5)];
  for (int c : counts) EXPECT_NEAR(c, 10000, 400);
  double sum = 0;
  for (int i = 0; i < 100000; ++i) sum += rng.uniform();
  EXPECT_NEAR(sum / 100000, 0.5, 0.005);
}

TEST(AnswerParsing, WhatStudentsType) {
  auto v = [](const std::string& s) { return parseNumber(s).value; };
  EXPECT_DOUBLE_EQ(v("0.5"), 0.5);
  EXPECT_DOUBLE_EQ(v("0,5"), 0.5);
  EXPECT_DOUBLE_EQ(v(" -1/2 "), -0.5);
  EXPECT_DOUBLE_EQ(v("√2/2"), std::sqrt(2.0) / 2);
  EXPECT_DOUBLE_EQ(v("sqrt(3)/2"), std::sqrt(3.0) / 2);
  EXPECT_DOUBLE_EQ(v("-√3/2"), -std::sqrt(3.0) / 2);
  EXPECT_DOUBLE_EQ(v("2pi/3"), 2 * ref::kPi / 3);
  EXPECT_DOUBLE_EQ(v("π"), ref::kPi);
  EXPECT_DOUBLE_EQ(v("1e-3"), 1e-3);
  EXPECT_DOUBLE_EQ(v("2^0.5"), std::sqrt(2.0));
  EXPECT_DOUBLE_EQ(v("(1+2)*3"), 9);
  EXPECT_DOUBLE_EQ(v("−0.25"), -0.25);  // the Unicode minus sign
  EXPECT_EQ(parseNumber("").error, ParseError::Empty);
  EXPECT_EQ(parseNumber("abc").error, ParseError::NotANumber);
  EXPECT_EQ(parseNumber("1,5,3").error, ParseError::NotANumber);
  EXPECT_EQ(parseNumber("1/0").error, ParseError::NotFinite);
  EXPECT_EQ(parseNumber("NaN").error, ParseError::NotANumber);
  EXPECT_EQ(parseNumber("((((1").error, ParseError::NotANumber);
  EXPECT_EQ(parseNumber(std::string(500, '(')).error, ParseError::NotANumber);
}
