#!/usr/bin/env bash
# Exits 0 when the `node` on PATH is at least the version package.json's "engines" asks for; otherwise prints one
# line saying what was found and how to get a suitable Node, and exits 1. Run first by scripts/setup.sh (so before
# npm, which an old Node cannot run the build with); tests/site/setup-node.test.js runs it with a fake `node`.
set -euo pipefail
cd "$(dirname "$0")/.."
# "node": ">=20.19" in package.json, read without Node (which may be the very thing that is missing).
wanted=$(sed -n 's/.*"node": *">=\([0-9][0-9.]*\)".*/\1/p' package.json | head -1)
hint="install Node ${wanted} or newer (Debian 12's own nodejs is 18, too old: use the NodeSource packages, nvm or nodejs.org), then rerun"
if ! command -v node >/dev/null 2>&1; then
  echo "setup: Node.js is missing: ${hint}" >&2
  exit 1
fi
found=$(node --version 2>/dev/null || true)
# v20.19.1 → 20 19 1; anything unreadable counts as too old.
IFS=. read -r major minor _ <<<"${found#v}"
IFS=. read -r want_major want_minor <<<"$wanted"
if ! [[ "$major" =~ ^[0-9]+$ && "${minor:-}" =~ ^[0-9]+$ ]] ||
  ((major < want_major || (major == want_major && minor < ${want_minor:-0}))); then
  echo "setup: Node.js ${found:-of unknown version} is too old for this course (vite 8 needs ${wanted} or newer): ${hint}" >&2
  exit 1
fi
