#!/usr/bin/env bash
# Installs missing packages, then configures and builds manava (Release) into ./build.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
"$root/scripts/install-deps.sh"
# The viewer's front end (three.js, uPlot, esbuild) from the committed lockfile; CMake bundles it
# and embeds it into `manava`. Skipped when node_modules already matches the lockfile.
web="$root/apps/viewer/web"
if ! cmp -s "$web/package-lock.json" "$web/node_modules/.manava-lock" 2>/dev/null; then
  command -v npm >/dev/null || { echo "build: npm is missing (scripts/install-deps.sh installs nodejs and npm)" >&2; exit 1; }
  (cd "$web" && npm ci --no-audit --no-fund --loglevel=error) ||
    { echo "build: 'npm ci' failed in apps/viewer/web (the viewer's front end); see the npm output above" >&2; exit 1; }
  cp "$web/package-lock.json" "$web/node_modules/.manava-lock"
fi
jobs="${MANAVA_JOBS:-$(nproc)}"
cmake -S "$root" -B "$root/build" -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$root/build" -j "$jobs"
