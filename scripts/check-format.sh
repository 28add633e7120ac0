#!/usr/bin/env bash
# Fails if a C++ source is not formatted with the repository's .clang-format (clang-format 14).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
cd "$root"
fmt=$(command -v clang-format-14 || command -v clang-format || true)
if [ -z "$fmt" ]; then
  echo "check-format: clang-format not found (scripts/install-deps.sh installs it)"; exit 1
fi
mapfile -t files < <(git ls-files '*.h' '*.cpp')
"$fmt" --dry-run -Werror "${files[@]}"
