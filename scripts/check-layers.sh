#!/usr/bin/env bash
# Fails if a lower layer includes a header of a higher one (dependencies point one way).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
# layer -> layers it may include (besides itself)
declare -A allowed=(
  [core]=""
  [world]="core"
  [perspective]="core world"
  [situation]="core world perspective"
  [affordance]="core world perspective situation"
  [manipulation]="core world perspective situation affordance"
  [navigation]="core"
  [guide]="core navigation"
)
status=0
for layer in "${!allowed[@]}"; do
  dir="$root/libs/$layer"
  [ -d "$dir" ] || continue
  while IFS= read -r line; do
    file=${line%%:*}
    inc=$(sed -E 's/.*#include [<"]manava\/([a-z_]+)\/.*/\1/' <<<"$line")
    [ "$inc" = "$layer" ] && continue
    ok=0
    for a in ${allowed[$layer]}; do [ "$a" = "$inc" ] && ok=1; done
    if [ $ok = 0 ]; then echo "layering: $file includes manava/$inc (not allowed for $layer)"; status=1; fi
  done < <(grep -rnE '#include [<"]manava/[a-z_]+/' "$dir" || true)
done
exit $status
