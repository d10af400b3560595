// Fuzz target: the number reader (rot/number_reader.hpp) over any bytes a box can hold, in each of
// its three units, and over every double printed back as text. What must hold:
//  - it never throws and gives the same reading twice;
//  - a reading is a finite number, of a text of at most kMaxReadingLength bytes that is not empty;
//  - a refusal has a code, a position inside the text (or -1) and a fragment taken from the text;
//  - the exercise engine's readBox says exactly what readNumber says (one reader everywhere);
//  - any finite double printed with 17 significant digits reads back within four units in the last
//    place (subnormals and −0 included), and one past the core's range (1e100) is refused: the reader's own
//    decimal conversion (no strtod in the module) rounds a 17-digit mantissa and a power of ten, each within
//    about an ulp.
#include <cstring>

#include "fuzz_support.hpp"
#include "rot/conventions.hpp"
#include "rot/exercise/exercise.hpp"
#include "rot/number_reader.hpp"

namespace {

using fuzz::fail;

int codePoints(const std::string& s) {
  int n = 0;
  for (unsigned char c : s)
    if ((c & 0xC0) != 0x80) ++n;
  return n;
}

bool sameReading(const rot::NumberReading& a, const rot::NumberReading& b) {
  return a.ok == b.ok && std::memcmp(&a.value, &b.value, sizeof a.value) == 0 && a.error == b.error &&
         a.fragment == b.fragment && a.at == b.at;
}

void checkText(const std::string& text, rot::NumberUnit unit) {
  const char* unitName = rot::exercise::unitName(unit);
  rot::NumberReading r;
  try {
    r = rot::readNumber(text, unit);
  } catch (const std::exception& e) {
    fail("readNumber", std::string("threw: ") + e.what());
  }
  if (!sameReading(r, rot::readNumber(text, unit))) fail("readNumber", "two readings of one text differ");
  const rot::exercise::Json box = rot::exercise::readBox(text, unitName);
  if (r.ok) {
    if (!std::isfinite(r.value)) fail("readNumber", "read a number that is not finite");
    if (text.size() > rot::kMaxReadingLength) fail("readNumber", "read a text longer than the limit");
    if (!(box["ok"] == true && box["value"].get<double>() == r.value))
      fail("readBox", "disagrees with readNumber on an accepted text");
    return;
  }
  const std::string code = rot::readingErrorCode(r.error);
  if (code.empty()) fail("readNumber", "refused with no code");
  if (r.at < -1 || r.at > codePoints(text)) fail("readNumber", "refusal placed outside the text");
  if (text.find(r.fragment) == std::string::npos) fail("readNumber", "fragment not taken from the text");
  if (!(box["ok"] == false && box["code"] == code && box["fragment"] == r.fragment && box["at"] == r.at))
    fail("readBox", "disagrees with readNumber on a refused text");
}

// A double as a person would paste it: 17 significant digits, read back as a plain number.
void checkPrinted(double x) {
  if (!std::isfinite(x)) return;
  char text[40];
  std::snprintf(text, sizeof text, "%.17g", x);
  const rot::NumberReading r = rot::readNumber(text, rot::NumberUnit::Plain);
  if (std::abs(x) > rot::kMaxMagnitude * (1 + 1e-15)) {
    if (r.ok) fail("readNumber", std::string("read a number past the core's range: ") + text);
    return;
  }
  if (std::abs(x) >= rot::kMaxMagnitude * (1 - 1e-15)) return;  // at the edge: either way
  if (!r.ok) fail("readNumber", std::string("refused the printed double ") + text);
  const double ulp = std::nextafter(std::abs(x), INFINITY) - std::abs(x);
  if (!(std::abs(r.value - x) <= 4 * ulp))
    fail("readNumber", std::string("read ") + text + " as " + fuzz::exact(r.value));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  for (rot::NumberUnit unit : {rot::NumberUnit::Plain, rot::NumberUnit::Degrees, rot::NumberUnit::Radians})
    checkText(text, unit);
  if (size >= sizeof(double)) {
    double x;
    std::memcpy(&x, data, sizeof x);
    checkPrinted(x);
  }
  for (double x : fuzz::kHostile) checkPrinted(x);
  return 0;
}
