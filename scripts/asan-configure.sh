#!/usr/bin/env bash
# Configures build-asan/: clang, ASan + UBSan on every target, libFuzzer instrumentation and the
# fuzz/ targets. Shared by scripts/test-asan.sh and scripts/fuzz.sh so that CI compiles it once.
# The reasoning layers above world (perspective, situation, affordance, manipulation) are left out
# unless MANAVA_ASAN_FULL=1: their inputs are scenes, which the world loaders already guard.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
skip="perspective;situation;affordance;manipulation"
[ "${MANAVA_ASAN_FULL:-0}" = "1" ] && skip=""
cmake -S "$root" -B "$root/build-asan" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_COMPILER=clang++ -DMANAVA_SANITIZE=address,undefined -DMANAVA_FUZZ=ON \
  -DMANAVA_BUILD_BENCH=OFF -DMANAVA_SKIP_LAYERS="$skip" >/dev/null
