#!/usr/bin/env bash
# Builds the front end's libFuzzer target with clang (ASan + UBSan) and runs
# it for SECONDS (default 60), seeded with every .hpn file of the repository.
# Exits non-zero if the fuzzer finds a crash, a leak or a timeout.
#   scripts/fuzz.sh [SECONDS]
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
for p in clang libclang-rt-14-dev nlohmann-json3-dev; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "$p"
  fi
done
out=build-fuzz
mkdir -p "$out/corpus"
# The front end's sources (not its tests) and the IR's, with the signature registry.
sources="$(ls frontend/*.cc ir/*.cc | grep -v '_test\.cc$')"
if [ ! -x "$out/fuzz_frontend" ] || [ -n "$(find $sources -newer "$out/fuzz_frontend" 2>/dev/null)" ]; then
  clang++ -std=c++20 -O1 -g -I. -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined \
    $sources -o "$out/fuzz_frontend"
fi
find examples tests/golden tests/pddl \( -name '*.hpn' -o -name '*.pddl' \) -size -64k -exec cp {} "$out/corpus/" \;
"$out/fuzz_frontend" "$out/corpus" -max_total_time="$seconds" -max_len=4096 -timeout=10 \
  -rss_limit_mb=2048 -print_final_stats=1 2>&1 | tail -15
