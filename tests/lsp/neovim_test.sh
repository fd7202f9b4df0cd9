#!/usr/bin/env bash
# `hpn lsp` in a real client: headless Neovim (Debian's, 0.7 or later) with
# its built-in LSP client, set up by nothing but the Neovim snippet of
# docs/editors.md (its first `lua` block, extracted here as init.lua), so a
# documented setup that starts no server fails this test. neovim_test.lua
# then opens a domain and reports what the client got. Exit 77 (skipped in
# ctest) without nvim; scripts/setup.sh --test installs it.
#   tests/lsp/neovim_test.sh BUILD/cli/hpn
set -u
hpn=$(realpath "$1")
here=$(cd "$(dirname "$0")" && pwd)
docs="$here/../../docs/editors.md"
command -v nvim > /dev/null || { echo "SKIPPED: no nvim"; exit 77; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
awk '/^```lua$/ { inside = 1; next } inside && /^```$/ { exit } inside { print }' "$docs" > "$tmp/init.lua"
if [ ! -s "$tmp/init.lua" ]; then
  echo "FAIL: docs/editors.md has no \`\`\`lua block for Neovim"
  exit 1
fi
mkdir "$tmp/bin"
ln -s "$hpn" "$tmp/bin/hpn"  # the snippet runs `hpn lsp` from PATH
cp "$here/inputs/wash_typo.hpn" "$tmp/wash.hpn"  # a domain with one unknown fluent
(cd "$tmp" && PATH="$tmp/bin:$PATH" HOME=$tmp XDG_CONFIG_HOME=$tmp XDG_DATA_HOME=$tmp XDG_STATE_HOME=$tmp \
  HPN_FILE="$tmp/wash.hpn" HPN_OUT="$tmp/out.txt" timeout 60 \
  nvim --headless -n -i NONE --noplugin -u "$tmp/init.lua" -c "luafile $here/neovim_test.lua" > "$tmp/nvim.log" 2>&1)
cat > "$tmp/want.txt" <<'WANT'
filetype hpn
attached hpn
diagnostics true
diagnostic 12:10 E0302 unknown fluent 'Inn'; did you mean 'In'?
hover ```hpn | fluent Clean(o: Object): bool | ``` |  | Whether o has been washed.
definition 9:15
WANT
if diff -u "$tmp/want.txt" "$tmp/out.txt"; then
  echo "neovim: the documented setup attaches; diagnostic, hover and definition as expected"
else
  echo "FAIL: neovim's LSP client, set up as docs/editors.md says, saw something else"
  echo "--- init.lua (from docs/editors.md)"; cat "$tmp/init.lua"
  echo "--- nvim's output"; cat "$tmp/nvim.log"
  exit 1
fi
