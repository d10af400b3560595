// The exercise engine: a kind makes a variant from (parameters, seed) and judges an answer against
// it; the engine parses what the student typed, applies the lesson's partial credit and words the
// result. docs/exercises.md is the reference of the protocol.
//
// Everything crossing to JS is JSON (nlohmann::json here, plain objects in JS), so the browser's
// instant feedback and the instructor's grader run exactly this code on exactly these inputs.
#pragma once

#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "rot/exercise/random.hpp"
#include "rot/types.hpp"

namespace rot::exercise {

using Json = nlohmann::json;

/// A variant as the kind makes it.
struct Variant {
  Json values;    ///< name → { type, value }: what the statement shows
  Json answer;    ///< { type, fields, … }: what the student answers (docs/exercises.md)
  Json expected;  ///< the correct answer, in the form of a submission (for the worked solution)
  Json hidden;    ///< whatever the kind needs to judge, regenerated from the seed, never shown
};

/// A parsed submission: the numbers of the fields, and the choice or order if the type has one.
struct Answer {
  std::vector<double> numbers;
  std::string choice;
  std::vector<std::string> order;
};

/// A kind's verdict. `misconception` is a code of docs/exercises.md, or empty.
struct Judgement {
  bool correct = false;
  std::string misconception;
};

/// One exercise type: a small unit in src/exercise/kinds/.
class Kind {
 public:
  virtual ~Kind() = default;
  virtual std::string name() const = 0;
  /// Every misconception code judge() can return (docs/exercises.md lists them all; the native
  /// tests check that judge returns no other and that the kind's spec fires each one).
  virtual std::vector<std::string> misconceptions() const = 0;
  /// The parameters the kind takes, with their defaults (any other key is an error).
  virtual Json defaults() const = 0;
  virtual Variant generate(const Json& params, Rng& rng) const = 0;
  virtual Judgement judge(const Json& params, const Variant& variant, const Answer& answer) const = 0;
};

/// Every kind, in a fixed order.
const std::vector<std::unique_ptr<Kind>>& allKinds();

/// [{ kind, answer, params, misconceptions }] for every kind (answer: the answer type of a sample
/// variant; misconceptions: the codes its grades can carry).
Json listKinds();

/// The variant of `kind` for `params` (merged over the defaults) and a seed (16 hex digits).
Json generate(const std::string& kind, const Json& params, const std::string& seedHex);

/// Grades a submission { fields: [...], choice?, order? } of the variant (kind, params, seed).
/// Returns { status: "invalid", code, field } or { status: "graded", correct, score, misconception }
/// (codes only: their words are lesson data). Bad submissions never throw; bad kinds/params do.
Json grade(const std::string& kind, const Json& params, const std::string& seedHex, const Json& submission,
           const Json& partialCredit);

}  // namespace rot::exercise
