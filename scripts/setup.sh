#!/usr/bin/env bash
# Installs what hpn needs on Debian 12 (as root), builds it in Release and,
# with --test, builds and runs the whole test suite through ctest.
#   scripts/setup.sh           install, build, solve an example
#   scripts/setup.sh --test    install, build, run every test
set -eu
cd "$(dirname "$0")/.."
packages="cmake ninja-build g++ ccache python3 libeigen3-dev libfcl-dev libompl-dev libcgal-dev
  libboost-filesystem-dev libgtest-dev libgmock-dev libbenchmark-dev nlohmann-json3-dev libcli11-dev"
missing=""
for p in $packages; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing="$missing $p"
done
if [ -n "$missing" ]; then
  echo "installing:$missing"
  apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends $missing
fi
# The viewer's browser test (tests/viewer) needs Chromium and, from npm,
# playwright-core; without them ctest reports it skipped.
if [ "${1:-}" = "--test" ]; then
  if [ ! -x /usr/bin/chromium ]; then
    echo "installing: chromium (for the viewer's browser test)"
    apt-get update -qq
    DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends chromium fonts-dejavu-core ||
      echo "chromium could not be installed: the viewer's browser test will be skipped"
  fi
  if command -v npm > /dev/null && [ ! -d tests/viewer/node_modules/playwright-core ]; then
    (cd tests/viewer && npm ci --no-audit --no-fund --loglevel=error) ||
      echo "playwright-core could not be installed: the viewer's browser test will be skipped"
  fi
fi
build=${HPN_BUILD_DIR:-build}
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DBUILD_TESTING=ON ${HPN_CMAKE_ARGS:-} > /dev/null
if [ "${1:-}" = "--test" ]; then
  cmake --build "$build" -j2
  ctest --test-dir "$build" --output-on-failure -j2
else
  cmake --build "$build" -j2 --target hpn
  "$build/cli/hpn" solve examples/blocks/domain.hpn examples/blocks/problem.hpn
fi
