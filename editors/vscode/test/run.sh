#!/usr/bin/env bash
# The grammar's test (grammar_test.mjs) with vscode-textmate, or exit 77
# (skipped in ctest) without Node.js or the npm packages.
set -u
here=$(cd "$(dirname "$0")/.." && pwd)
command -v node > /dev/null || { echo "SKIPPED: no Node.js"; exit 77; }
if [ ! -d "$here/node_modules/vscode-textmate" ]; then
  (cd "$here" && npm ci --no-audit --no-fund > /dev/null 2>&1) ||
    { echo "SKIPPED: the npm packages could not be installed (npm ci in editors/vscode)"; exit 77; }
fi
node "$here/test/grammar_test.mjs" "$@"
