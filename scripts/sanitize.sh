#!/usr/bin/env bash
# Builds the native core, the exercise engine, their GoogleTest suite and the fuzz targets with clang
# under AddressSanitizer and UndefinedBehaviorSanitizer (build/sanitize, incremental), then runs the
# suite once and replays each fuzz target's committed corpus (wasm/fuzz/corpus/): any sanitizer
# report, crash or broken property fails. docs/fuzzing.md says what each target checks.
# -O1, line tables only (enough for the sanitizers' stack traces) and only these targets keep its cost down: it
# compiled in 5 min of CPU with full -g on a loaded machine (docs/fuzzing.md).
set -euo pipefail
cd "$(dirname "$0")/.."

command -v clang++ >/dev/null || { echo "sanitize: clang++ is missing; run scripts/setup.sh" >&2; exit 1; }
flags="-O1 -gline-tables-only -fno-omit-frame-pointer -fsanitize=address,undefined -fno-sanitize-recover=all -fsanitize=fuzzer-no-link"
if [ ! -f build/sanitize/build.ninja ]; then
  cmake -S wasm -B build/sanitize -G Ninja -DCMAKE_BUILD_TYPE=None -DCMAKE_CXX_COMPILER=clang++ \
    -DCMAKE_CXX_FLAGS="$flags" -DROT_FUZZ=ON >/dev/null
fi
targets=(fuzz_number_reader fuzz_grade fuzz_api)
cmake --build build/sanitize --target rotcore_tests "${targets[@]}"

export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:strict_string_checks=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
[ "${1:-}" = "--build-only" ] && exit 0

echo "sanitize: the native test suite under ASan + UBSan"
build/sanitize/rotcore_tests --gtest_brief=1

for target in "${targets[@]}"; do
  corpus="wasm/fuzz/corpus/${target#fuzz_}"
  # -runs=0: run every input of the corpus once, fuzz nothing.
  build/sanitize/fuzz/"$target" -runs=0 -timeout=10 "$corpus" 2>build/sanitize/"$target".log || {
    tail -40 build/sanitize/"$target".log
    echo "sanitize: $target failed on its corpus ($corpus)" >&2
    exit 1
  }
  echo "sanitize: $target replayed $(ls "$corpus" | wc -l) inputs"
done
