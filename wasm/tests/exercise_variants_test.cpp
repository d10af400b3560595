// The quality of the variants the lessons actually draw: every exercise of every lesson.json, with its
// own params, over thousands of seeds. A variant must exercise what the exercise claims to: every
// angle of a triple takes several values, the middle angle is never at the lock unless the exercise
// is about the lock, an axis's image depends on all three angles, a cosine entry is not a bare 0 or
// ±1. The checks use the engine's JSON output and the reference maths (reference.hpp) only.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <set>

#include "exercise_spec.hpp"

using namespace rot::exercise;
using namespace rot::exercise::spec;

namespace {
constexpr int kSeeds = 3000;

struct LessonExercise {
  std::string lesson, id, kind;
  Json params;
};

std::vector<LessonExercise> lessonExercises() {
  std::vector<LessonExercise> out;
  for (const auto& entry : std::filesystem::directory_iterator(ROT_LESSONS_DIR)) {
    const auto file = entry.path() / "lesson.json";
    if (!std::filesystem::exists(file)) continue;
    std::ifstream in(file);
    const Json lesson = Json::parse(in);
    for (const Json& e : lesson.value("exercises", Json::array()))
      out.push_back({lesson["id"], e["id"], e["kind"], e.value("params", Json::object())});
  }
  return out;
}

// The first lesson exercise of a kind.
const Json* exerciseOf(const std::vector<LessonExercise>& all, const std::string& kind,
                       LessonExercise* found) {
  for (const auto& e : all)
    if (e.kind == kind) {
      *found = e;
      return &e.params;
    }
  return nullptr;
}

struct Triple {
  std::string sequence, kind;
  ref::V3 deg;
};

// The Euler triple a variant shows (values.euler), or the one it expects (matrix-to-euler), or the
// angles of which-sequence with the expected sequence; none for other kinds.
std::optional<Triple> tripleOf(const Json& v) {
  const Json& values = v["values"];
  if (values.contains("euler")) {
    const auto d = values["euler"]["value"].get<std::vector<double>>();
    return Triple{values["euler"]["sequence"], values["euler"]["kind"], {d[0], d[1], d[2]}};
  }
  if (v["answer"].value("type", "") == "euler") {
    const auto d = numbersOf(v["expected"]);
    return Triple{v["answer"]["sequence"], v["answer"]["kind"], {d[0], d[1], d[2]}};
  }
  if (values.contains("angles") && v["expected"].contains("choice")) {
    const auto d = values["angles"]["value"].get<std::vector<double>>();
    return Triple{v["expected"]["choice"], values["kind"]["value"], {d[0], d[1], d[2]}};
  }
  return std::nullopt;
}

bool atLock(const Triple& t) {
  const double b = t.deg[1] * kDegToRad;
  const bool proper = t.sequence[0] == t.sequence[2];
  return std::abs(proper ? std::sin(b) : std::cos(b)) < 1e-9;
}

Json variantOf(const LessonExercise& e, int n) {
  const std::string seed = seedToHex(deriveSeed("variant-quality", "student-" + std::to_string(n), e.id, 0));
  return generate(e.kind, e.params, seed);
}
}  // namespace

TEST(ExerciseVariants, TheLessonsAreFound) {
  // (No lesson id is named here: a lesson is its folder, tests/site/layout.test.js.)
  const auto all = lessonExercises();
  std::set<std::string> lessons;
  for (const auto& e : all) lessons.insert(e.lesson);
  EXPECT_GE(lessons.size(), 2u);
  EXPECT_GE(all.size(), 12u);
}

