#!/usr/bin/env bash
# Installs what the course needs on a fresh Debian machine: system packages (only the missing
# ones, so a second run costs nothing) and the npm packages from the lock file.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/check-node.sh

need=()
have() { dpkg-query -W -f='${Status}' "$1" 2>/dev/null | grep -q 'install ok installed'; }
# clang and libclang-rt-14-dev: the sanitized build and the fuzz targets (scripts/sanitize.sh, docs/fuzzing.md).
for pkg in emscripten libglm-dev nlohmann-json3-dev libgtest-dev cmake ninja-build g++ chromium clang-format \
  clang libclang-rt-14-dev; do
  have "$pkg" || need+=("$pkg")
done
if [ ${#need[@]} -gt 0 ]; then
  echo "setup: installing system packages: ${need[*]}"
  sudo_cmd=""
  [ "$(id -u)" -eq 0 ] || sudo_cmd="sudo"
  if ! { $sudo_cmd apt-get update -qq && DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y -qq \
    --no-install-recommends "${need[@]}"; } >/tmp/mouvements-3d-apt.log 2>&1; then
    echo "setup: could not install ${need[*]} with apt-get (see /tmp/mouvements-3d-apt.log): install them yourself, then rerun" >&2
    exit 1
  fi
fi

# npm ci only when the installed tree is missing or older than the lock file.
if [ ! -d node_modules ] || [ package-lock.json -nt node_modules/.package-lock.json ]; then
  echo "setup: installing npm packages"
  npm ci --no-audit --no-fund --loglevel=error ||
    { echo "setup: npm ci failed (above): check the network to the npm registry, then rerun" >&2; exit 1; }
fi
