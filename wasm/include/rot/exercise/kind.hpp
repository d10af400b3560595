// The interface of an exercise kind: a kind makes a variant from (parameters, seed) and judges a
// parsed answer against it. Deliberately free of any JSON library (values are rot::exercise::Value),
// so a kind, which sees only this header and kind_tools.hpp, compiles in about a second; the engine
// (exercise.hpp, engine.cpp) does the JSON. docs/exercises.md is the reference of the protocol.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "rot/exercise/random.hpp"
#include "rot/exercise/value.hpp"
#include "rot/types.hpp"

namespace rot::exercise {

/// A variant as the kind makes it.
struct Variant {
  Value values;    ///< name → { type, value }: what the statement shows
  Value answer;    ///< { type, fields, … }: what the student answers (docs/exercises.md)
  Value expected;  ///< the correct answer, in the form of a submission (for the worked solution)
  Value hidden;    ///< whatever the kind needs to judge, regenerated from the seed, never shown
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
  virtual Value defaults() const = 0;
  virtual Variant generate(const Value& params, Rng& rng) const = 0;
  virtual Judgement judge(const Value& params, const Variant& variant, const Answer& answer) const = 0;
};

}  // namespace rot::exercise
