#!/usr/bin/env bash
# Every test of the course, from a fresh clone: installs, builds, then runs the native C++ tests,
# the vitest suites (core through WebAssembly, lessons, grader) and the end-to-end browser tests.
set -euo pipefail
cd "$(dirname "$0")/.."
# Each phase says how long the one before it took, so that a slow CI run shows where its time went.
phase() { echo "== $1 (at ${SECONDS} s)"; }
bash scripts/setup.sh

phase "lint"
npx eslint .
npx prettier --check . >/dev/null || { npx prettier --check .; exit 1; }
bash scripts/clang-format-check.sh
node scripts/generate-core-api.js --check && npx tsc -p tsconfig.core.json

phase "native C++ tests"
bash scripts/build-native.sh
# Each test is its own process (gtest_discover_tests): one per core.
ctest --test-dir build/native --output-on-failure -j "$(nproc)"

# The sanitized build and run, and the WebAssembly build, at the same time (CI time, docs/testing.md): each has
# stretches that keep one core only (the sanitized suite's run, the corpora's replays, emcc's links and wasm-opt),
# which the other fills. The sanitizer's output is kept in a log and shown once both are done.
phase "native C++ tests under AddressSanitizer + UndefinedBehaviorSanitizer, fuzz corpora replayed; WebAssembly build"
mkdir -p build
# setsid: its own process group, so that if the wasm build fails (set -e leaves here) the sanitizer's whole tree (its
# ninja and compilers too) is stopped rather than left running after the script.
setsid bash scripts/sanitize.sh >build/sanitize.log 2>&1 &
sanitizer=$!
trap 'kill -- "-$sanitizer" 2>/dev/null || true' EXIT
bash scripts/build-wasm.sh
phase "WebAssembly build done; waiting for the sanitizer"
if ! wait "$sanitizer"; then
  cat build/sanitize.log
  echo "test-all: the sanitized tests failed (above; the whole log is build/sanitize.log)" >&2
  exit 1
fi
trap - EXIT
grep '^sanitize:' build/sanitize.log

phase "vitest (node, on the WebAssembly build)"
npx vitest run --config vitest.config.js

phase "site build + end-to-end tests in headless Chromium"
npx vite build --logLevel warn
npx vitest run --config vitest.e2e.config.js
phase "done"
