#!/usr/bin/env bash
# Quick start, step 1: install what is missing, build, run `manava demo` on the default scene.
# Its files go to build/manava-demo/ unless --out says otherwise (never into the source tree).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
"$root/scripts/build.sh"
out=(--out "$root/build/manava-demo")
for a in "$@"; do
  [ "$a" = "--out" ] && out=()
done
"$root/build/bin/manava" demo "${out[@]}" "$@"
