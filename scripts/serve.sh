#!/usr/bin/env bash
# Builds the course and serves the static site (no network needed); prints the URL.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build-wasm.sh
npx vite build --logLevel warn
port="${PORT:-4173}"
echo "The course is at http://127.0.0.1:${port}/ (Ctrl-C stops it)"
exec npx vite preview --port "$port" --strictPort --host 127.0.0.1
