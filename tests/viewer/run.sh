#!/usr/bin/env bash
# The viewer's browser tests (viewer_test.mjs) in headless Chromium, or exit
# 77, which ctest reports as skipped, when Chromium, Node.js 20 or
# playwright-core is missing (scripts/setup.sh installs them).
#   tests/viewer/run.sh [HPN] [--update]      --update rewrites golden/*.png
set -u
here=$(cd "$(dirname "$0")" && pwd)
src=$(cd "$here/../.." && pwd)
hpn=${1:-$src/build/cli/hpn}
[ "${1:-}" = "--update" ] && hpn=$src/build/cli/hpn
extra=""
for a in "$@"; do [ "$a" = "--update" ] && extra="--update"; done
chromium=${HPN_CHROMIUM:-/usr/bin/chromium}
if [ ! -x "$chromium" ]; then echo "SKIPPED: no Chromium at $chromium"; exit 77; fi
if ! command -v node > /dev/null; then echo "SKIPPED: no Node.js"; exit 77; fi
major=$(node -p 'process.versions.node.split(".")[0]')
if [ "$major" -lt 20 ]; then echo "SKIPPED: Node.js $major, playwright-core needs 20"; exit 77; fi
if [ ! -d "$here/node_modules/playwright-core" ]; then
  (cd "$here" && npm ci --no-audit --no-fund > /dev/null 2>&1) ||
    { echo "SKIPPED: playwright-core could not be installed (npm ci in tests/viewer)"; exit 77; }
fi
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
HPN_CHROMIUM=$chromium node "$here/viewer_test.mjs" "$hpn" "$src" "$out" $extra