// Every triple an exercise shows or expects: each angle takes more than two values, and the middle
// angle sits at the lock only in the exercises about the lock (always for matrix-to-euler-lock, in a
// fair share of gimbal-lock's variants, never elsewhere).
TEST(ExerciseVariants, EveryAngleOfATripleIsExercisedAndTheLockOnlyWhereAskedFor) {
  for (const auto& e : lessonExercises()) {
    std::set<double> seen[3];
    int triples = 0, locks = 0;
    for (int n = 0; n < kSeeds; ++n) {
      const auto t = tripleOf(variantOf(e, n));
      if (!t) break;
      ++triples;
      for (int i = 0; i < 3; ++i) seen[i].insert(t->deg[i]);
      locks += atLock(*t);
    }
    if (triples == 0) continue;
    ASSERT_EQ(triples, kSeeds) << e.id;
    for (int i = 0; i < 3; ++i) EXPECT_GT(seen[i].size(), 2u) << e.id << ": angle " << i + 1;
    const double lockShare = double(locks) / triples;
    if (e.kind == "gimbal-lock") {
      EXPECT_GT(lockShare, 0.2) << e.id;
      EXPECT_LT(lockShare, 0.8) << e.id;
    } else if (e.kind == "matrix-to-euler") {
      const double p = e.params.value("lockProbability", 0.25);
      if (p >= 1) EXPECT_EQ(locks, triples) << e.id;
      if (p <= 0) EXPECT_EQ(locks, 0) << e.id;
    } else {
      EXPECT_EQ(locks, 0) << e.id << ": a middle angle at the lock in an exercise not about it";
    }
  }
}

// euler-to-matrix: the middle rotation is a real one (never 0°), and takes at least four values.
TEST(ExerciseVariants, EulerToMatrixExercisesItsMiddleRotation) {
  LessonExercise e;
  ASSERT_TRUE(exerciseOf(lessonExercises(), "euler-to-matrix", &e));
  std::set<double> middles;
  for (int n = 0; n < kSeeds; ++n) {
    const auto t = tripleOf(variantOf(e, n));
    ASSERT_TRUE(t);
    EXPECT_NE(t->deg[1], 0) << "a middle angle of 0 leaves two rotations";
    middles.insert(t->deg[1]);
  }
  EXPECT_GE(middles.size(), 4u);
}

// axis-after-sequence (both exercises, the aircraft's too): moving any one angle moves the answer,
// and the middle angle (the aircraft's pitch) takes at least four values, for Tait–Bryan none of them
// ±90° or 180°.
TEST(ExerciseVariants, AnAxisImageDependsOnAllThreeAngles) {
  const auto all = lessonExercises();
  int exercises = 0;
  for (const auto& e : all) {
    if (e.kind != "axis-after-sequence") continue;
    ++exercises;
    std::set<double> middles;
    for (int n = 0; n < kSeeds; ++n) {
      const Json v = variantOf(e, n);
      const auto t = tripleOf(v);
      ASSERT_TRUE(t);
      middles.insert(t->deg[1]);
      const std::string axis = v["values"]["axis"]["value"];
      const int k = axis == "x" ? 0 : axis == "y" ? 1 : 2;
      const bool intrinsic = t->kind == "intrinsic";
      auto image = [&](const ref::V3& deg) {
        const ref::M3 R = ref::eulerMatrix(t->sequence, intrinsic, radians(deg));
        return ref::V3{R[0][k], R[1][k], R[2][k]};
      };
      for (int i = 0; i < 3; ++i) {
        ref::V3 moved = t->deg;
        moved[i] += 30;
        EXPECT_GT(ref::maxDiff(image(moved), image(t->deg)), 0.1)
            << e.id << " " << v["values"].dump() << ": angle " << i + 1 << " does not move the answer";
      }
      if (t->sequence[0] !=
          t->sequence[2])  // Tait–Bryan: the middle angle (the aircraft's pitch) in (−90°, 90°)
        EXPECT_LT(std::abs(t->deg[1]), 90) << e.id << " middle angle " << t->deg[1];
    }
    EXPECT_GE(middles.size(), 4u) << e.id;
  }
  EXPECT_EQ(exercises, 2);
}

// cosine-entry: the answer is never 0°, 90° or 180° (an entry 0 or ±1 is read, not computed) and takes
// several values.
TEST(ExerciseVariants, ACosineEntryIsNotABareZeroOrOne) {
  LessonExercise e;
  ASSERT_TRUE(exerciseOf(lessonExercises(), "cosine-entry", &e));
  std::set<long> answers;
  int trivial = 0;
  for (int n = 0; n < kSeeds; ++n) {
    const double deg = numbersOf(variantOf(e, n)["expected"])[0];
    answers.insert(std::lround(deg * 1000));
    trivial += std::abs(std::remainder(deg, 90.0)) < 1;
  }
  EXPECT_EQ(trivial, 0);
  EXPECT_GE(answers.size(), 4u);
}

