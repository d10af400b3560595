// The one number reader (rot/number_reader.hpp): one test per case of issue 12, item 1, and the
// edges around them. Expected values are literals or computed here with <cmath>, never by the reader.
#include "rot/number_reader.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <random>
#include <set>
#include <string>

#include "reference.hpp"
#include "rot/types.hpp"

using rot::NumberUnit;
using rot::ReadingError;
using rot::readNumber;

namespace {

::testing::AssertionResult reads(const std::string& text, double expected,
                                 NumberUnit unit = NumberUnit::Plain) {
  const rot::NumberReading r = readNumber(text, unit);
  if (!r.ok)
    return ::testing::AssertionFailure() << '"' << text << "\" refused: " << rot::readingErrorCode(r.error)
                                         << " at " << r.at << " \"" << r.fragment << '"';
  if (std::abs(r.value - expected) > 1e-15 * std::max(1.0, std::abs(expected)))
    return ::testing::AssertionFailure() << '"' << text << "\" read " << r.value << ", expected " << expected;
  return ::testing::AssertionSuccess();
}

::testing::AssertionResult refuses(const std::string& text, ReadingError error, const std::string& fragment,
                                   int at, NumberUnit unit = NumberUnit::Plain) {
  const rot::NumberReading r = readNumber(text, unit);
  if (r.ok)
    return ::testing::AssertionFailure() << '"' << text << "\" read " << r.value << " instead of a refusal";
  if (r.error != error || r.fragment != fragment || r.at != at)
    return ::testing::AssertionFailure()
           << '"' << text << "\" refused as " << rot::readingErrorCode(r.error) << " at " << r.at << " \""
           << r.fragment << "\", expected " << rot::readingErrorCode(error) << " at " << at << " \""
           << fragment << '"';
  return ::testing::AssertionSuccess();
}

const double kPi = ref::kPi;

}  // namespace

// --- what the issue lists as refused -------------------------------------------------------------

TEST(NumberReader, TwoNumbersSeparatedBySpaceAreRefusedNotMultiplied) {
  EXPECT_TRUE(refuses("2 45", ReadingError::TwoNumbers, "2 45", 0));  // was read 90
}
TEST(NumberReader, ThreeNumbersAreRefusedAtTheFirstPair) {
  EXPECT_TRUE(refuses("1 2 3", ReadingError::TwoNumbers, "1 2", 0));  // was read 6
}
TEST(NumberReader, ASpaceBeforeAGroupOfThreeDigitsIsAThousandsSeparator) {
  EXPECT_TRUE(refuses("1 000", ReadingError::ThousandsSeparator, "1 000", 0));
  EXPECT_TRUE(refuses("12 345,6", ReadingError::ThousandsSeparator, "12 345,6", 0));
  // the French typographer's narrow no-break space U+202F
  EXPECT_TRUE(
      refuses("1\xE2\x80\xAF"
              "000",
              ReadingError::ThousandsSeparator,
              "1\xE2\x80\xAF"
              "000",
              0));
}
TEST(NumberReader, ASecondDecimalPointIsRefused) {
  EXPECT_TRUE(refuses("1.2.3", ReadingError::SecondDecimalPoint, "1.2.3", 0));
  EXPECT_TRUE(refuses("1,5,3", ReadingError::SecondDecimalPoint, "1,5,3", 0));
  EXPECT_TRUE(refuses("1.2,3", ReadingError::SecondDecimalPoint, "1.2,3", 0));
}
TEST(NumberReader, ADecimalSplitBySpaceIsTwoNumbers) {
  EXPECT_TRUE(refuses("0.70 71", ReadingError::TwoNumbers, "0.70 71", 0));
}
TEST(NumberReader, ACommaAndAPointTogetherAreAThousandsSeparator) {
  EXPECT_TRUE(refuses("1,000.5", ReadingError::ThousandsSeparator, "1,000.5", 0));
  EXPECT_TRUE(refuses("1.000,5", ReadingError::ThousandsSeparator, "1.000,5", 0));
  EXPECT_TRUE(refuses("1,000,000", ReadingError::ThousandsSeparator, "1,000,000", 0));
  EXPECT_TRUE(refuses("-2,000.25", ReadingError::ThousandsSeparator, "2,000.25", 1));
}
TEST(NumberReader, UnknownWordsAreRefusedWithTheWord) {
  EXPECT_TRUE(refuses("abc", ReadingError::UnknownWord, "abc", 0));
  EXPECT_TRUE(refuses("NaN", ReadingError::UnknownWord, "NaN", 0));
  EXPECT_TRUE(refuses("inf", ReadingError::UnknownWord, "inf", 0));
  EXPECT_TRUE(refuses("2 cos(3)", ReadingError::UnknownWord, "cos", 2));
  EXPECT_TRUE(refuses("2x", ReadingError::UnknownWord, "x", 1));
  EXPECT_TRUE(refuses("2e", ReadingError::UnknownWord, "e", 1));
  EXPECT_TRUE(refuses("√2/2 rad", ReadingError::UnknownWord, "rad", 5));  // positions count characters
}
TEST(NumberReader, StrayCharactersAreRefusedWithTheCharacter) {
  EXPECT_TRUE(refuses("50%", ReadingError::UnexpectedCharacter, "%", 2));
  EXPECT_TRUE(refuses("x=1", ReadingError::UnknownWord, "x", 0));
  EXPECT_TRUE(refuses("1=1", ReadingError::UnexpectedCharacter, "=", 1));
  EXPECT_TRUE(refuses("π≈3", ReadingError::UnexpectedCharacter, "≈", 1));
}

