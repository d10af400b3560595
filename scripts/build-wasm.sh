#!/usr/bin/env bash
# Builds the rotation core and the exercise engine to WebAssembly (ES modules + .wasm in web/core/gen/), incrementally.
set -euo pipefail
cd "$(dirname "$0")/.."
# emcc's JS optimizer needs Debian's acorn (TOOLCHAIN.md).
export NODE_PATH=/usr/share/nodejs
if [ ! -f build/wasm/build.ninja ]; then
  emcmake cmake -S wasm -B build/wasm -G Ninja -DCMAKE_BUILD_TYPE=Release \
    -DCMAKE_CROSSCOMPILING_EMULATOR=/usr/bin/node >/dev/null
fi
cmake --build build/wasm --target rotcore_wasm exercise_wasm
