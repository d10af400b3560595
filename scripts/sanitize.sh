#!/usr/bin/env bash
# Builds the native core, the exercise engine, their GoogleTest suite and the fuzz corpora's replay driver with
# clang under AddressSanitizer and UndefinedBehaviorSanitizer (build/sanitize, incremental), then runs the suite
# once and replays each fuzz target's committed corpus (wasm/fuzz/corpus/): any sanitizer report, crash or broken
# property fails. docs/fuzzing.md says what each target checks.
# What keeps its cost down (docs/fuzzing.md measures it): -O1, line tables only (enough for the sanitizers' stack
# traces), no libFuzzer coverage instrumentation (only a fuzzing run needs it: scripts/fuzz.sh builds its own tree),
# and one replay executable for the three targets instead of three libFuzzer ones.
# Usage: bash scripts/sanitize.sh [--build-only]
set -euo pipefail
cd "$(dirname "$0")/.."

command -v clang++ >/dev/null || { echo "sanitize: clang++ is missing; run scripts/setup.sh" >&2; exit 1; }
flags="-O1 -gline-tables-only -fno-omit-frame-pointer -fsanitize=address,undefined -fno-sanitize-recover=all"
# Configured every time (a second or two): a tree configured with other flags is brought up to date.
cmake -S wasm -B build/sanitize -G Ninja -DCMAKE_BUILD_TYPE=None -DCMAKE_CXX_COMPILER=clang++ \
  -DCMAKE_CXX_FLAGS="$flags" -DROT_FUZZ=ON >/dev/null
cmake --build build/sanitize --target rotcore_tests fuzz_replay

export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:strict_string_checks=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
[ "${1:-}" = "--build-only" ] && exit 0

echo "sanitize: the native test suite under ASan + UBSan"
build/sanitize/rotcore_tests --gtest_brief=1

for target in number_reader grade api; do
  corpus="wasm/fuzz/corpus/$target"
  # Every input of the corpus once, fuzzing nothing (as libFuzzer's -runs=0); the log's last line names the input.
  replayed=$(build/sanitize/fuzz/fuzz_replay "$target" "$corpus" 2>build/sanitize/fuzz_"$target".log) || {
    tail -40 build/sanitize/fuzz_"$target".log
    echo "sanitize: the $target fuzz target failed on its corpus ($corpus), on the input named above" >&2
    exit 1
  }
  echo "sanitize: $target replayed $replayed inputs"
done
