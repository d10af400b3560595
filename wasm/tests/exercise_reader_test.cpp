// The exercise engine reads every answer box with the one number reader (rot/number_reader.hpp):
// a box asks for its unit (degrees for an angle, a plain number otherwise), a refusal is an
// "invalid" result with the reader's code and what it read, never a graded attempt, and
// "2 45" is no longer graded as 90.
#include <gtest/gtest.h>

#include "exercise_spec.hpp"

using namespace rot::exercise;

namespace {

std::string seedOf(const std::string& kind, int n) {
  return seedToHex(deriveSeed("reader-course", "student-" + std::to_string(n), kind, 0));
}

Json gradeFields(const std::string& kind, const std::string& seed, const Json& fields) {
  return grade(kind, Json::object(), seed, {{"fields", fields}}, Json::object());
}

}  // namespace

TEST(ExerciseReader, GenerateListsTheUnitOfEveryBox) {
  const std::string seed = seedOf("axis-angle-from-matrix", 1);
  EXPECT_EQ(generate("axis-angle-from-matrix", Json::object(), seed)["units"],
            (Json{"plain", "plain", "plain", "degrees"}));
  EXPECT_EQ(generate("frame-matrix", Json::object(), seed)["units"],
            Json(std::vector<std::string>(9, "plain")));
  EXPECT_EQ(generate("cosine-entry", Json::object(), seed)["units"], (Json{"degrees"}));
  EXPECT_EQ(generate("matrix-to-euler", Json::object(), seed)["units"],
            (Json{"degrees", "degrees", "degrees"}));
  EXPECT_EQ(generate("is-rotation", Json::object(), seed)["units"], Json::array());
}

TEST(ExerciseReader, FieldUnitsFollowTheAnswerType) {
  using rot::NumberUnit;
  EXPECT_EQ(fieldUnits({{"type", "number"}, {"fields", 1}}), std::vector<NumberUnit>{NumberUnit::Plain});
  EXPECT_EQ(fieldUnits({{"type", "number"}, {"fields", 1}, {"unit", "rad"}}),
            std::vector<NumberUnit>{NumberUnit::Radians});
  EXPECT_EQ(fieldUnits({{"type", "euler"}, {"fields", 3}}), std::vector<NumberUnit>(3, NumberUnit::Degrees));
  EXPECT_EQ(fieldUnits({{"type", "principal-rotation"}, {"fields", 1}, {"unit", "rad"}}),
            std::vector<NumberUnit>{NumberUnit::Radians});
}

TEST(ExerciseReader, ADegreeSignIsAcceptedInABoxOfDegrees) {
  for (int n = 0; n < 20; ++n) {
    const std::string seed = seedOf("cosine-entry", n);
    const Json v = generate("cosine-entry", Json::object(), seed);
    const std::string degrees = v["expected"]["fields"][0].get<std::string>();
    const Json plain = gradeFields("cosine-entry", seed, {degrees});
    const Json signed_ = gradeFields("cosine-entry", seed, {degrees + "°"});
    EXPECT_EQ(plain["status"], "graded");
    EXPECT_EQ(plain["correct"], true) << degrees;
    EXPECT_EQ(signed_, plain) << degrees;
  }
}

TEST(ExerciseReader, PiInABoxOfDegreesIsRefusedWithWhatWasRead) {
  const std::string seed = seedOf("cosine-entry", 2);
  EXPECT_EQ(
      gradeFields("cosine-entry", seed, {"π/2"}),
      (Json{{"status", "invalid"}, {"code", "pi-in-degrees"}, {"field", 0}, {"fragment", "π"}, {"at", 0}}));
}

TEST(ExerciseReader, TwoNumbersInABoxAreRefusedNotMultiplied) {
  const std::string seed = seedOf("cosine-entry", 3);
  // The issue's bug: "2 45" was graded as 90 (and right when 90 was expected).
  const Json g = gradeFields("cosine-entry", seed, {"2 45"});
  EXPECT_EQ(g["status"], "invalid");
  EXPECT_EQ(g["code"], "two-numbers");
  EXPECT_EQ(g["fragment"], "2 45");
}

TEST(ExerciseReader, EachRefusalOfTheIssueIsAnInvalidResultOfTheRightBox) {
  const std::string seed = seedOf("frame-matrix", 4);
  const std::pair<const char*, const char*> cases[] = {
      {"1 2 3", "two-numbers"},           {"1 000", "thousands-separator"},
      {"1.2.3", "second-decimal-point"},  {"0.70 71", "two-numbers"},
      {"1,000.5", "thousands-separator"}, {"cos", "unknown-word"},
      {"90°", "degree-sign-not-allowed"}, {"(1", "unbalanced-parenthesis"},
  };
  for (const auto& [text, code] : cases) {
    Json fields = Json(std::vector<std::string>(9, "0"));
    fields[7] = text;
    const Json g = gradeFields("frame-matrix", seed, fields);
    EXPECT_EQ(g["status"], "invalid") << text;
    EXPECT_EQ(g["code"], code) << text;
    EXPECT_EQ(g["field"], 7) << text;
  }
}

TEST(ExerciseReader, ExactFormsGradeLikeTheirDecimals) {
  // A matrix entry typed as √3/2, sqrt(3)/2, 0,866… reads the same number as its decimal.
  const std::string seed = seedOf("frame-matrix", 5);
  const Json v = generate("frame-matrix", Json::object(), seed);
  const Json expected = grade("frame-matrix", Json::object(), seed, v["expected"], Json::object());
  ASSERT_EQ(expected["correct"], true);
  Json fields = v["expected"]["fields"];
  for (Json& f : fields) {
    const double x = rot::readNumber(f.get<std::string>()).value;
    if (std::abs(x - std::sqrt(3.0) / 2) < 1e-3) f = "√3/2";
    if (std::abs(x + std::sqrt(3.0) / 2) < 1e-3) f = "-sqrt(3)/2";
    if (std::abs(x - 0.5) < 1e-9) f = "0,5";
  }
  EXPECT_EQ(gradeFields("frame-matrix", seed, fields), expected);
}

TEST(ExerciseReader, ReadBoxIsTheReaderWithItsCode) {
  EXPECT_EQ(readBox("2π/3", "radians")["ok"], true);
  EXPECT_NEAR(readBox("2π/3", "radians")["value"].get<double>(), 2 * ref::kPi / 3, 1e-15);
  EXPECT_EQ(readBox("2 45", "degrees"),
            (Json{{"ok", false}, {"code", "two-numbers"}, {"fragment", "2 45"}, {"at", 0}}));
  EXPECT_THROW(readBox("1", "deg"), rot::InvalidInput);
}
