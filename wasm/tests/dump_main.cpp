// Prints, one JSON line each, exercise variants and grades for every kind over a range of seeds:
// tests/core/native-wasm.test.js runs the same through WebAssembly and requires identical text,
// so the browser's feedback and a native build can never disagree.
// `rotcore_dump --read`: reads JSON lines [text, unit] on stdin and prints readBox's JSON for each
// (tests/core/number-reader.test.js: the number reader natively and in both wasm modules).
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string>

#include "rot/exercise/exercise.hpp"

using namespace rot::exercise;

int main(int argc, char** argv) {
  if (argc > 1 && std::string(argv[1]) == "--read") {
    for (std::string line; std::getline(std::cin, line);) {
      const Json box = Json::parse(line);
      std::printf("%s\n", readBox(box[0].get<std::string>(), box[1].get<std::string>()).dump().c_str());
    }
    return 0;
  }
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
