// The exercise engine's module (docs/exercises.md): five functions, JSON text in and out, so what
// the browser grades and what the instructor's grader grades are the same computation on the same
// bytes. Its own wasm, apart from the rotation core's, so that a lesson page loads the engine (and
// the JSON library) only when an exercise opens. web/core/exercise-engine.js is its facade.
#include <emscripten/bind.h>
#include <emscripten/val.h>

#include <exception>
#include <string>

#include "rot/checks.hpp"
#include "rot/exercise/exercise.hpp"
#include "rot/rot.hpp"

namespace {

using rot::exercise::Json;

// A C++ exception reaches JS as an Error carrying its message (TOOLCHAIN.md), never a bare number.
template <auto Fn>
struct Guarded;

template <typename R, typename... Args, R (*Fn)(Args...)>
struct Guarded<Fn> {
  static R call(Args... args) {
    try {
      return Fn(args...);
    } catch (const std::exception& e) {
      emscripten::val::global("Error").new_(std::string(e.what())).throw_();
    }
  }
};

Json parseJson(const std::string& text, const char* what) {
  Json j = Json::parse(text, nullptr, false);
  if (j.is_discarded()) throw rot::InvalidInput(std::string(what) + " is not valid JSON");
  return j;
}

// The core's version: the engine is built from the very core C++ the rotation module is.
std::string version() { return rot::kCoreVersion; }
std::string exerciseKinds() { return rot::exercise::listKinds().dump(); }
std::string exerciseSeed(const std::string& courseId, const std::string& studentId,
                         const std::string& exerciseId, int attempt) {
  return rot::exercise::seedToHex(rot::exercise::deriveSeed(courseId, studentId, exerciseId, attempt));
}
std::string exerciseGenerate(const std::string& kind, const std::string& paramsJson,
                             const std::string& seed) {
  return rot::exercise::generate(kind, parseJson(paramsJson, "params"), seed).dump();
}
std::string exerciseGrade(const std::string& kind, const std::string& paramsJson, const std::string& seed,
                          const std::string& submissionJson, const std::string& partialCreditJson) {
  // A submission that is not JSON is the student's (or the file's) fault: an invalid answer, not an error.
  const Json submission = Json::parse(submissionJson, nullptr, false);
  if (submission.is_discarded()) return R"({"status":"invalid","code":"malformed","field":-1})";
  return rot::exercise::grade(kind, parseJson(paramsJson, "params"), seed, submission,
                              parseJson(partialCreditJson, "partialCredit"))
      .dump();
}

// What the one number reader makes of a box as the student types (the panel's "read as …").
std::string exerciseReadBox(const std::string& text, const std::string& unit) {
  return rot::exercise::readBox(text, unit).dump();
}

}  // namespace

EMSCRIPTEN_BINDINGS(exercise_engine) {
  emscripten::function("version", &Guarded<&version>::call);
  emscripten::function("exerciseKinds", &Guarded<&exerciseKinds>::call);
  emscripten::function("exerciseSeed", &Guarded<&exerciseSeed>::call);
  emscripten::function("exerciseGenerate", &Guarded<&exerciseGenerate>::call);
  emscripten::function("exerciseGrade", &Guarded<&exerciseGrade>::call);
  emscripten::function("exerciseReadBox", &Guarded<&exerciseReadBox>::call);
}