// --- what the issue lists as read ----------------------------------------------------------------

TEST(NumberReader, ZeroCommaFiveIsAHalf) { EXPECT_TRUE(reads("0,5", 0.5)); }
TEST(NumberReader, NinetyDegreesWhereDegreesAreAsked) { EXPECT_TRUE(reads("90°", 90, NumberUnit::Degrees)); }
TEST(NumberReader, TwoPiIsAProduct) { EXPECT_TRUE(reads("2π", 2 * ref::kPi, NumberUnit::Radians)); }
TEST(NumberReader, ThreeRootTwoIsAProduct) { EXPECT_TRUE(reads("3√2", 3 * std::sqrt(2.0))); }
TEST(NumberReader, TwoBeforeAParenthesisIsAProduct) { EXPECT_TRUE(reads("2(1+1)", 4)); }

TEST(NumberReader, DecimalsWithAPointOrAComma) {
  EXPECT_TRUE(reads("0,5", 0.5));
  EXPECT_TRUE(reads("0.5", 0.5));
  EXPECT_TRUE(reads(",5", 0.5));
  EXPECT_TRUE(reads("-12,75", -12.75));
  EXPECT_TRUE(reads(" 3 ", 3));
  EXPECT_TRUE(reads("1e-3", 1e-3));
  EXPECT_TRUE(reads("2.5E4", 25000));
  EXPECT_TRUE(
      reads("\xE2\x88\x92"
            "0,25",
            -0.25));  // the minus sign U+2212
  // A comma is always the decimal separator: "1,000" is one (the box shows "read as 1").
  EXPECT_TRUE(reads("1,000", 1));
}
TEST(NumberReader, RootOfThreeOverTwo) {
  EXPECT_TRUE(reads("√3/2", std::sqrt(3.0) / 2));
  EXPECT_TRUE(reads("-√3/2", -std::sqrt(3.0) / 2));
  EXPECT_TRUE(reads("√(3)/2", std::sqrt(3.0) / 2));
}
TEST(NumberReader, SqrtOfThreeOverTwo) {
  EXPECT_TRUE(reads("sqrt(3)/2", std::sqrt(3.0) / 2));
  EXPECT_TRUE(reads("SQRT(3)/2", std::sqrt(3.0) / 2));
  EXPECT_TRUE(reads("1/sqrt(2)", 1 / std::sqrt(2.0)));
}
TEST(NumberReader, TwoPiOverThreeInLetters) { EXPECT_TRUE(reads("2pi/3", 2 * kPi / 3)); }
TEST(NumberReader, TwoPiOverThreeWithTheLetterPi) { EXPECT_TRUE(reads("2π/3", 2 * kPi / 3)); }
TEST(NumberReader, MinusPiOverFour) {
  EXPECT_TRUE(reads("-π/4", -kPi / 4));
  EXPECT_TRUE(reads("-pi/4", -kPi / 4));
}
TEST(NumberReader, ImplicitProductsWhereAMathematicianWritesThem) {
  EXPECT_TRUE(reads("2π", 2 * kPi));
  EXPECT_TRUE(reads("2 π", 2 * kPi));
  EXPECT_TRUE(reads("3√2", 3 * std::sqrt(2.0)));
  EXPECT_TRUE(reads("2(1+1)", 4));
  EXPECT_TRUE(reads("(1+1)(2+1)", 6));
  EXPECT_TRUE(reads("√2√2", 2));
  EXPECT_TRUE(reads("ππ", kPi * kPi));
  // the implicit product binds tighter than a division, as on paper
  EXPECT_TRUE(reads("1/2π", 1 / (2 * kPi)));
}
TEST(NumberReader, ANumberAfterAnotherFactorIsNotAProduct) {
  EXPECT_TRUE(refuses("π2", ReadingError::NumberAfterFactor, "2", 1));
  EXPECT_TRUE(refuses("(1)2", ReadingError::NumberAfterFactor, "2", 3));
  EXPECT_TRUE(refuses("√2 3", ReadingError::TwoNumbers, "2 3", 1));
}
TEST(NumberReader, ExplicitOperators) {
  EXPECT_TRUE(reads("(1+2)*3", 9));
  EXPECT_TRUE(reads("2×3", 6));
  EXPECT_TRUE(reads("2·3", 6));
  EXPECT_TRUE(reads("1 - 1/2", 0.5));
  EXPECT_TRUE(reads("2^0.5", std::sqrt(2.0)));
  EXPECT_TRUE(reads("-2^2", -4));
  EXPECT_TRUE(reads("2^-1", 0.5));
  EXPECT_TRUE(reads("(1+√5)/2", (1 + std::sqrt(5.0)) / 2));
  EXPECT_TRUE(reads("2*-3", -6));
}

