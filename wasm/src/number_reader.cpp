#include "rot/number_reader.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "rot/conventions.hpp"
#include "rot/types.hpp"

namespace rot {

namespace {

// The text is read in two passes: a lexer cuts it into tokens (each with its place in the text and
// whether a space came before it), then a recursive descent computes the value over
//   expr    := term (('+' | '-') term)*
//   term    := signed (('*' | '×' | '·' | '/' | '÷') signed)*
//   signed  := ('+' | '-') signed | product
//   product := power (power that starts with π, √ or '(')*        — the only implicit product
//   power   := primary ('^' exponent)?        exponent := ('+' | '-') exponent | power
//   primary := number | π | √ exponent | '(' expr ')'
// so "1/2π" is 1/(2π), "-2^2" is -4, and a number right after another factor is refused.

enum class Tok { Number, Pi, Root, Open, Close, Plus, Minus, Times, Divide, Power, Degree, Word, Other, End };

struct Token {
  Tok kind = Tok::End;
  size_t begin = 0, end = 0;  // bytes of the text
  int at = 0;                 // code points before it
  double value = 0;           // a Number's value
  bool integer = false;       // a Number with no separator and no exponent
  size_t digitsBeforeSeparator = 0;
};

struct Refusal {
  ReadingError error;
  size_t begin, end;  // bytes of the fragment (begin == end: the text as a whole)
};

// The symbols a keyboard or a copy from the course gives, in UTF-8.
struct Symbol {
  const char* bytes;
  Tok kind;
};
constexpr Symbol kSymbols[] = {
    {"\xCF\x80", Tok::Pi},          // π
    {"\xE2\x88\x9A", Tok::Root},    // √
    {"\xE2\x88\x92", Tok::Minus},   // − U+2212 minus sign
    {"\xE2\x80\x93", Tok::Minus},   // – U+2013 en dash (pasted from a document)
    {"\xC3\x97", Tok::Times},       // ×
    {"\xC2\xB7", Tok::Times},       // · middle dot
    {"\xE2\x8B\x85", Tok::Times},   // ⋅ U+22C5 dot operator
    {"\xC3\xB7", Tok::Divide},      // ÷
    {"\xC2\xB0", Tok::Degree},      // °
    {"\xC2\xBA", Tok::Degree},      // º masculine ordinal, often typed for a degree sign
    {"\xE2\x81\x84", Tok::Divide},  // ⁄ U+2044 fraction slash
};
// Spaces: ASCII, no-break U+00A0, narrow no-break U+202F and thin U+2009 (French typography).
constexpr const char* kWideSpaces[] = {"\xC2\xA0", "\xE2\x80\xAF", "\xE2\x80\x89"};

bool isDigit(char c) { return c >= '0' && c <= '9'; }
bool isSeparator(char c) { return c == '.' || c == ','; }
bool isLetter(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); }
bool isAsciiSpace(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v';
}

// Bytes of the UTF-8 character at `i` (1 for a stray continuation byte, so the lexer always moves).
size_t charLength(const std::string& s, size_t i) {
  const auto c = static_cast<unsigned char>(s[i]);
  const size_t n = c < 0x80 ? 1 : (c >> 5) == 0x6 ? 2 : (c >> 4) == 0xE ? 3 : (c >> 3) == 0x1E ? 4 : 1;
  return i + n <= s.size() ? n : s.size() - i;
}

bool startsWith(const std::string& s, size_t i, const char* bytes) {
  return s.compare(i, std::char_traits<char>::length(bytes), bytes) == 0;
}

class Lexer {
 public:
  explicit Lexer(const std::string& s) : s_(s) {}

  std::vector<Token> tokens() {
    std::vector<Token> out;
    for (;;) {
      skipSpaces();
      Token t;
      t.begin = i_;
      t.at = at_;
      if (i_ >= s_.size()) {
        t.kind = Tok::End;
        t.end = i_;
        out.push_back(t);
        return out;
      }
      lexOne(t);
      t.end = i_;
      at_ += codePoints(t.begin, t.end);
      out.push_back(t);
    }
  }

  int codePoints(size_t from, size_t to) const {
    int n = 0;
    for (size_t k = from; k < to; ++k)
      if ((static_cast<unsigned char>(s_[k]) & 0xC0) != 0x80) ++n;
    return n;
  }

