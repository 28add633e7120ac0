#!/usr/bin/env bash
# Builds manava with AddressSanitizer + UndefinedBehaviorSanitizer into build-asan/ (clang, see
# asan-configure.sh) and runs tests. Default: the CTest suite of what is built there (arguments go
# to ctest; MANAVA_ASAN_FULL=1 builds every layer). With MANAVA_ASAN_TESTS="core_test world_test ..."
# only those test binaries are built and run (and the manava binary, when one of them drives it:
# cli_*, bad_input_test, *_cli_test).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="$root/build-asan"
jobs="${MANAVA_JOBS:-$(nproc)}"
"$root/scripts/asan-configure.sh"
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1"
# Leaks inside Assimp's importers (not manava's): see fuzz/lsan.supp for why and how narrow.
export LSAN_OPTIONS="suppressions=$root/fuzz/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
if [ -n "${MANAVA_ASAN_TESTS:-}" ]; then
  extra=""
  case " $MANAVA_ASAN_TESTS " in *cli*|*bad_input*) extra=manava ;; esac
  # shellcheck disable=SC2086
  cmake --build "$build" -j "$jobs" --target $extra $MANAVA_ASAN_TESTS
  for t in $MANAVA_ASAN_TESTS; do
    start=$(date +%s)
    "$build/bin/$t" --gtest_brief=1
    echo "asan: $t passed in $(( $(date +%s) - start )) s"
  done
  exit 0
fi
cmake --build "$build" -j "$jobs"
cd "$build"
ctest --output-on-failure -j "$jobs" "$@"