// --- units ---------------------------------------------------------------------------------------

TEST(NumberReader, ADegreeSignWhereDegreesAreAsked) {
  EXPECT_TRUE(reads("90°", 90, NumberUnit::Degrees));
  EXPECT_TRUE(reads("90", 90, NumberUnit::Degrees));
  EXPECT_TRUE(reads("-12,5 °", -12.5, NumberUnit::Degrees));
  EXPECT_TRUE(reads("45º", 45, NumberUnit::Degrees));  // the ordinal sign a keyboard gives for °
  EXPECT_TRUE(reads("180/4°", 45, NumberUnit::Degrees));
}
TEST(NumberReader, ADegreeSignElsewhereIsRefused) {
  EXPECT_TRUE(refuses("90°", ReadingError::DegreeSignNotAllowed, "°", 2, NumberUnit::Radians));
  EXPECT_TRUE(refuses("0,5°", ReadingError::DegreeSignNotAllowed, "°", 3, NumberUnit::Plain));
  EXPECT_TRUE(refuses("9°0", ReadingError::DegreeSignNotLast, "°", 1, NumberUnit::Degrees));
  EXPECT_TRUE(refuses("°90", ReadingError::DegreeSignNotLast, "°", 0, NumberUnit::Degrees));
  EXPECT_TRUE(refuses("°", ReadingError::MissingOperand, "°", 0, NumberUnit::Degrees));
}
TEST(NumberReader, PiInABoxOfDegreesIsRefusedNotConverted) {
  EXPECT_TRUE(refuses("π/2", ReadingError::PiInDegrees, "π", 0, NumberUnit::Degrees));
  EXPECT_TRUE(refuses("pi/2", ReadingError::PiInDegrees, "pi", 0, NumberUnit::Degrees));
  EXPECT_TRUE(reads("π/2", kPi / 2, NumberUnit::Radians));
  EXPECT_TRUE(reads("√2/2", std::sqrt(2.0) / 2, NumberUnit::Degrees));  // a root is a number, in any box
}
TEST(NumberReader, UnitNames) {
  EXPECT_EQ(rot::numberUnitFromName("degrees"), NumberUnit::Degrees);
  EXPECT_EQ(rot::numberUnitFromName("radians"), NumberUnit::Radians);
  EXPECT_EQ(rot::numberUnitFromName("plain"), NumberUnit::Plain);
  EXPECT_THROW(rot::numberUnitFromName("deg"), rot::InvalidInput);
}

