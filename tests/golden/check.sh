#!/usr/bin/env bash
# Golden tests of the front end: diagnostics (lint/), IR dumps (ir/) and
# formatting (fmt/). Each case is NAME.hpn (run as `hpn lint NAME.hpn`,
# `hpn ir NAME.hpn` or `hpn fmt` on a copy), or NAME.cmd holding the
# arguments of one hpn command; its expected output (stdout, stderr and the
# exit code) is NAME.expected beside it.
#
#   tests/golden/check.sh BUILD/cli/hpn            compare
#   tests/golden/check.sh BUILD/cli/hpn --update   regenerate every .expected
set -u
hpn=$(realpath "$1")
update=${2:-}
here=$(cd "$(dirname "$0")" && pwd)
pass=0
fail=0

run_case() {  # folder, case file -> prints the actual output
  local dir=$1 file=$2 name args
  name=$(basename "$file")
  cd "$dir" || return
  case "$(basename "$dir"):$name" in
    *:*.cmd) read -r args < "$name"; eval "\"$hpn\" $args" > /tmp/hpn_golden_out 2> /tmp/hpn_golden_err; echo "exit: $?" ;;
    lint:*) "$hpn" lint "$name" > /tmp/hpn_golden_out 2> /tmp/hpn_golden_err; echo "exit: $?" ;;
    ir:*) "$hpn" ir "$name" > /tmp/hpn_golden_out 2> /tmp/hpn_golden_err; echo "exit: $?" ;;
    fmt:*)
      cp "$name" /tmp/hpn_golden_fmt.hpn
      (cd /tmp && "$hpn" fmt hpn_golden_fmt.hpn > /tmp/hpn_golden_out 2> /tmp/hpn_golden_err); echo "exit: $?"
      echo "--- formatted"; cat /tmp/hpn_golden_fmt.hpn
      # Formatting twice changes nothing, and the IR stays the same.
      (cd /tmp && "$hpn" fmt --check hpn_golden_fmt.hpn > /dev/null 2>&1) || echo "NOT IDEMPOTENT"
      if "$hpn" ir "$name" > /tmp/hpn_golden_ir1 2>&1; then
        (cd /tmp && "$hpn" ir hpn_golden_fmt.hpn > /tmp/hpn_golden_ir2 2>&1)
        cmp -s /tmp/hpn_golden_ir1 /tmp/hpn_golden_ir2 || echo "IR CHANGED"
      fi
      ;;
  esac
  echo "--- stdout"; cat /tmp/hpn_golden_out
  echo "--- stderr"; cat /tmp/hpn_golden_err
}

for dir in "$here"/lint "$here"/ir "$here"/fmt; do
  for file in "$dir"/*.hpn "$dir"/*.pddl "$dir"/*.cmd; do
    [ -e "$file" ] || continue
    expected="${file%.*}.expected"
    actual=$(run_case "$dir" "$file")
    if [ "$update" = "--update" ]; then
      printf '%s\n' "$actual" > "$expected"
      pass=$((pass + 1))
    elif [ -f "$expected" ] && [ "$actual" = "$(cat "$expected")" ]; then
      pass=$((pass + 1))
    else
      fail=$((fail + 1))
      echo "FAIL ${file#$here/}"
      diff -u "$expected" <(printf '%s\n' "$actual") | head -40
    fi
  done
done

# Every diagnostic code has at least one case that produces it.
# (E0900 reports compiler bugs: no input should produce it.)
codes=$(grep -oE '"[EW][0-9]{4}"' "$here/../../frontend/diagnostics.def" | tr -d '"' | grep -v E0900 | sort -u)
all_json=""
for file in "$here"/lint/*.hpn "$here"/lint/*.pddl "$here"/lint/*.cmd; do
  [ -e "$file" ] || continue
  name=$(basename "$file")
  if [ "${name##*.}" = cmd ]; then
    read -r args < "$file"
    case "$args" in
      lint*) all_json+=$(cd "$here/lint" && eval "\"$hpn\" $args --json" 2>/dev/null) ;;
      # Other commands print no codes: the case's second line names what it covers.
      *) all_json+=$(sed -n 's/^# covers \(E[0-9]*\)$/"\1"/p' "$file") ;;
    esac
  else
    all_json+=$(cd "$here/lint" && "$hpn" lint --json "$name" 2>/dev/null)
  fi
done
missing=""
for code in $codes; do
  printf '%s' "$all_json" | grep -q "\"$code\"" || missing="$missing $code"
done
if [ -n "$missing" ]; then
  echo "FAIL diagnostic codes without a golden case:$missing"
  fail=$((fail + 1))
else
  pass=$((pass + 1))
fi
echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]
