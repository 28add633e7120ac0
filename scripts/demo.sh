#!/usr/bin/env bash
# Quick start, step 1: install what is missing, build, run `manava demo` on the default scene.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
"$root/scripts/build.sh"
"$root/build/bin/manava" demo "$@"
