#!/usr/bin/env bash
# Builds the libFuzzer targets of fuzz/ with clang under ASan + UBSan (into build-asan/, see
# asan-configure.sh) and runs each for SECONDS (default 60) from its committed seed corpus
# (fuzz/corpus/<target>). New inputs go to build-asan/fuzz-corpus/<target> (not committed);
# crashes, leaks and timeouts to build-asan/fuzz-findings/<target>/ and make the script fail.
# Usage: scripts/fuzz.sh [SECONDS] [TARGET...]
#        scripts/fuzz.sh replay [TARGET...]   runs every committed corpus file once (no fuzzing:
#        the CI check that no seed or recorded finding crashes, leaks or takes over 10 s again)
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
seconds="${1:-60}"
shift || true
mode=fuzz
if [ "$seconds" = "replay" ]; then mode=replay; fi
targets=("$@")
if [ ${#targets[@]} -eq 0 ]; then
  targets=(fuzz_scene_yaml fuzz_urdf fuzz_mesh fuzz_world_stream fuzz_map fuzz_tracks_csv fuzz_params)
fi
build="$root/build-asan"
jobs="${MANAVA_JOBS:-$(nproc)}"
"$root/scripts/asan-configure.sh"
cmake --build "$build" -j "$jobs" --target "${targets[@]}"
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:allocator_may_return_null=1"
# Leaks inside Assimp's importers (not manava's): see fuzz/lsan.supp for why and how narrow.
export LSAN_OPTIONS="suppressions=$root/fuzz/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
status=0
if [ "$mode" = "replay" ]; then
  for t in "${targets[@]}"; do
    files=("$root/fuzz/corpus/$t"/*)
    start=$(date +%s)
    if ! "$build/bin/$t" -timeout=10 -rss_limit_mb=2048 "${files[@]}" >"$build/replay-$t.log" 2>&1; then
      echo "fuzz replay: $t FAILED (see $build/replay-$t.log)"
      tail -n 30 "$build/replay-$t.log"
      status=1
    fi
    echo "fuzz replay: $t, ${#files[@]} inputs, $(( $(date +%s) - start )) s"
  done
  exit $status
fi
for t in "${targets[@]}"; do
  work="$build/fuzz-corpus/$t"
  findings="$build/fuzz-findings/$t"
  mkdir -p "$work" "$findings"
  echo "fuzz: $t for ${seconds} s"
  if ! (cd "$findings" && "$build/bin/$t" -max_total_time="$seconds" -timeout=5 -rss_limit_mb=2048 \
        -max_len=65536 -print_final_stats=1 "$work" "$root/fuzz/corpus/$t" >"$findings/log.txt" 2>&1); then
    echo "fuzz: $t FAILED (see $findings/log.txt)"
    tail -n 30 "$findings/log.txt"
    status=1
  fi
  grep -E "^stat::number_of_executed_units|^stat::peak_rss_mb|^#[0-9]+ *DONE" "$findings/log.txt" || true
done
exit $status
