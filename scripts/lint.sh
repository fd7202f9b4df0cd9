#!/usr/bin/env bash
# The repo's own style and static checks, run by .ci/run after the Release
# build (it reads that build's compile_commands.json):
#   clang-format: every tracked .cc and .h as .clang-format lays it out;
#   clang-tidy:   .clang-tidy's checks, warnings as errors, on every .cc the
#                 build compiles except geometry/region.cc (the one CGAL file:
#                 a minute of header parsing for code that only calls CGAL).
#   scripts/lint.sh [BUILD_DIR]     BUILD_DIR defaults to build
#   scripts/lint.sh --fix           rewrite the files clang-format would change
set -eu
cd "$(dirname "$0")/.."
for p in clang-format clang-tidy; do
  if ! command -v "$p" > /dev/null; then
    apt-get update -qq
    DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends clang-format clang-tidy
    break
  fi
done
if [ "${1:-}" = "--fix" ]; then
  git ls-files '*.cc' '*.h' | xargs clang-format -i
  exit 0
fi
build=${1:-build}
status=0
bad=$(git ls-files '*.cc' '*.h' | while read -r f; do
  clang-format --dry-run -Werror "$f" > /dev/null 2>&1 || echo "$f"
done)
if [ -n "$bad" ]; then
  echo "lint: not formatted (run scripts/lint.sh --fix):"
  echo "$bad" | sed 's/^/  /'
  status=1
fi
files=$(python3 -c '
import json, os, sys
root = os.getcwd()
for e in json.load(open(sys.argv[1])):
    f = os.path.relpath(e["file"], root)
    if not f.startswith("..") and f != "geometry/region.cc":
        print(f)' "$build/compile_commands.json" | sort -u)
if ! echo "$files" | xargs -P2 -n4 clang-tidy -p "$build" --quiet \
    --extra-arg=-Wno-unknown-warning-option > "$build/clang-tidy.log" 2>&1; then
  grep -E "(warning|error):" "$build/clang-tidy.log" | sort -u
  echo "lint: clang-tidy found the above ($build/clang-tidy.log)"
  status=1
fi
[ $status -eq 0 ] && echo "lint: formatting and clang-tidy clean ($(echo "$files" | wc -l) files)"
exit $status
