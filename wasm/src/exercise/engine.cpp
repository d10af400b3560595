#include <algorithm>

#include "kinds/kinds.hpp"  // src/exercise/kinds
#include "rot/checks.hpp"
#include "rot/exercise/exercise.hpp"
#include "rot/number_reader.hpp"

namespace rot::exercise {

const std::vector<std::unique_ptr<Kind>>& allKinds() {
  static const std::vector<std::unique_ptr<Kind>> kinds = makeAllKinds();
  return kinds;
}

namespace {
// The kinds speak Value (kind.hpp, no JSON library); the engine speaks JSON. Integers stay integers
// and doubles doubles both ways, so the text the engine prints is what the kinds' numbers are.
Json toJson(const Value& v) {
  switch (v.type()) {
    case Value::Type::Null:
      return nullptr;
    case Value::Type::Bool:
      return v.get<bool>();
    case Value::Type::Integer:
      return v.get<int64_t>();
    case Value::Type::Number:
      return v.get<double>();
    case Value::Type::String:
      return v.str();
    case Value::Type::Array: {
      Json a = Json::array();
      for (const Value& x : v.items()) a.push_back(toJson(x));
      return a;
    }
    default: {
      Json o = Json::object();
      for (size_t i = 0; i < v.size(); ++i) o[v.keys()[i]] = toJson(v.items()[i]);
      return o;
    }
  }
}

Value fromJson(const Json& j) {
  if (j.is_boolean()) return Value(j.get<bool>());
  if (j.is_number_integer()) return Value(j.get<int64_t>());  // unsigned too: parameters are small
  if (j.is_number_float()) return Value(j.get<double>());
  if (j.is_string()) return Value(j.get<std::string>());
  if (j.is_array()) {
    Value a = Value::array();
    for (const Json& x : j) a.push_back(fromJson(x));
    return a;
  }
  if (j.is_object()) {
    Value o = Value::object();
    for (auto it = j.begin(); it != j.end(); ++it) o[it.key()] = fromJson(*it);
    return o;
  }
  return Value();
}

const Kind& findKind(const std::string& name) {
  for (const auto& k : allKinds())
    if (k->name() == name) return *k;
  throw InvalidInput("unknown exercise kind \"" + name + "\"");
}

// The kind's defaults overlaid with `params`; an unknown key or a value of the wrong type is an
// error of the lesson data, reported with the key.
Json mergeParams(const Kind& kind, const Json& params) {
  Json merged = toJson(kind.defaults());
  if (params.is_null()) return merged;
  if (!params.is_object()) throw InvalidInput("params of \"" + kind.name() + "\" must be an object");
  for (auto it = params.begin(); it != params.end(); ++it) {
    if (!merged.contains(it.key()))
      throw InvalidInput("exercise kind \"" + kind.name() + "\" has no parameter \"" + it.key() + "\"");
    const Json& def = merged[it.key()];
    const bool sameType = (def.is_number() && it->is_number()) || (def.is_string() && it->is_string()) ||
                          (def.is_boolean() && it->is_boolean()) || (def.is_array() && it->is_array());
    if (!sameType)
      throw InvalidInput("parameter \"" + it.key() + "\" of \"" + kind.name() + "\" must be of type " +
                         def.type_name());
    merged[it.key()] = *it;
  }
  return merged;
}

Json invalid(const std::string& code, int field) {
  return {{"status", "invalid"}, {"code", code}, {"field", field}};
}

// The unit of each box of an answer, as the panel shows them (web/exercises/inputs.js reads them
// from generate's "units"): an angle box asks for the statement's unit (degrees unless it says
// "rad"), every other box for a plain number. The reader accepts "90°" only in a box of degrees.
NumberUnit angleUnit(const Json& answer, const char* fallback) {
  const std::string unit = answer.value("unit", fallback);
  return unit == "deg" ? NumberUnit::Degrees : unit == "rad" ? NumberUnit::Radians : NumberUnit::Plain;
}
}  // namespace

std::vector<NumberUnit> fieldUnits(const Json& answer) {
  const size_t count = answer.value("fields", 0);
  const std::string type = answer.value("type", "");
  std::vector<NumberUnit> units(count, NumberUnit::Plain);
  if (type == "number" || type == "principal-rotation" || type == "euler") {
    const NumberUnit unit = angleUnit(answer, type == "number" ? "" : "deg");
    std::fill(units.begin(), units.end(), unit);
  } else if (type == "axis-angle" && count > 0) {
    units.back() = angleUnit(answer, "deg");  // the axis is plain, the angle last
  }
  return units;
}

const char* unitName(NumberUnit unit) {
  switch (unit) {
    case NumberUnit::Degrees:
      return "degrees";
    case NumberUnit::Radians:
      return "radians";
    default:
      return "plain";
  }
}

namespace {
// Reads the submission against the answer's shape; returns an "invalid" result instead on failure.
bool readSubmission(const Json& answer, const Json& submission, Answer& out, Json& error) {
  if (!submission.is_object()) {
    error = invalid("malformed", -1);
    return false;
  }
  const size_t count = answer.value("fields", 0);
  const std::vector<NumberUnit> units = fieldUnits(answer);
  if (count > 0) {
    const auto it = submission.find("fields");
    if (it == submission.end() || !it->is_array() || it->size() != count) {
      error = invalid("wrong-count", -1);
      return false;
    }
    for (size_t i = 0; i < count; ++i) {
      const Json& f = (*it)[i];
      std::string text;
      if (f.is_string()) {
        text = f.get<std::string>();
      } else if (f.is_number()) {
        text = formatNumber(f.get<double>());
      } else {
        error = invalid(f.is_null() ? "empty" : "not-a-number", static_cast<int>(i));
        return false;
      }
      // A refusal of the reader is the student's typing, never an attempt: it says what it read.
      const NumberReading p = readNumber(text, units[i]);
      if (!p.ok) {
        error = invalid(readingErrorCode(p.error), static_cast<int>(i));
        error["fragment"] = p.fragment;
        error["at"] = p.at;
        return false;
      }
      out.numbers.push_back(p.value);
    }
  }
  if (answer.contains("options")) {
    const auto it = submission.find("choice");
    const Json& options = answer["options"];
    if (it == submission.end() || !it->is_string() ||
        std::find(options.begin(), options.end(), *it) == options.end()) {
      error = invalid(it == submission.end() || it->is_null() ? "empty" : "unknown-choice", -1);
      return false;
    }
    out.choice = it->get<std::string>();
  }
  if (answer.contains("items")) {
    const auto it = submission.find("order");
    std::vector<std::string> items = answer["items"].get<std::vector<std::string>>();
    std::vector<std::string> given;
    bool ok = it != submission.end() && it->is_array() && it->size() == items.size();
    if (ok)
      for (const Json& x : *it) ok = ok && x.is_string() && (given.push_back(x.get<std::string>()), true);
    std::vector<std::string> a = items, b = given;
    std::sort(a.begin(), a.end());
    std::sort(b.begin(), b.end());
    if (!ok || a != b) {
      error = invalid("not-a-permutation", -1);
      return false;
    }
    out.order = given;
  }
  return true;
}

Variant makeVariant(const Kind& kind, const Value& merged, const std::string& seedHex) {
  Rng rng(seedFromHex(seedHex));
  return kind.generate(merged, rng);
}
}  // namespace

Json listKinds() {
  Json out = Json::array();
  for (const auto& k : allKinds()) {
    Rng rng(1);
    const Variant v = k->generate(k->defaults(), rng);
    out.push_back({{"kind", k->name()},
                   {"answer", toJson(v.answer)},
                   {"params", toJson(k->defaults())},
                   {"misconceptions", k->misconceptions()}});
  }
  return out;
}

Json generate(const std::string& kindName, const Json& params, const std::string& seedHex) {
  const Kind& kind = findKind(kindName);
  const Variant v = makeVariant(kind, fromJson(mergeParams(kind, params)), seedHex);
  const Json answer = toJson(v.answer);
  Json units = Json::array();
  for (NumberUnit unit : fieldUnits(answer)) units.push_back(unitName(unit));
  return {
      {"values", toJson(v.values)}, {"answer", answer}, {"expected", toJson(v.expected)}, {"units", units}};
}

Json grade(const std::string& kindName, const Json& params, const std::string& seedHex,
           const Json& submission, const Json& partialCredit) {
  const Kind& kind = findKind(kindName);
  const Value merged = fromJson(mergeParams(kind, params));
  if (!partialCredit.is_null() && !partialCredit.is_object())
    throw InvalidInput("partialCredit must be an object of misconception codes to fractions");
  const Variant v = makeVariant(kind, merged, seedHex);
  Answer answer;
  Json error;
  if (!readSubmission(toJson(v.answer), submission, answer, error)) return error;
  const Judgement j = kind.judge(merged, v, answer);
  double score = j.correct ? 1.0 : 0.0;
  if (!j.correct && !j.misconception.empty() && partialCredit.is_object() &&
      partialCredit.contains(j.misconception)) {
    const Json& credit = partialCredit[j.misconception];
    if (!credit.is_number() || credit.get<double>() < 0 || credit.get<double>() > 1)
      throw InvalidInput("partialCredit." + j.misconception + " must be a number in [0, 1]");
    score = credit.get<double>();
  }
  return {{"status", "graded"},
          {"correct", j.correct},
          {"score", score},
          {"misconception", j.misconception.empty() ? Json(nullptr) : Json(j.misconception)}};
}

Json readBox(const std::string& text, const std::string& unit) {
  const NumberReading r = readNumber(text, numberUnitFromName(unit));
  if (r.ok) return {{"ok", true}, {"value", r.value}};
  return {{"ok", false}, {"code", readingErrorCode(r.error)}, {"fragment", r.fragment}, {"at", r.at}};
}

}  // namespace rot::exercise
