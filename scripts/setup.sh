#!/usr/bin/env bash
# Installs what hpn needs on Debian 12 (as root), builds it in Release and,
# with --test, builds and runs the whole test suite through ctest.
#   scripts/setup.sh           install, build hpn and its Python module, solve an example
#   scripts/setup.sh --test    install, build, run every test
set -eu
cd "$(dirname "$0")/.."
packages="cmake ninja-build g++ ccache python3 libeigen3-dev libfcl-dev libompl-dev libcgal-dev
  libxgboost-dev libboost-filesystem-dev libgtest-dev libgmock-dev libbenchmark-dev nlohmann-json3-dev libcli11-dev
  python3-dev pybind11-dev python3-shapely"
missing=""
for p in $packages; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing="$missing $p"
done
if [ -n "$missing" ]; then
  echo "installing:$missing"
  apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends $missing
fi
# The editor and browser tests need Chromium (tests/viewer, with
# playwright-core from npm) and Neovim (tests/lsp); without them ctest
# reports those tests skipped, not passed.
if [ "${1:-}" = "--test" ]; then
  tools=""
  [ -x /usr/bin/chromium ] || tools="$tools chromium"
  # The viewer's golden screenshots were taken with DejaVu as every font.
  dpkg-query -W -f='${Status}' fonts-dejavu-core 2>/dev/null | grep -q "install ok installed" ||
    tools="$tools fonts-dejavu-core"
  command -v nvim > /dev/null || tools="$tools neovim"
  if [ -n "$tools" ]; then
    echo "installing, for the editor and browser tests:$tools"
    apt-get update -qq
    DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends $tools ||
      echo "could not install$tools: their tests will be skipped"
  fi
  for dir in tests/viewer editors/vscode; do
    if command -v npm > /dev/null && [ ! -d "$dir/node_modules" ]; then
      (cd "$dir" && npm ci --no-audit --no-fund --loglevel=error) ||
        echo "npm ci failed in $dir: its tests will be skipped"
    fi
  done
fi
build=${HPN_BUILD_DIR:-build}
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DBUILD_TESTING=ON ${HPN_CMAKE_ARGS:-} > /dev/null
if [ "${1:-}" = "--test" ]; then
  cmake --build "$build" -j2
  ctest --test-dir "$build" --output-on-failure -j2
else
  # The command and, where pybind11 and Python's headers were found, the
  # Python module (PYTHONPATH=$build/python /usr/bin/python3, docs/extending.md).
  targets=hpn
  cmake --build "$build" --target help | grep -q '^hpn_python:' && targets="$targets hpn_python"
  cmake --build "$build" -j2 --target $targets
  "$build/cli/hpn" solve examples/blocks/domain.hpn examples/blocks/problem.hpn
fi