// --- malformed expressions -----------------------------------------------------------------------

TEST(NumberReader, EmptyAndOverlongTexts) {
  EXPECT_TRUE(refuses("", ReadingError::Empty, "", -1));
  EXPECT_TRUE(refuses(" \t\xC2\xA0", ReadingError::Empty, "", -1));
  EXPECT_TRUE(refuses(std::string(201, '1'), ReadingError::TooLong, "", -1));
  EXPECT_TRUE(reads(std::string(200, '0'), 0));
}
TEST(NumberReader, UnbalancedParentheses) {
  EXPECT_TRUE(refuses("(1", ReadingError::UnbalancedParenthesis, "(", 0));
  EXPECT_TRUE(refuses("((((1", ReadingError::UnbalancedParenthesis, "(", 3));
  EXPECT_TRUE(refuses("1)", ReadingError::UnbalancedParenthesis, ")", 1));
  EXPECT_TRUE(refuses(std::string(200, '('), ReadingError::MissingOperand, "(", 199));
}
TEST(NumberReader, MissingOperands) {
  EXPECT_TRUE(refuses("2*", ReadingError::MissingOperand, "*", 1));
  EXPECT_TRUE(refuses("/3", ReadingError::MissingOperand, "/", 0));
  EXPECT_TRUE(refuses("√", ReadingError::MissingOperand, "√", 0));
  EXPECT_TRUE(refuses("-", ReadingError::MissingOperand, "-", 0));
  EXPECT_TRUE(refuses("2**3", ReadingError::MissingOperand, "*", 2));
  EXPECT_TRUE(refuses("()", ReadingError::MissingOperand, ")", 1));
}
TEST(NumberReader, ValuesThatAreNotFinite) {
  EXPECT_TRUE(refuses("1/0", ReadingError::NotFinite, "", -1));
  EXPECT_TRUE(refuses("√-1", ReadingError::NotFinite, "", -1));
  EXPECT_TRUE(refuses("10^400", ReadingError::NotFinite, "", -1));
  EXPECT_TRUE(refuses("1e999", ReadingError::NotFinite, "", -1));
}
TEST(NumberReader, EveryErrorHasItsOwnCode) {
  std::set<std::string> codes;
  for (int e = 0; e <= static_cast<int>(ReadingError::NotFinite); ++e)
    codes.insert(rot::readingErrorCode(static_cast<ReadingError>(e)));
  EXPECT_EQ(codes.size(), static_cast<size_t>(ReadingError::NotFinite) + 1);
  EXPECT_EQ(codes.count("unknown"), 0u);
}

TEST(NumberReader, DecimalsAreTheCorrectlyRoundedDoubleStrtodGives) {
  // The reader converts literals itself (no libc parser in the module): against strtod for what
  // people type (up to 15 significant digits, a comma or a point, an exponent now and then).
  std::mt19937_64 rng(12);
  for (int n = 0; n < 20000; ++n) {
    const int digits = 1 + static_cast<int>(rng() % 15);
    std::string literal;
    for (int d = 0; d < digits; ++d) literal += static_cast<char>('0' + rng() % 10);
    const size_t point = rng() % (literal.size() + 1);
    if (point < literal.size()) literal.insert(point, 1, '.');
    const bool exponent = rng() % 5 == 0;
    if (exponent) literal += "e" + std::to_string(static_cast<int>(rng() % 40) - 20);
    const double expected = std::strtod(literal.c_str(), nullptr);
    std::string comma = literal;
    for (char& c : comma)
      if (c == '.') c = ',';
    const rot::NumberReading point_ = readNumber(literal), comma_ = readNumber(comma);
    ASSERT_TRUE(point_.ok) << literal;
    EXPECT_EQ(comma_.value, point_.value) << comma;
    // Exact while the scale is within 10^±22 (every literal without an exponent here); beyond, within an ulp
    // or two.
    if (exponent)
      EXPECT_NEAR(point_.value, expected, 4.5e-16 * std::abs(expected)) << literal;
    else
      EXPECT_EQ(point_.value, expected) << literal;
  }
}
