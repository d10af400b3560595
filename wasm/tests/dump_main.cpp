// Prints, one JSON line each, exercise variants and grades for every kind over a range of seeds:
// tests/core/native-wasm.test.js runs the same through WebAssembly and requires identical text,
// so the browser's feedback and a native build can never disagree.
#include <cstdio>
#include <cstdlib>

#include "rot/exercise/exercise.hpp"

using namespace rot::exercise;

int main(int argc, char** argv) {
  const int seeds = argc > 1 ? std::atoi(argv[1]) : 50;
  for (const auto& kind : allKinds()) {
    for (int n = 0; n < seeds; ++n) {
      const std::string seed =
          seedToHex(deriveSeed("native-wasm", "student-" + std::to_string(n), kind->name(), n % 3));
      const Json v = generate(kind->name(), Json::object(), seed);
      const Json right = grade(kind->name(), Json::object(), seed, v["expected"], Json::object());
      Json line = {{"kind", kind->name()}, {"seed", seed}, {"variant", v}, {"grade", right}};
      std::printf("%s\n", line.dump().c_str());
    }
  }
  return 0;
}