 private:
  void skipSpaces() {
    for (;;) {
      if (i_ < s_.size() && isAsciiSpace(s_[i_])) {
        ++i_;
        ++at_;
        continue;
      }
      bool wide = false;
      for (const char* space : kWideSpaces)
        if (startsWith(s_, i_, space)) {
          i_ += std::char_traits<char>::length(space);
          ++at_;
          wide = true;
          break;
        }
      if (!wide) return;
    }
  }

  void lexOne(Token& t) {
    const char c = s_[i_];
    if (isDigit(c) || (isSeparator(c) && i_ + 1 < s_.size() && isDigit(s_[i_ + 1]))) return lexNumber(t);
    if (isLetter(c)) {
      while (i_ < s_.size() && isLetter(s_[i_])) ++i_;
      std::string word = s_.substr(t.begin, i_ - t.begin);
      for (char& ch : word) ch = static_cast<char>(ch | 0x20);  // ASCII lower case
      t.kind = word == "pi" ? Tok::Pi : word == "sqrt" ? Tok::Root : Tok::Word;
      return;
    }
    for (const Symbol& symbol : kSymbols)
      if (startsWith(s_, i_, symbol.bytes)) {
        i_ += std::char_traits<char>::length(symbol.bytes);
        t.kind = symbol.kind;
        return;
      }
    ++i_;
    switch (c) {
      case '(':
        t.kind = Tok::Open;
        return;
      case ')':
        t.kind = Tok::Close;
        return;
      case '+':
        t.kind = Tok::Plus;
        return;
      case '-':
        t.kind = Tok::Minus;
        return;
      case '*':
        t.kind = Tok::Times;
        return;
      case '/':
        t.kind = Tok::Divide;
        return;
      case '^':
        t.kind = Tok::Power;
        return;
      default:
        i_ = t.begin + charLength(s_, t.begin);
        t.kind = Tok::Other;
    }
  }

  size_t digits() {
    const size_t from = i_;
    while (i_ < s_.size() && isDigit(s_[i_])) ++i_;
    return i_ - from;
  }

  // digits [sep digits] [e [sign] digits]; a second separator is refused here, as a thousands
  // separator when the groups look like one ("1,000.5", "1.000.000"), else as a second point.
  void lexNumber(Token& t) {
    t.kind = Tok::Number;
    const size_t lead = digits();
    t.digitsBeforeSeparator = lead;
    std::vector<char> separators;
    std::vector<size_t> groups;  // the digits after each separator
    while (i_ < s_.size() && isSeparator(s_[i_])) {
      separators.push_back(s_[i_]);
      ++i_;
      groups.push_back(digits());
    }
    if (separators.size() > 1) {
      bool thousands = lead >= 1 && lead <= 3;
      const bool mixed = separators.back() != separators.front();
      // In "1,000.5" the groups before the last (different) separator are thousands; in
      // "1.000.000" every group is.
      const size_t grouped = mixed ? separators.size() - 1 : separators.size();
      for (size_t k = 0; k < grouped; ++k) {
        thousands = thousands && groups[k] == 3 && separators[k] == separators.front();
      }
      throw Refusal{thousands ? ReadingError::ThousandsSeparator : ReadingError::SecondDecimalPoint, t.begin,
                    i_};
    }
    t.integer = separators.empty();
    if (i_ < s_.size() && (s_[i_] == 'e' || s_[i_] == 'E')) {
      size_t k = i_ + 1;
      if (k < s_.size() && (s_[k] == '+' || s_[k] == '-')) ++k;
      if (k < s_.size() && isDigit(s_[k])) {
        i_ = k;
        digits();
        t.integer = false;
      }
    }
    t.value = decimalValue(t.begin, i_);
  }

