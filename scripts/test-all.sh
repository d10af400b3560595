#!/usr/bin/env bash
# Every test of the course, from a fresh clone: installs, builds, then runs the native C++ tests,
# the vitest suites (core through WebAssembly, lessons, grader) and the end-to-end browser tests.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh

echo "== lint"
npx eslint .
npx prettier --check . >/dev/null || { npx prettier --check .; exit 1; }
bash scripts/clang-format-check.sh
node scripts/generate-core-api.js --check && npx tsc -p tsconfig.core.json

echo "== native C++ tests"
bash scripts/build-native.sh
ctest --test-dir build/native --output-on-failure

echo "== native C++ tests under AddressSanitizer + UndefinedBehaviorSanitizer, fuzz corpora replayed"
bash scripts/sanitize.sh

echo "== WebAssembly build"
bash scripts/build-wasm.sh

echo "== vitest (node, on the WebAssembly build)"
npx vitest run --config vitest.config.js

echo "== site build + end-to-end tests in headless Chromium"
npx vite build --logLevel warn
npx vitest run --config vitest.e2e.config.js
