// What a kind's test specification (kinds/<kind>/spec.cpp) is, and the helpers the specifications
// share: submissions built from numbers, the statement's values read back, degrees to radians.
// The specifications work on the engine's JSON output with the reference maths (reference.hpp),
// never with the kind's own code.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "../src/exercise/kinds/kinds.hpp"
#include "reference.hpp"
#include "rot/exercise/exercise.hpp"
#include "rot/number_reader.hpp"

namespace rot::exercise::spec {

using Json = nlohmann::json;

/// A kind's equivalent forms of the expected answer (they must grade correct) and its constructed
/// mistakes (misconception code → a submission that must fire exactly that code), per variant.
struct KindSpec {
  std::function<std::vector<Json>(const Json& variant)> equivalents;
  std::function<std::map<std::string, Json>(const Json& variant)> mistakes;
};

inline const double kDegToRad = ref::kPi / 180;

inline Json submit(const std::vector<double>& numbers) {
  Json f = Json::array();
  for (double x : numbers) f.push_back(formatNumber(x));
  return {{"fields", f}};
}
inline std::vector<double> numbersOf(const Json& submission) {
  std::vector<double> v;
  for (const Json& f : submission["fields"]) v.push_back(rot::readNumber(f.get<std::string>()).value);
  return v;
}
inline ref::M3 matrixOf(const std::vector<double>& a) {
  return {{{a[0], a[1], a[2]}, {a[3], a[4], a[5]}, {a[6], a[7], a[8]}}};
}
inline std::vector<double> flat(const ref::M3& m) {
  return {m[0][0], m[0][1], m[0][2], m[1][0], m[1][1], m[1][2], m[2][0], m[2][1], m[2][2]};
}
inline ref::M3 valueMatrix(const Json& values, const char* name) {
  return matrixOf(values[name]["value"].get<std::vector<double>>());
}
inline ref::V3 valueVector(const Json& values, const char* name) {
  const auto v = values[name]["value"].get<std::vector<double>>();
  return {v[0], v[1], v[2]};
}
inline ref::V3 radians(const ref::V3& deg) {
  return {deg[0] * kDegToRad, deg[1] * kDegToRad, deg[2] * kDegToRad};
}
/// The submission `s` with its fields replaced by `numbers`.
inline Json withFields(Json s, const std::vector<double>& numbers) {
  s["fields"] = submit(numbers)["fields"];
  return s;
}
/// The expected answer with every number moved by less than the tolerance.
inline Json nearby(const Json& v) {
  std::vector<double> n = numbersOf(v["expected"]);
  for (double& x : n) x += 0.004;
  return withFields(v["expected"], n);
}

#define ROT_KIND(Factory) KindSpec spec##Factory();
#include "rot_kind_list.hpp"
#undef ROT_KIND

/// Every kind's specification, by kind name, from the one list of kinds.
inline std::map<std::string, KindSpec> allSpecs() {
  std::map<std::string, KindSpec> specs;
#define ROT_KIND(Factory) specs[make##Factory()->name()] = spec##Factory();
#include "rot_kind_list.hpp"
#undef ROT_KIND
  return specs;
}

}  // namespace rot::exercise::spec