  // The value of the literal s_[from, to): its digits as an integer m, scaled by 10^(exponent −
  // decimals). While m < 2^53 and the scale is within 10^±22 both are exact doubles, so one product
  // or quotient is correctly rounded (what strtod gives, without libc's parser in the module);
  // longer literals are within a few ulps (the fuzzer holds it to four), far below any tolerance of the
  // course.
  double decimalValue(size_t from, size_t to) const {
    double mantissa = 0;
    int scale = 0;  // power of ten
    bool fraction = false;
    size_t k = from;
    for (; k < to && s_[k] != 'e' && s_[k] != 'E'; ++k) {
      if (isSeparator(s_[k])) {
        fraction = true;
        continue;
      }
      if (mantissa < 1e17) {
        mantissa = mantissa * 10 + (s_[k] - '0');
        if (fraction) --scale;
      } else if (!fraction) {
        ++scale;  // digits past the 17th only scale an integer part
      }
    }
    if (k < to) {
      ++k;
      const bool negative = s_[k] == '-';
      if (s_[k] == '-' || s_[k] == '+') ++k;
      int exponent = 0;
      for (; k < to; ++k) exponent = std::min(exponent * 10 + (s_[k] - '0'), 100000);
      scale += negative ? -exponent : exponent;
    }
    constexpr double kExactPowers[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,  1e8,  1e9,  1e10, 1e11,
                                       1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
    if (scale >= 0 && scale <= 22) return mantissa * kExactPowers[scale];
    if (scale < 0 && scale >= -22) return mantissa / kExactPowers[-scale];
    // 10^scale below about 1e-308 is subnormal or zero: scale in two steps, so "2.2250738585072014e-308" and
    // the subnormals read as what they print (found by the fuzzer, wasm/fuzz/).
    if (scale < -300) return mantissa * std::pow(10.0, scale + 300) * 1e-300;
    return mantissa * std::pow(10.0, scale);
  }

  const std::string& s_;
  size_t i_ = 0;
  int at_ = 0;
};

class Parser {
 public:
  explicit Parser(const std::vector<Token>& tokens) : t_(tokens) {}

  double read() {
    const double v = expr();
    if (peek().kind == Tok::Close) refuse(ReadingError::UnbalancedParenthesis, peek());
    if (peek().kind != Tok::End) refuse(ReadingError::MissingOperand, peek());
    return v;
  }

 private:
  const Token& peek() const { return t_[k_]; }
  const Token& next() { return t_[k_++]; }
  bool take(Tok kind) {
    if (peek().kind != kind) return false;
    ++k_;
    return true;
  }
  [[noreturn]] static void refuse(ReadingError e, const Token& t) { throw Refusal{e, t.begin, t.end}; }

  double expr() {
    double v = term();
    for (;;) {
      if (take(Tok::Plus))
        v += term();
      else if (take(Tok::Minus))
        v -= term();
      else
        return v;
    }
  }
  double term() {
    double v = signedFactor();
    for (;;) {
      if (take(Tok::Times))
        v *= signedFactor();
      else if (take(Tok::Divide))
        v /= signedFactor();
      else
        return v;
    }
  }
  double signedFactor() {
    if (take(Tok::Minus)) return -signedFactor();
    if (take(Tok::Plus)) return signedFactor();
    return product();
  }
  double product() {
    double v = power();
    for (;;) {
      const Tok kind = peek().kind;
      if (kind == Tok::Pi || kind == Tok::Root || kind == Tok::Open) {
        v *= power();
      } else if (kind == Tok::Number) {
        const Token& left = t_[k_ - 1];
        const Token& right = peek();
        if (left.kind != Tok::Number) refuse(ReadingError::NumberAfterFactor, right);
        // "1 000", "12 345,6": a group of three digits after one to three digits reads as a
        // thousands separator; any other pair of numbers is two numbers.
        const bool thousands =
            left.integer && left.digitsBeforeSeparator <= 3 && right.digitsBeforeSeparator == 3;
        throw Refusal{thousands ? ReadingError::ThousandsSeparator : ReadingError::TwoNumbers, left.begin,
                      right.end};
      } else {
        return v;
      }
    }
  }
  double power() {
    const double base = primary();
    if (!take(Tok::Power)) return base;
    return std::pow(base, exponent());
  }
  double exponent() {
    if (take(Tok::Minus)) return -exponent();
    if (take(Tok::Plus)) return exponent();
    return power();
  }
  double primary() {
    const Token& t = peek();
    switch (t.kind) {
      case Tok::Number:
        ++k_;
        return t.value;
      case Tok::Pi:
        ++k_;
        return kPi;
      case Tok::Root:
        ++k_;
        return std::sqrt(exponent());
      case Tok::Open: {
        ++k_;
        const double v = expr();
        if (!take(Tok::Close)) refuse(ReadingError::UnbalancedParenthesis, t);
        return v;
      }
      case Tok::Close:
        // "()" or "(+)": an operand is missing before the parenthesis closes.
        refuse(ReadingError::MissingOperand, t);
      case Tok::End:
        // Nothing after an operator: the dangling operator is what the student sees.
        refuse(ReadingError::MissingOperand, k_ > 0 ? t_[k_ - 1] : t);
      default:
        refuse(ReadingError::MissingOperand, t);
    }
  }

