// One program that replays the committed corpora of every fuzz target (scripts/sanitize.sh), so CI builds
// one sanitized executable instead of three libFuzzer ones, and without libFuzzer's coverage
// instrumentation, which only a fuzzing run needs. Each target's source is compiled a second time with
// its LLVMFuzzerTestOneInput renamed (wasm/fuzz/CMakeLists.txt); this calls it once per input, as
// libFuzzer's -runs=0 does. A violated property aborts, a sanitizer report halts: either stops the replay
// with the input named on the line before.
//
// Usage: fuzz_replay <target> <corpus folder or file>...   (targets: number_reader grade api)
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

extern "C" int rotFuzzNumberReader(const uint8_t* data, size_t size);
extern "C" int rotFuzzGrade(const uint8_t* data, size_t size);
extern "C" int rotFuzzApi(const uint8_t* data, size_t size);

namespace {

using Entry = int (*)(const uint8_t*, size_t);

struct Target {
  const char* name;
  Entry entry;
};

constexpr Target kTargets[] = {
    {"number_reader", rotFuzzNumberReader}, {"grade", rotFuzzGrade}, {"api", rotFuzzApi}};

// The files of a folder in name order (a fixed order, so two runs replay alike), or the file itself.
std::vector<std::filesystem::path> inputsOf(const std::filesystem::path& where) {
  std::vector<std::filesystem::path> files;
  if (std::filesystem::is_directory(where)) {
    for (const auto& entry : std::filesystem::directory_iterator(where))
      if (entry.is_regular_file()) files.push_back(entry.path());
    std::sort(files.begin(), files.end());
  } else {
    files.push_back(where);
  }
  return files;
}

}  // namespace

int main(int argc, char** argv) {
  const Target* target = nullptr;
  for (const auto& t : kTargets)
    if (argc >= 2 && std::strcmp(argv[1], t.name) == 0) target = &t;
  if (target == nullptr || argc < 3) {
    std::fprintf(stderr, "usage: fuzz_replay <number_reader|grade|api> <corpus folder or file>...\n");
    return 2;
  }
  size_t replayed = 0;
  for (int i = 2; i < argc; ++i) {
    if (!std::filesystem::exists(argv[i])) {
      std::fprintf(stderr, "fuzz_replay: no such file or folder: %s\n", argv[i]);
      return 2;
    }
    for (const auto& file : inputsOf(argv[i])) {
      std::ifstream in(file, std::ios::binary);
      const std::vector<uint8_t> bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
      // Named before the call: a crash or an abort inside it leaves this line as the last one.
      std::fprintf(stderr, "fuzz_replay %s: %s (%zu bytes)\n", target->name, file.c_str(), bytes.size());
      target->entry(bytes.data(), bytes.size());
      ++replayed;
    }
  }
  std::printf("%zu\n", replayed);
  return 0;
}
