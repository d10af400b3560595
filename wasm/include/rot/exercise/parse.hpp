// What a student types into one answer box, read as a number: decimals with "." or "," (French),
// fractions, products, parentheses, sqrt(…) or √…, pi or π — "√2/2", "-1/2", "0,866", "2pi/3".
#pragma once

#include <optional>
#include <string>

namespace rot::exercise {

/// Why a field did not parse.
enum class ParseError { Empty, NotANumber, NotFinite };

struct ParsedNumber {
  double value = 0;
  std::optional<ParseError> error;
};

/// Parses one field. Never throws: bad text is an error value, so it never counts as an attempt.
ParsedNumber parseNumber(const std::string& text);

}  // namespace rot::exercise
