#!/usr/bin/env bash
# npm run bench: builds what it needs, then measures the same batches natively, in WebAssembly
# under node and with three.js's own maths, side by side in one run.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build-native.sh >/dev/null
bash scripts/build-wasm.sh >/dev/null
NODE_PATH=/usr/share/nodejs cmake --build build/wasm --target rotcore_bench_wasm rotcore_skinning_bench_wasm >/dev/null
node bench/core-bench.mjs "$@"
# Lesson 7's skinning: LBS and DLB of 10,000 and 100,000 vertices per frame, side by side (bench/skinning-bench.mjs).
node bench/skinning-bench.mjs
node bench/grader-bench.mjs
# The built site's page loads in headless Chromium (bench/page-load.mjs).
npx vite build --logLevel warn
node bench/page-load.mjs
# The S³ view dragged with 1000, 5000 and 20000 points: frame times and where the main thread's time goes.
node bench/s3-frame-rate.mjs