// compose-frames (both exercises, ⁰R₂ and p⁰): the two factors never commute and neither is its own transpose
// (so the product in the wrong order and a transposed factor are real mistakes); the answer is the reference
// product and has an entry to compute (not a signed permutation); the factors turn about all three axes and
// take many values.
TEST(ExerciseVariants, ComposedFramesAreNeitherCommutingNorReadOff) {
  int exercises = 0;
  for (const auto& e : lessonExercises()) {
    if (e.kind != "compose-frames") continue;
    ++exercises;
    std::set<int> axes1, axes2;
    std::set<std::vector<long>> factors;
    for (int n = 0; n < kSeeds; ++n) {
      const Json v = variantOf(e, n);
      const ref::M3 A = valueMatrix(v["values"], "R01"), B = valueMatrix(v["values"], "R12");
      const ref::M3 AB = ref::mul(A, B);
      EXPECT_GT(ref::maxDiff(AB, ref::mul(B, A)), 0.1) << e.id << " " << v["values"].dump();
      EXPECT_GT(ref::maxDiff(A, ref::transpose(A)), 0.1) << e.id << " ⁰R₁ is its own transpose";
      EXPECT_GT(ref::maxDiff(B, ref::transpose(B)), 0.1) << e.id << " ¹R₂ is its own transpose";
      bool toCompute = false;
      for (const auto& row : AB)
        for (double x : row) toCompute |= std::abs(x) > 1e-9 && std::abs(std::abs(x) - 1) > 1e-9;
      EXPECT_TRUE(toCompute) << e.id << ": every entry of ⁰R₂ is 0 or ±1";
      const auto got = numbersOf(v["expected"]);
      if (v["answer"]["type"] == "matrix") {
        EXPECT_LT(ref::maxDiff(matrixOf(got), AB), 1e-5) << e.id;  // the fields print 6 digits
      } else {
        const ref::V3 p = valueVector(v["values"], "p");
        EXPECT_GT(std::abs(p[0]) + std::abs(p[1]) + std::abs(p[2]), 0) << e.id << ": p² = 0";
        const ref::V3 p0 = ref::apply(AB, p);
        EXPECT_LT(ref::maxDiff(ref::V3{got[0], got[1], got[2]}, p0), 1e-5) << e.id;
      }
      // an elementary rotation keeps its axis: the diagonal entry 1
      for (int k = 0; k < 3; ++k) {
        if (std::abs(A[k][k] - 1) < 1e-9) axes1.insert(k);
        if (std::abs(B[k][k] - 1) < 1e-9) axes2.insert(k);
      }
      std::vector<long> key;
      for (const auto& m : {A, B})
        for (const auto& row : m)
          for (double x : row) key.push_back(std::lround(x * 1000));
      factors.insert(key);
    }
    EXPECT_EQ(axes1.size(), 3u) << e.id;
    EXPECT_EQ(axes2.size(), 3u) << e.id;
    EXPECT_GE(factors.size(), 100u) << e.id;
  }
  EXPECT_EQ(exercises, 2);
}

// Lesson 3's kinds (axis, angle, Rodrigues): the axis is a skew direction with integer coordinates
// and an integer length (so u has exact coordinates), never along a coordinate axis nor in a
// coordinate plane; the angle is never 0° and never 180° except in the half-turn exercise, where it
// always is; a vector to rotate is neither along the axis nor across it; both answers of
// same-rotation come up, and so do its half turns. Every check reads the statement's values (or the
// axis the shown matrix turns about, by the reference maths), never the kind's own choices.
namespace {
const std::set<std::string> kAxisAngleKinds = {"matrix-from-axis-angle", "cross-matrix",
                                               "rotate-by-rodrigues",    "angle-from-trace",
                                               "axis-angle-from-matrix", "same-rotation"};

double length(const ref::V3& v) { return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }

// Integer coordinates, none zero, and an integer length.
bool niceSkewDirection(const ref::V3& d) {
  for (double x : d)
    if (x == 0 || x != std::round(x)) return false;
  return std::abs(length(d) - std::round(length(d))) < 1e-12;
}

// The unit axis of a rotation matrix (θ in (0°, 180°]): from R − Rᵀ, or from (R + I)/2 at a half turn.
ref::V3 axisOfMatrix(const ref::M3& R) {
  const ref::V3 w = {R[2][1] - R[1][2], R[0][2] - R[2][0], R[1][0] - R[0][1]};
  if (length(w) > 1e-6) return {w[0] / length(w), w[1] / length(w), w[2] / length(w)};
  int j = 0;
  for (int k = 1; k < 3; ++k)
    if (R[k][k] > R[j][j]) j = k;
  const ref::V3 c = {(R[0][j] + (j == 0)) / 2, (R[1][j] + (j == 1)) / 2, (R[2][j] + (j == 2)) / 2};
  return {c[0] / length(c), c[1] / length(c), c[2] / length(c)};
}
}  // namespace

