#!/usr/bin/env bash
# `npm run fuzz`: builds the libFuzzer targets under ASan + UBSan with libFuzzer's coverage (build/fuzz, a tree of
# its own: CI's build/sanitize has no coverage instrumentation) and runs each for a fixed time
# (FUZZ_SECONDS, 60 by default), starting from its committed corpus. New inputs go to build/fuzz-work/ (the
# committed corpora stay small: docs/fuzzing.md says how to add one); a crash, a sanitizer report, a hang
# (FUZZ_TIMEOUT seconds for one input, 5 by default) or a broken property stops it, with the input saved in
# build/fuzz-artifacts/ and the command to replay it.
# Usage: bash scripts/fuzz.sh [target…]   (targets: number_reader grade api; all by default)
set -euo pipefail
cd "$(dirname "$0")/.."
command -v clang++ >/dev/null || { echo "fuzz: clang++ is missing; run scripts/setup.sh" >&2; exit 1; }
flags="-O1 -gline-tables-only -fno-omit-frame-pointer -fsanitize=address,undefined -fno-sanitize-recover=all -fsanitize=fuzzer-no-link"
# Configured every time (a second or two): a tree configured with other flags is brought up to date.
cmake -S wasm -B build/fuzz -G Ninja -DCMAKE_BUILD_TYPE=None -DCMAKE_CXX_COMPILER=clang++ \
  -DCMAKE_CXX_FLAGS="$flags" -DROT_FUZZ=ON >/dev/null
cmake --build build/fuzz --target fuzz_number_reader fuzz_grade fuzz_api
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
seconds="${FUZZ_SECONDS:-60}"
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(number_reader grade api)
mkdir -p build/fuzz-artifacts
for target in "${targets[@]}"; do
  corpus="wasm/fuzz/corpus/$target"
  [ -d "$corpus" ] || { echo "fuzz: no target \"$target\" (number_reader, grade, api)" >&2; exit 2; }
  mkdir -p "build/fuzz-work/$target"
  echo "fuzz: $target for ${seconds}s"
  if ! build/fuzz/fuzz/"fuzz_$target" -max_total_time="$seconds" -timeout="${FUZZ_TIMEOUT:-5}" \
    -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix=build/fuzz-artifacts/ \
    "build/fuzz-work/$target" "$corpus" 2>"build/fuzz-work/$target.log"; then
    grep -E "PROPERTY VIOLATED|ERROR|runtime error|SUMMARY|Test unit written" "build/fuzz-work/$target.log" | head -20
    echo "fuzz: $target failed; replay with build/fuzz/fuzz/fuzz_$target <the file above> (log: build/fuzz-work/$target.log)" >&2
    exit 1
  fi
  grep -E "^stat::number_of_executed_units|^stat::new_units_added" "build/fuzz-work/$target.log" | tr '\n' ' '
  echo
done
