#!/usr/bin/env bash
# `hpn lsp` in a real client: headless Neovim (Debian's, 0.7 or later) with
# its built-in LSP client (neovim_test.lua). Exit 77 (skipped in ctest)
# without nvim; scripts/setup.sh --test installs it.
#   tests/lsp/neovim_test.sh BUILD/cli/hpn
set -u
hpn=$(realpath "$1")
here=$(cd "$(dirname "$0")" && pwd)
command -v nvim > /dev/null || { echo "SKIPPED: no nvim"; exit 77; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cp "$here/inputs/wash_typo.hpn" "$tmp/wash.hpn"  # a domain with one unknown fluent
HOME=$tmp XDG_CONFIG_HOME=$tmp XDG_DATA_HOME=$tmp XDG_STATE_HOME=$tmp HPN="$hpn" HPN_FILE="$tmp/wash.hpn" \
  HPN_OUT="$tmp/out.txt" timeout 60 nvim --headless --clean -n -u NONE -c "luafile $here/neovim_test.lua" > "$tmp/nvim.log" 2>&1
cat > "$tmp/want.txt" <<'WANT'
diagnostics true
diagnostic 12:10 E0302 unknown fluent 'Inn'; did you mean 'In'?
hover ```hpn | fluent Clean(o: Object): bool | ``` |  | Whether o has been washed.
definition 9:15
WANT
if diff -u "$tmp/want.txt" "$tmp/out.txt"; then
  echo "neovim: diagnostic, hover and definition as expected"
else
  echo "FAIL: neovim's LSP client saw something else"; cat "$tmp/nvim.log"; exit 1
fi