TEST(ExerciseVariants, AxisAngleExercisesTurnAboutSkewAxesByRealAngles) {
  int exercises = 0;
  for (const auto& e : lessonExercises()) {
    if (!kAxisAngleKinds.count(e.kind)) continue;
    ++exercises;
    const bool halfTurn = e.params.value("halfTurn", false);
    std::set<std::string> axes;
    std::set<long> angles;
    int same = 0, halfTurns = 0;
    for (int n = 0; n < kSeeds; ++n) {
      const Json v = variantOf(e, n);
      const Json& x = v["values"];
      ref::V3 u;
      if (x.contains("direction") || x.contains("direction1")) {
        const ref::V3 d = valueVector(x, x.contains("direction") ? "direction" : "direction1");
        EXPECT_TRUE(niceSkewDirection(d)) << e.id << " " << x.dump();
        u = {d[0] / length(d), d[1] / length(d), d[2] / length(d)};
      } else {
        u = axisOfMatrix(valueMatrix(x, "R"));
      }
      for (double c : u)
        EXPECT_GT(std::abs(c), 0.1) << e.id << ": an axis in a coordinate plane " << x.dump();
      axes.insert(Json(std::vector<long>{std::lround(std::abs(u[0]) * 1e6), std::lround(std::abs(u[1]) * 1e6),
                                         std::lround(std::abs(u[2]) * 1e6)})
                      .dump());
      // The angle the statement shows, or the one the shown matrix turns by (from its trace).
      double deg;
      if (x.contains("angle1")) {
        deg = x["angle1"]["value"];
        same += v["expected"]["choice"] == "same";
        halfTurns += deg == 180;
      } else if (x.contains("angle")) {
        deg = x["angle"]["value"];
      } else if (x.contains("R")) {
        const ref::M3 R = valueMatrix(x, "R");
        deg = std::acos(std::clamp((R[0][0] + R[1][1] + R[2][2] - 1) / 2, -1.0, 1.0)) / kDegToRad;
      } else {
        continue;  // cross-matrix: an axis and no angle
      }
      angles.insert(std::lround(deg));
      EXPECT_GT(std::abs(std::remainder(deg, 360.0)), 1) << e.id << ": the identity";
      if (halfTurn)
        EXPECT_NEAR(deg, 180, 1e-6) << e.id;
      else if (e.kind != "same-rotation")
        EXPECT_GT(std::abs(std::abs(std::remainder(deg, 360.0)) - 180), 1) << e.id << ": a half turn";
      if (x.contains("v")) {  // rotate-by-rodrigues: the part along the axis and the part across both count
        const ref::V3 w = valueVector(x, "v");
        const double along = std::abs(u[0] * w[0] + u[1] * w[1] + u[2] * w[2]);
        EXPECT_GT(along, 0.1 * length(w)) << e.id << " " << x.dump();
        EXPECT_LT(along, 0.99 * length(w)) << e.id << " " << x.dump();
      }
    }
    // Many axes up to sign (5 triples, their orders and signs), and every angle of the step.
    EXPECT_GE(axes.size(), 20u) << e.id;
    if (!halfTurn && e.kind != "cross-matrix") EXPECT_GE(angles.size(), 3u) << e.id;
    if (e.kind == "same-rotation") {
      EXPECT_GT(same, 4 * kSeeds / 10) << e.id;
      EXPECT_LT(same, 6 * kSeeds / 10) << e.id;
      EXPECT_GT(halfTurns, kSeeds / 12) << e.id;
    }
  }
  EXPECT_GE(exercises, 7);
}
