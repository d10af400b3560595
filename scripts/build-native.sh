#!/usr/bin/env bash
# Builds the rotation core natively with its GoogleTest suite and native benchmark (incremental).
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S wasm -B build/native -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build/native
