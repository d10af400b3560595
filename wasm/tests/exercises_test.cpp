// The exercise engine over thousands of seeded variants of every kind: the expected answer and
// its equivalent forms grade correct, perturbed answers grade wrong, each misconception's mistake
// (each kind's specification, kinds/<kind>/spec.cpp) fires its detector, and bad input is
// reported, never thrown. The kinds come from the one list the build makes from the folders of kinds/.
#include <gtest/gtest.h>

#include <functional>
#include <map>
#include <set>

#include "exercise_spec.hpp"

using namespace rot;
using namespace rot::exercise;
using namespace rot::exercise::spec;

namespace {
constexpr int kVariants = 2000;

std::string seedOf(const std::string& kind, int n) {
  return seedToHex(deriveSeed("test-course", "student-" + std::to_string(n), kind, 0));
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

TEST(Exercises, EveryLineOfTheListIsADistinctKindWithItsSpecAndCodes) {
  // (A missing make<Kind> or spec<Kind> does not link; two lines naming one kind would share a spec.)
  std::set<std::string> names;
  for (const auto& k : allKinds()) {
    EXPECT_TRUE(names.insert(k->name()).second) << "two kinds are named " << k->name();
    const std::vector<std::string> codes = k->misconceptions();
    EXPECT_EQ(std::set<std::string>(codes.begin(), codes.end()).size(), codes.size()) << k->name();
  }
  EXPECT_EQ(allSpecs().size(), allKinds().size());
}

TEST(Exercises, ExpectedEquivalentPerturbedAndMisconceptionsOverThousandsOfVariants) {
  const auto s = allSpecs();
  for (const auto& k : allKinds()) {
    const KindSpec& spec = s.at(k->name());
    std::map<std::string, int> fired;
    const std::vector<std::string> codes = k->misconceptions();
    const std::set<std::string> declared(codes.begin(), codes.end());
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
      if (!wrong["misconception"].is_null())
        EXPECT_TRUE(declared.count(wrong["misconception"])) << wrong.dump();
      for (const auto& [code, sub] : spec.mistakes(v)) {
        const Json g = gradeOf(sub);
        EXPECT_FALSE(g["correct"].get<bool>()) << k->name() << " " << seed << " " << code;
        EXPECT_EQ(g["misconception"], code)
            << k->name() << " " << seed << " " << sub.dump() << " in " << v.dump();
        EXPECT_TRUE(declared.count(code)) << k->name() << " does not declare " << code;
        ++fired[code];
      }
    }
    // Every code the kind declares is built by its spec and fires.
    for (const std::string& code : declared) EXPECT_TRUE(fired.count(code)) << k->name() << " " << code;
    // Every detector of the kind was exercised on many variants.
    for (const auto& [code, count] : fired) EXPECT_GT(count, kVariants / 20) << k->name() << " " << code;
  }
}

// The loop above draws every kind with its default params; the half turn of axis-angle-from-matrix is a param
// (halfTurn), so its variants go through the same specification here: both axes right, every mistake named,
// and no acos-axis-sign (a half turn is its own inverse, so that mistake cannot be told from the right
// answer).
TEST(Exercises, TheHalfTurnsOfAxisAngleFromMatrixOverThousandsOfVariants) {
  const std::string kind = "axis-angle-from-matrix";
  const Json params = {{"halfTurn", true}};
  const KindSpec spec = allSpecs().at(kind);
  std::map<std::string, int> fired;
  for (int n = 0; n < kVariants; ++n) {
    const std::string seed = seedOf(kind + "-half-turn", n);
    const Json v = generate(kind, params, seed);
    auto gradeOf = [&](const Json& sub) { return grade(kind, params, seed, sub, Json::object()); };
    ASSERT_EQ(numbersOf(v["expected"])[3], 180) << seed;
    EXPECT_TRUE(gradeOf(v["expected"])["correct"].get<bool>()) << seed;
    for (const Json& eq : spec.equivalents(v)) EXPECT_TRUE(gradeOf(eq)["correct"].get<bool>()) << eq.dump();
    for (const auto& [code, sub] : spec.mistakes(v)) {
      EXPECT_NE(code, "acos-axis-sign") << seed;
      EXPECT_EQ(gradeOf(sub)["misconception"], code) << seed << " " << sub.dump();
      ++fired[code];
    }
  }
  EXPECT_EQ(fired["unnormalized"], kVariants);
  EXPECT_EQ(fired["degrees-radians"], kVariants);
}

TEST(Exercises, PartialCreditComesFromTheLessonData) {
  const std::string seed = seedOf("quat-from-axis-angle", 1);
  const Json v = generate("quat-from-axis-angle", Json::object(), seed);
  const auto mistakes = allSpecs().at("quat-from-axis-angle").mistakes(v);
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

TEST(KindValues, BracedListsReadAsNlohmannJsonDoesAndNumbersKeepTheirType) {
  const Value v = {{"type", "matrix"}, {"value", {1.0, 0.5, 0.0}}, {"fields", 9}, {"flag", true}};
  ASSERT_TRUE(v.isObject());
  EXPECT_EQ(v["type"].str(), "matrix");
  EXPECT_TRUE(v["value"].isArray());
  EXPECT_EQ(v["value"].size(), 3u);
  EXPECT_DOUBLE_EQ(v["value"][1].get<double>(), 0.5);
  EXPECT_EQ(v["fields"].type(), Value::Type::Integer);
  EXPECT_EQ(v["value"][0].type(), Value::Type::Number);
  EXPECT_TRUE(v["flag"].get<bool>());
  // not every item a [string, value] pair: an array
  const Value mixed = {{"a", 1}, 2};
  EXPECT_TRUE(mixed.isArray());
  // integers and doubles convert when read as the other, as nlohmann::json does (truncating)
  EXPECT_EQ(Value(2.9).get<int>(), 2);
  EXPECT_DOUBLE_EQ(Value(3).get<double>(), 3.0);
  // a missing member or a wrong type is an InvalidInput with the reason, never undefined behaviour
  EXPECT_THROW(v["nope"], InvalidInput);
  EXPECT_THROW(v["type"].get<double>(), InvalidInput);
  EXPECT_THROW(v["value"][7], InvalidInput);
  // what the engine prints is what the kind built: integer 9, double 1.0 → "9" and "1.0"
  const Json j = generate("frame-matrix", Json::object(), seedOf("frame-matrix", 0));
  EXPECT_TRUE(j["answer"]["fields"].is_number_integer());
  EXPECT_TRUE(j["values"]["i1"]["value"][0].is_number_float());
}
