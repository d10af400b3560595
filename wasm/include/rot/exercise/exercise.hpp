// The exercise engine: a kind (kind.hpp) makes a variant from (parameters, seed) and judges an
// answer against it; the engine parses what the student typed, applies the lesson's partial credit
// and returns codes (their words are lesson data). docs/exercises.md is the reference of the protocol.
//
// Everything crossing to JS is JSON (nlohmann::json here, plain objects in JS), so the browser's
// instant feedback and the instructor's grader run exactly this code on exactly these inputs.
#pragma once

#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "rot/exercise/kind.hpp"
#include "rot/exercise/random.hpp"
#include "rot/number_reader.hpp"
#include "rot/types.hpp"

namespace rot::exercise {

using Json = nlohmann::json;

/// Every kind, in a fixed order.
const std::vector<std::unique_ptr<Kind>>& allKinds();

/// [{ kind, answer, params, misconceptions }] for every kind (answer: the answer type of a sample
/// variant; misconceptions: the codes its grades can carry).
Json listKinds();

/// The variant of `kind` for `params` (merged over the defaults) and a seed (16 hex digits).
Json generate(const std::string& kind, const Json& params, const std::string& seedHex);

/// Grades a submission { fields: [...], choice?, order? } of the variant (kind, params, seed).
/// Returns { status: "invalid", code, field, fragment?, at? } (fragment and at: what the number
/// reader refused in that box, rot/number_reader.hpp) or { status: "graded", correct, score, misconception }
/// (codes only: their words are lesson data). Bad submissions never throw; bad kinds/params do.
Json grade(const std::string& kind, const Json& params, const std::string& seedHex, const Json& submission,
           const Json& partialCredit);

/// The unit each box of an answer asks for (an angle box: the answer's "unit", degrees by default;
/// any other box: a plain number). generate() lists them as "units" for the panel.
std::vector<NumberUnit> fieldUnits(const Json& answer);

/// "plain", "degrees" or "radians".
const char* unitName(NumberUnit unit);

/// What the reader makes of one box as the student types: { ok: true, value } or
/// { ok: false, code, fragment, at }. `unit` is a name of unitName's (throws on another).
Json readBox(const std::string& text, const std::string& unit);

}  // namespace rot::exercise
