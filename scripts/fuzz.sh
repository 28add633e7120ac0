#!/usr/bin/env bash
# Builds the libFuzzer targets of fuzz/ with clang under ASan + UBSan (into build-asan/, see
# asan-configure.sh) and runs each for SECONDS (default 60) from its committed seed corpus
# (fuzz/corpus/<target>). New inputs go to build-asan/fuzz-corpus/<target> (not committed);
# crashes, leaks and timeouts to build-asan/fuzz-findings/<target>/ and make the script fail.
# Usage: scripts/fuzz.sh [SECONDS] [TARGET...]
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
seconds="${1:-60}"
shift || true
targets=("$@")
if [ ${#targets[@]} -eq 0 ]; then
  targets=(fuzz_scene_yaml fuzz_urdf fuzz_mesh fuzz_world_stream fuzz_map fuzz_tracks_csv fuzz_params)
fi
build="$root/build-asan"
jobs="${MANAVA_JOBS:-$(nproc)}"
"$root/scripts/asan-configure.sh"
cmake --build "$build" -j "$jobs" --target "${targets[@]}"
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:allocator_may_return_null=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
status=0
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
