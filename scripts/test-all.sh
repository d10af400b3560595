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

phase "native C++ tests under AddressSanitizer + UndefinedBehaviorSanitizer, fuzz corpora replayed"
bash scripts/sanitize.sh

phase "WebAssembly build"
bash scripts/build-wasm.sh

phase "vitest (node, on the WebAssembly build)"
npx vitest run --config vitest.config.js

phase "site build + end-to-end tests in headless Chromium"
npx vite build --logLevel warn
npx vitest run --config vitest.e2e.config.js
phase "done"
