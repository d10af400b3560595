// The course's one reader of a number a person types: every exercise box (the exercise engine) and
// every widget field (the rotation core's `readNumber`) goes through it, so a text means the same
// number everywhere, or is refused everywhere with the same reason.
//
// What it reads (docs/conventions.md, "Numbers typed by a student"):
//  - decimals with a point or a comma, "0.5" and "0,5" (a comma is always the decimal separator),
//    an exponent "1e-3", the signs "-" and "−";
//  - exact forms: "√3/2", "sqrt(3)/2", "2pi/3", "2π/3", "-π/4", "(1+√5)/2", "2^0.5", "1/2", "2×3";
//  - an implicit product only where a mathematician writes one: before π, before a root and
//    before a parenthesis ("2π", "3√2", "2(1+1)"); it binds tighter than "/" ("1/2π" = 1/(2π));
//  - a trailing degree sign "90°" where degrees are asked.
// What it refuses, saying what it read and why: two numbers in one box ("2 45", "0.70 71"),
// thousands separators ("1 000", "1,000.5"), a second decimal point ("1.2.3"), unknown words
// ("abc", "NaN"), a number after π or ")" ("π2"), an unbalanced parenthesis, a missing operand,
// a value that is not finite ("1/0", "√-1"), π in a box of degrees, a degree sign elsewhere.
#pragma once

#include <string>

namespace rot {

/// The unit the box asks for. It decides only what the reader accepts, never converts: in a box of
/// degrees "90°" and "90" both read 90, π is refused (an angle in radians: type 90); in a box of
/// radians or of a plain number a degree sign is refused.
enum class NumberUnit { Plain, Degrees, Radians };

/// Why a text was refused. Each has a stable machine code (`readingErrorCode`).
enum class ReadingError {
  Empty,                  // "empty": nothing but spaces
  TooLong,                // "too-long": more than kMaxReadingLength bytes
  TwoNumbers,             // "two-numbers": "2 45", "1 2 3", "0.70 71"
  ThousandsSeparator,     // "thousands-separator": "1 000", "1,000.5", "1.000.000"
  SecondDecimalPoint,     // "second-decimal-point": "1.2.3", "1,5,3"
  UnknownWord,            // "unknown-word": "abc", "NaN", "x"
  UnexpectedCharacter,    // "unexpected-character": "#", "%", "="
  NumberAfterFactor,      // "number-after-factor": "π2", "(1)2", "√2 3" is TwoNumbers
  UnbalancedParenthesis,  // "unbalanced-parenthesis": "(1", "1)"
  MissingOperand,         // "missing-operand": "2*", "/3", "√", "-"
  DegreeSignNotAllowed,   // "degree-sign-not-allowed": "90°" where radians or a plain number is asked
  DegreeSignNotLast,      // "degree-sign-not-last": "9°0", "°90"
  PiInDegrees,            // "pi-in-degrees": "π/2" where degrees are asked
  NotFinite,              // "not-finite": "1/0", "√-1", "10^400"
};

/// The longest text read (bytes): a box holds one number, not an essay.
constexpr std::size_t kMaxReadingLength = 200;

/// What `readNumber` made of a text: `ok` and its `value`, or the refusal: `error`, and where:
/// `fragment` is the part of the text the refusal is about ("45" in "2 45", "abc", "1,000.5"),
/// `at` its position in characters (Unicode code points, as a JS string of BMP characters counts),
/// or -1 for the text as a whole.
struct NumberReading {
  bool ok = false;
  double value = 0;
  ReadingError error = ReadingError::Empty;
  std::string fragment;
  int at = -1;
};

/// Reads one box. Never throws: every text gets a reading.
NumberReading readNumber(const std::string& text, NumberUnit unit = NumberUnit::Plain);

/// The machine code of a refusal ("two-numbers"…), the same in C++, in JS and in submission files.
const char* readingErrorCode(ReadingError error);

/// "plain", "degrees" or "radians" as a NumberUnit; throws rot::InvalidInput on another name.
NumberUnit numberUnitFromName(const std::string& name);

}  // namespace rot
