#!/usr/bin/env bash
# Regenerates the README's screenshots of the viewer and of the demo's report.html
# (docs/images/viewer.png, docs/images/report.png). Needs a build (scripts/build.sh) and Chromium.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
[ -x "$root/build/bin/manava" ] || { echo "viewer-screenshots: build first (scripts/build.sh)" >&2; exit 1; }
[ -x /usr/bin/chromium ] || { echo "viewer-screenshots: /usr/bin/chromium missing (scripts/install-deps.sh)" >&2; exit 1; }
MANAVA_EXE="$root/build/bin/manava" node "$root/apps/viewer/web/test/screenshots.mjs"
