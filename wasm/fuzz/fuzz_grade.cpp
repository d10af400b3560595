// Fuzz target: the exercise engine's generate and grade (rot/exercise/exercise.hpp) over kinds,
// parameters, seeds, submissions and partial credits. An input is five lines of text:
//   kind name ("#n" is the n-th kind) / params JSON / seed / submission JSON / partialCredit JSON
// and the submission "@expected" stands for the variant's own expected answer.
// What must hold:
//  - an unknown kind, bad parameters or a bad seed are refused with rot::InvalidInput, by generate
//    and by grade alike; nothing else is ever thrown (libFuzzer reports any other exception);
//  - a variant is deterministic and all its numbers are finite;
//  - a submission, whatever it holds, never throws: it is graded or reported invalid, with a code
//    and the index of the box at fault (or -1);
//  - a grade's score is in [0, 1], 1 exactly when correct, 0 when wrong with no misconception;
//  - the variant's expected answer is graded correct;
//  - a partial credit is refused only when it is not an object of fractions in [0, 1].
#include <sstream>

#include "fuzz_support.hpp"
#include "rot/checks.hpp"
#include "rot/exercise/exercise.hpp"

namespace {

using fuzz::fail;
using rot::exercise::Json;

// NaN and ±∞ print as null in JSON: a variant's number must be a finite number, and one that is not
// is caught where it is made (a Value holding NaN becomes a JSON number here, checked below).
void requireFiniteNumbers(const Json& j, const std::string& where) {
  if (j.is_number_float() && !std::isfinite(j.get<double>()))
    fail("generate", where + " holds a non-finite number");
  if (j.is_structured())
    for (const Json& x : j) requireFiniteNumbers(x, where);
}

void requireWellFormedGrade(const Json& g, size_t fields) {
  const std::string status = g.value("status", "");
  if (status == "invalid") {
    if (!g["code"].is_string() || g["code"].get<std::string>().empty()) fail("grade", "invalid with no code");
    const int field = g["field"].get<int>();
    if (field < -1 || field >= static_cast<int>(fields))
      fail("grade", "invalid names a box that does not exist");
    return;
  }
  if (status != "graded") fail("grade", "status is neither graded nor invalid: " + g.dump());
  const double score = g["score"].get<double>();
  const bool correct = g["correct"].get<bool>();
  if (!(score >= 0 && score <= 1)) fail("grade", "score outside [0, 1]");
  if (correct != (score == 1.0) && correct) fail("grade", "correct with a score below 1");
  if (!correct && g["misconception"].is_null() && score != 0)
    fail("grade", "partial credit with no misconception");
  if (!correct && score == 1.0) fail("grade", "a wrong answer scored 1");
}

std::vector<std::string> lines(const std::string& text, size_t n) {
  std::vector<std::string> out;
  std::istringstream in(text);
  std::string line;
  while (out.size() < n && std::getline(in, line)) out.push_back(line);
  out.resize(n);
  return out;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::vector<std::string> part = lines(std::string(reinterpret_cast<const char*>(data), size), 5);
  std::string kind = part[0];
  const auto& kinds = rot::exercise::allKinds();
  if (kind.size() > 1 && kind[0] == '#')
    kind = kinds[std::strtoul(kind.c_str() + 1, nullptr, 10) % kinds.size()]->name();
  Json params = Json::parse(part[1], nullptr, false);
  if (params.is_discarded()) params = nullptr;  // the bindings refuse text that is not JSON before the engine
  const std::string& seed = part[2];
  Json submission = Json::parse(part[3], nullptr, false);
  Json credit = Json::parse(part[4], nullptr, false);
  if (credit.is_discarded()) credit = nullptr;

  Json variant;
  try {
    variant = rot::exercise::generate(kind, params, seed);
  } catch (const rot::InvalidInput&) {
    // What generate refuses, grade refuses the same way, whatever the submission.
    try {
      rot::exercise::grade(kind, params, seed, submission.is_discarded() ? Json::object() : submission,
                           nullptr);
    } catch (const rot::InvalidInput&) {
      return 0;
    }
    fail("grade", "graded a variant that generate refuses");
  }
  if (variant.dump() != rot::exercise::generate(kind, params, seed).dump())
    fail("generate", "two variants of one (kind, params, seed) differ");
  requireFiniteNumbers(variant, "the variant");
  const size_t fields = variant["answer"].value("fields", 0);

  const Json expected = rot::exercise::grade(kind, params, seed, variant["expected"], nullptr);
  if (!(expected["status"] == "graded" && expected["correct"] == true))
    fail("grade", "the variant's expected answer is not graded correct: " + expected.dump() + " for " +
                      variant.dump());

  if (part[3] == "@expected") submission = variant["expected"];
  if (submission.is_discarded()) return 0;  // the bindings answer "malformed" before the engine
  const Json plain = rot::exercise::grade(kind, params, seed, submission, nullptr);
  requireWellFormedGrade(plain, fields);
  try {
    const Json withCredit = rot::exercise::grade(kind, params, seed, submission, credit);
    requireWellFormedGrade(withCredit, fields);
    if (withCredit["status"] != plain["status"] ||
        withCredit.value("correct", false) != plain.value("correct", false))
      fail("grade", "a partial credit changed the verdict");
  } catch (const rot::InvalidInput&) {
    const bool badShape = !credit.is_null() && !credit.is_object();
    const Json misconception = plain.value("misconception", Json());
    bool badValue = false;
    if (credit.is_object() && misconception.is_string() &&
        credit.contains(misconception.get<std::string>())) {
      const Json& c = credit[misconception.get<std::string>()];
      badValue = !c.is_number() || !(c.get<double>() >= 0 && c.get<double>() <= 1);
    }
    if (!badShape && !badValue)
      fail("grade", "refused a partial credit that is an object of fractions in [0, 1]");
  }
  return 0;
}
