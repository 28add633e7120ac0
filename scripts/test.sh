#!/usr/bin/env bash
# Quick start, step 2: install what is missing, build, and run every test (CTest over GoogleTest).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
"$root/scripts/build.sh"
cd "$root/build"
ctest --output-on-failure -j "${MANAVA_JOBS:-$(nproc)}" "$@"
