#include "rot/exercise/parse.hpp"

#include <cctype>
#include <cmath>
#include <cstdlib>

#include "rot/types.hpp"

namespace rot::exercise {

namespace {
// Recursive descent over:  expr := term (('+'|'-') term)* ; term := unary (('*'|'/'|implicit) unary)* ;
// unary := ('+'|'-') unary | power ; power := atom ('^' unary)? ;
// atom := number | 'pi' | 'π' | ('sqrt'|'√') atom | '(' expr ')'.
class Parser {
 public:
  explicit Parser(const std::string& s) : s_(s) {}

  bool parse(double& out) {
    if (!expr(out)) return false;
    skip();
    return pos_ == s_.size();
  }

 private:
  void skip() {
    while (pos_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[pos_]))) ++pos_;
  }
  bool eat(const std::string& token) {
    skip();
    if (s_.compare(pos_, token.size(), token) == 0) {
      pos_ += token.size();
      return true;
    }
    return false;
  }
  bool startsAtom() {
    skip();
    if (pos_ >= s_.size()) return false;
    const char c = s_[pos_];
    return std::isdigit(static_cast<unsigned char>(c)) || c == '.' || c == '(' ||
           s_.compare(pos_, 2, "pi") == 0 || s_.compare(pos_, 2, "\xCF\x80") == 0 ||
           s_.compare(pos_, 4, "sqrt") == 0 || s_.compare(pos_, 3, "\xE2\x88\x9A") == 0;
  }
  bool expr(double& v) {
    if (!term(v)) return false;
    for (;;) {
      double r;
      if (eat("+")) {
        if (!term(r)) return false;
        v += r;
      } else if (eat("-") || eat("\xE2\x88\x92")) {  // '-' or the minus sign U+2212
        if (!term(r)) return false;
        v -= r;
      } else {
        return true;
      }
    }
  }
  bool term(double& v) {
    if (!unary(v)) return false;
    for (;;) {
      double r;
      if (eat("*") || eat("\xC3\x97") || eat("\xC2\xB7")) {  // *, ×, ·
        if (!unary(r)) return false;
        v *= r;
      } else if (eat("/")) {
        if (!unary(r)) return false;
        v /= r;
      } else if (startsAtom()) {  // implicit product: "2pi", "2√3"
        if (!power(r)) return false;
        v *= r;
      } else {
        return true;
      }
    }
  }
  bool unary(double& v) {
    if (eat("-") || eat("\xE2\x88\x92")) {
      if (!unary(v)) return false;
      v = -v;
      return true;
    }
    if (eat("+")) return unary(v);
    return power(v);
  }
  bool power(double& v) {
    if (!atom(v)) return false;
    if (eat("^")) {
      double e;
      if (!unary(e)) return false;
      v = std::pow(v, e);
    }
    return true;
  }
  bool atom(double& v) {
    skip();
    if (eat("(")) return expr(v) && eat(")");
    if (eat("pi") || eat("\xCF\x80")) {
      v = kPi;
      return true;
    }
    if (eat("sqrt") || eat("\xE2\x88\x9A")) {
      if (!atom(v)) return false;
      v = std::sqrt(v);
      return true;
    }
    // A decimal: digits with one '.' or ',' (a comma is the French decimal separator).
    const size_t start = pos_;
    std::string digits;
    bool point = false;
    while (pos_ < s_.size()) {
      const char c = s_[pos_];
      if (std::isdigit(static_cast<unsigned char>(c))) {
        digits += c;
      } else if ((c == '.' || c == ',') && !point) {
        digits += '.';
        point = true;
      } else {
        break;
      }
      ++pos_;
    }
    if (digits.empty() || digits == ".") {
      pos_ = start;
      return false;
    }
    // An exponent: 1e-3, 2.5E4.
    if (pos_ < s_.size() && (s_[pos_] == 'e' || s_[pos_] == 'E')) {
      size_t p = pos_ + 1;
      std::string exp = "e";
      if (p < s_.size() && (s_[p] == '-' || s_[p] == '+')) exp += s_[p++];
      size_t d = p;
      while (d < s_.size() && std::isdigit(static_cast<unsigned char>(s_[d]))) ++d;
      if (d > p) {
        exp += s_.substr(p, d - p);
        digits += exp;
        pos_ = d;
      }
    }
    v = std::strtod(digits.c_str(), nullptr);
    return true;
  }

  const std::string& s_;
  size_t pos_ = 0;
};
}  // namespace

ParsedNumber parseNumber(const std::string& text) {
  ParsedNumber r;
  bool blank = true;
  for (char c : text)
    if (!std::isspace(static_cast<unsigned char>(c))) blank = false;
  if (blank) {
    r.error = ParseError::Empty;
    return r;
  }
  if (text.size() > 200) {
    r.error = ParseError::NotANumber;
    return r;
  }
  Parser p(text);
  if (!p.parse(r.value)) {
    r.error = ParseError::NotANumber;
    return r;
  }
  if (!std::isfinite(r.value)) r.error = ParseError::NotFinite;
  return r;
}

}  // namespace rot::exercise