  const std::vector<Token>& t_;
  size_t k_ = 0;
};

}  // namespace

const char* readingErrorCode(ReadingError error) {
  switch (error) {
    case ReadingError::Empty:
      return "empty";
    case ReadingError::TooLong:
      return "too-long";
    case ReadingError::TwoNumbers:
      return "two-numbers";
    case ReadingError::ThousandsSeparator:
      return "thousands-separator";
    case ReadingError::SecondDecimalPoint:
      return "second-decimal-point";
    case ReadingError::UnknownWord:
      return "unknown-word";
    case ReadingError::UnexpectedCharacter:
      return "unexpected-character";
    case ReadingError::NumberAfterFactor:
      return "number-after-factor";
    case ReadingError::UnbalancedParenthesis:
      return "unbalanced-parenthesis";
    case ReadingError::MissingOperand:
      return "missing-operand";
    case ReadingError::DegreeSignNotAllowed:
      return "degree-sign-not-allowed";
    case ReadingError::DegreeSignNotLast:
      return "degree-sign-not-last";
    case ReadingError::PiInDegrees:
      return "pi-in-degrees";
    case ReadingError::NotFinite:
      return "not-finite";
  }
  return "unknown";
}

NumberUnit numberUnitFromName(const std::string& name) {
  if (name == "plain") return NumberUnit::Plain;
  if (name == "degrees") return NumberUnit::Degrees;
  if (name == "radians") return NumberUnit::Radians;
  throw InvalidInput("unit must be \"plain\", \"degrees\" or \"radians\", got \"" + name + "\"");
}

NumberReading readNumber(const std::string& text, NumberUnit unit) {
  NumberReading r;
  if (text.size() > kMaxReadingLength) {
    r.error = ReadingError::TooLong;
    return r;
  }
  Lexer lexer(text);
  try {
    std::vector<Token> tokens = lexer.tokens();
    if (tokens.size() == 1) throw Refusal{ReadingError::Empty, 0, 0};
    // Words and stray characters first: "abc" is an unknown word wherever it stands.
    for (const Token& t : tokens) {
      if (t.kind == Tok::Word) throw Refusal{ReadingError::UnknownWord, t.begin, t.end};
      if (t.kind == Tok::Other) throw Refusal{ReadingError::UnexpectedCharacter, t.begin, t.end};
    }
    // The unit: a degree sign only last and only where degrees are asked; no π among degrees.
    for (size_t k = 0; k + 1 < tokens.size(); ++k) {
      const Token& t = tokens[k];
      if (t.kind == Tok::Degree && unit != NumberUnit::Degrees)
        throw Refusal{ReadingError::DegreeSignNotAllowed, t.begin, t.end};
      if (t.kind == Tok::Degree && k + 2 != tokens.size())
        throw Refusal{ReadingError::DegreeSignNotLast, t.begin, t.end};
      if (t.kind == Tok::Pi && unit == NumberUnit::Degrees)
        throw Refusal{ReadingError::PiInDegrees, t.begin, t.end};
    }
    if (tokens.size() >= 2 && tokens[tokens.size() - 2].kind == Tok::Degree) {
      if (tokens.size() == 2) throw Refusal{ReadingError::MissingOperand, tokens[0].begin, tokens[0].end};
      tokens.erase(tokens.end() - 2);
    }
    Parser parser(tokens);
    const double v = parser.read();
    // Past kMaxMagnitude the core refuses a number (rot/conventions.hpp): so does the reader, as it refuses
    // ∞.
    if (!std::isfinite(v) || std::abs(v) > kMaxMagnitude) throw Refusal{ReadingError::NotFinite, 0, 0};
    r.ok = true;
    r.value = v;
  } catch (const Refusal& refusal) {
    r.error = refusal.error;
    if (refusal.end > refusal.begin) {
      r.fragment = text.substr(refusal.begin, refusal.end - refusal.begin);
      r.at = lexer.codePoints(0, refusal.begin);
    }
  }
  return r;
}

}  // namespace rot
