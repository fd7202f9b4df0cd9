#!/usr/bin/env bash
# End-to-end checks of the `hpn` command line: exit codes of docs/cli.md, output
# formats, determinism, and a run of every example problem. A check that
# cannot run here (no script(1), running as root) is printed as SKIP and
# counted in the last line, never as passed.
#   tests/e2e/run.sh BUILD/cli/hpn SOURCE_DIR
set -u
hpn=$(realpath "$1")
src=$(realpath "$2")
ex="$src/examples"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
pass=0
fail=0
skip=0

skipped() {  # name, why
  skip=$((skip + 1))
  echo "SKIP $1: $2"
}

expect_code() {  # name, wanted exit code, command...
  local name=$1 want=$2
  shift 2
  "$@" > "$tmp/out" 2> "$tmp/err"
  local got=$?
  if [ "$got" -eq "$want" ]; then
    pass=$((pass + 1))
  else
    fail=$((fail + 1))
    echo "FAIL $name: exit $got, wanted $want"
    head -5 "$tmp/err"
  fi
}

expect_grep() {  # name, file, pattern
  if grep -qE -- "$3" "$2"; then pass=$((pass + 1)); else fail=$((fail + 1)); echo "FAIL $1: no '$3' in $2"; head -5 "$2"; fi
}

# Commands and usage.
expect_code version 0 "$hpn" --version
expect_grep version-text "$tmp/out" '^hpn [0-9]+\.[0-9]+\.[0-9]+'
# `hpn help` lists the commands, as `hpn --help` does; `hpn help COMMAND`
# prints what `hpn COMMAND --help` prints.
expect_code help 0 "$hpn" help
expect_grep help-lists-commands "$tmp/out" '^  solve +compile a domain and a problem'
expect_grep help-lists-export "$tmp/out" '^  export-pddl +write the symbolic part'
"$hpn" --help > "$tmp/help"
if cmp -s "$tmp/out" "$tmp/help"; then pass=$((pass + 1)); else fail=$((fail + 1)); echo "FAIL help: 'hpn help' differs from 'hpn --help'"; fi
expect_code help-solve 0 "$hpn" help solve
cp "$tmp/out" "$tmp/help"
expect_code solve-help 0 "$hpn" solve --help
if cmp -s "$tmp/out" "$tmp/help"; then pass=$((pass + 1)); else fail=$((fail + 1)); echo "FAIL help: 'hpn help solve' differs from 'hpn solve --help'"; fi
expect_grep solve-help-ranges "$tmp/out" '^  --fail-rate NUMBER in \[0, 1\]$'
expect_code unknown-command 2 "$hpn" frobnicate
expect_code solve-missing-args 2 "$hpn" solve
expect_code bad-option 2 "$hpn" solve "$ex/blocks/domain.hpn" "$ex/blocks/problem.hpn" --fail-rate 2

B="$ex/blocks"
# Every numeric option is range-checked where it is read: a negative, NaN,
# infinite, overflowing or non-numeric value is a usage error (E0808, exit 2)
# naming the option and its range. (--max-replans -1 once wrapped to 2^64 - 1.)
for bad in "--seed -1" "--seed 99999999999999999999999" "--seed 18446744073709551616" "--seed 1.5" \
  "--seed abc" "--seed 0x10" "--seed -inf" "--fail-rate nan" "--fail-rate inf" "--fail-rate -0.1" \
  "--fail-rate 2" "--fail-rate 0x1p-1" "--fail-rate x" "--slip nan" "--slip -1" "--slip inf" "--slip 1e7" \
  "--max-expansions -5" "--max-expansions 1e3" "--max-expansions 99999999999999999999999" \
  "--max-expansions nan" "--timeout nan" "--timeout -1" "--timeout inf" "--timeout 1e400" "--timeout 1s" \
  "--max-replans -1" "--max-replans nan" "--max-replans 2.5" "--weight nan" "--weight -1" "--weight inf" \
  "--weight w" "--memory-limit 0" "--memory-limit -1" "--memory-limit 1.5" "--memory-limit 1099511627777"; do
  expect_code "range $bad" 2 "$hpn" solve "$B/domain.hpn" "$B/problem.hpn" $bad
  expect_grep "range-why $bad" "$tmp/err" "^hpn: error: ${bad%% *}: ${bad#* } is not (an integer|a number) in \[[0-9]+, [0-9]+\]$"
  if [ -s "$tmp/out" ]; then fail=$((fail + 1)); echo "FAIL range $bad: solved anyway"; else pass=$((pass + 1)); fi
done
"$hpn" solve "$B/domain.hpn" "$B/problem.hpn" --fail-rate nan 2> "$tmp/err" > /dev/null
expect_grep range-fail-rate-text "$tmp/err" '^hpn: error: --fail-rate: nan is not a number in \[0, 1\]$'
"$hpn" solve "$B/domain.hpn" "$B/problem.hpn" --max-replans -1 2> "$tmp/err" > /dev/null
expect_grep range-max-replans-text "$tmp/err" '^hpn: error: --max-replans: -1 is not an integer in \[0, 18446744073709551615\]$'
expect_grep range-usage-hint "$tmp/err" "^run 'hpn help' for usage$"
# The bounds themselves are accepted.
expect_code range-bounds 0 "$hpn" solve "$B/domain.hpn" "$B/problem.hpn" --seed 18446744073709551615 --fail-rate 0 \
  --slip 0 --max-expansions 18446744073709551615 --timeout 1000000000 --max-replans 0 --weight 1 \
  --memory-limit 1099511627776
expect_code range-fail-rate-one 4 "$hpn" solve "$B/domain.hpn" "$B/problem.hpn" --fail-rate 1 --max-replans 0
expect_code range-zero-expansions 5 "$hpn" solve "$B/domain.hpn" "$B/problem.hpn" --max-expansions 0
# render's --seed, too.
for bad in "-1" "99999999999999999999999" "nan"; do
  expect_code "render-seed $bad" 2 "$hpn" render "$ex/doorway/domain.hpn" "$ex/doorway/problem.hpn" -o "$tmp/r.svg" --seed "$bad"
  expect_grep "render-seed-why $bad" "$tmp/err" "^hpn: error: --seed: $bad is not an integer in \[0, 18446744073709551615\]$"
done

# Exit codes of solve.
expect_code solved 0 "$hpn" solve "$B/domain.hpn" "$B/problem.hpn"
expect_grep solved-line "$tmp/out" '^solved: problems=1 longest=6 steps=6 replans=0 expansions=[0-9]+ seconds=[0-9.]+$'
expect_code no-plan 3 "$hpn" solve "$B/domain.hpn" "$B/impossible.hpn"
expect_grep no-plan-why "$tmp/err" 'no plan for the top goal \{On\(a, c\) = true, On\(b, c\) = true\}'
expect_code limit 5 "$hpn" solve "$B/domain.hpn" "$B/tower4.hpn" --max-expansions 2
expect_grep limit-why "$tmp/err" 'expansion limit of 2'
expect_code failed 4 "$hpn" solve "$B/domain.hpn" "$B/problem.hpn" --fail-rate 1 --max-replans 5
expect_grep failed-why "$tmp/err" 'replanning budget of 5 is spent'
expect_code input-error 1 "$hpn" solve "$B/domain.hpn" "$src/tests/golden/lint/fail_unknown_fluent.hpn"
expect_code unreadable 1 "$hpn" solve "$B/domain.hpn" "$tmp/nonexistent.hpn"
# A file that cannot be read has no place in any input: one `hpn: error:`
# line (no empty source line and caret), exit 1, whichever command reads it.
nx="$tmp/nonexistent.hpn"
expect_unreadable() {  # name, path, reason, command...
  local name=$1 path=$2 why=$3
  shift 3
  expect_code "unreadable-$name" 1 "$hpn" "$@"
  if [ "$(cat "$tmp/err")" = "hpn: error: cannot read '$path': $why" ]; then
    pass=$((pass + 1))
  else
    fail=$((fail + 1)); echo "FAIL unreadable-$name: not one 'hpn: error: cannot read' line"; head -5 "$tmp/err"
  fi
}
expect_unreadable solve-problem "$nx" "no such file" solve "$B/domain.hpn" "$nx"
expect_unreadable solve-domain "$nx" "no such file" solve "$nx" "$B/problem.hpn"
expect_unreadable solve-folder "$tmp" "is a directory" solve "$B/domain.hpn" "$tmp"
expect_unreadable lint "$nx" "no such file" lint "$nx"
expect_unreadable lint-problem-domain "$nx" "no such file" lint "$nx" "$B/problem.hpn"
expect_unreadable lint-folder "$tmp" "is a directory" lint "$tmp"
expect_unreadable ir "$nx" "no such file" ir "$nx"
expect_unreadable fmt "$nx" "no such file" fmt "$nx"
expect_unreadable fmt-check "$nx" "no such file" fmt --check "$nx"
expect_unreadable validate "$nx" "no such file" validate "$B/domain.hpn" "$nx" "$nx"
expect_unreadable validate-plan "$nx" "no such file" validate "$B/domain.hpn" "$B/problem.hpn" "$nx"
expect_unreadable render "$nx" "no such file" render "$B/domain.hpn" "$nx" -o "$tmp/x.svg"
expect_unreadable export-pddl "$nx" "no such file" export-pddl "$nx" "$B/problem.hpn" -o "$tmp/pddl"
expect_code unreadable-lint-json 1 "$hpn" lint --json "$nx"
python3 -c "import json,sys; d=json.load(open(sys.argv[1])); assert d==[{'file':'','line':0,'column':0,'severity':'error','code':'E0001','message':\"cannot read '\"+sys.argv[2]+\"': no such file\"}], d" "$tmp/out" "$nx" \
  && pass=$((pass + 1)) || { fail=$((fail + 1)); echo "FAIL unreadable-lint-json-shape"; }
expect_code unreadable-test 2 "$hpn" test "$nx"
expect_grep unreadable-test-why "$tmp/err" "^hpn: error: no such file or folder: '$nx'$"
# A case whose domain cannot be read (only without root, which reads anyway).
if [ "$(id -u)" != 0 ]; then
  mkdir -p "$tmp/locked"
  cp "$B/domain.hpn" "$B/problem.hpn" "$B/problem.expected" "$tmp/locked/"
  chmod 000 "$tmp/locked/domain.hpn"
  expect_code unreadable-test-domain 1 "$hpn" test "$tmp/locked"
  # The case runs in its problem's folder: the answer names the domain as it is there.
  expect_grep unreadable-test-domain-why "$tmp/out" "^\\+hpn: error: cannot read 'domain\\.hpn': cannot be opened for reading$"
  chmod 644 "$tmp/locked/domain.hpn"
else
  skipped unreadable-test-domain "running as root, which reads a file of mode 000"
  skipped unreadable-test-domain-why "running as root, which reads a file of mode 000"
fi
expect_code no-plan-swap 3 "$hpn" solve "$ex/swap_symbolic/domain.hpn" "$ex/swap_symbolic/no_room.hpn"
# A run that keeps coming back to the same state ends naming the cycle, not
# by exhausting a budget (a domain whose placements ignore the goal's needs).
I="$src/tests/e2e/inputs"
# Clutter (bench/clutter_gen.py 10 5): solved, the goal holding in the world.
expect_code clutter 0 "$hpn" solve "$ex/swap/domain.hpn" "$I/clutter_10_5.hpn" --json
expect_grep clutter-final "$tmp/out" '"holds": true'
# A shelf with 25 obstructions (bench/clutter_layouts_gen.py shelf 25 3): a
# path that crossed a body whose own path crossed the first's left no order
# of moving them, and the search spent its budget (limit after 200,000
# expansions); paths now keep off the bodies that need theirs moved first.
expect_code clutter-no-mutual-block 0 "$hpn" solve "$ex/swap/domain.hpn" "$I/clutter_shelf_25_3.hpn" --json --timeout 60
expect_grep clutter-no-mutual-block-final "$tmp/out" '"holds": true'
# Shelf seed 1: the same, where one path passes a body by millimetres that
# its poses 2 cm apart missed and its swept volume meets.
expect_code clutter-swept-crossing 0 "$hpn" solve "$ex/swap/domain.hpn" "$I/clutter_shelf_25_1.hpn" --json --timeout 60
expect_grep clutter-swept-crossing-final "$tmp/out" '"holds": true'
# Corner seed 1 had such a cycle that re-planning the crossing paths one
# at a time only moved round the bodies; all the pick paths planned in one
# order of moving the bodies (Suggesters::plan_in_moving_order) leave none.
# (The explanation of a cycle of needs: Heuristic.AnUnreachableGoalNamesTheCycleOfNeeds.)
expect_code clutter-moving-order 0 "$hpn" solve "$ex/swap/domain.hpn" "$I/clutter_corner_25_1.hpn" --json --timeout 60
expect_grep clutter-moving-order-final "$tmp/out" '"holds": true'
# Before that the search stops early, 100 expansions at a time, to ask the
# world for other paths (World::offer_alternatives): the limit named is still
# the call's own (corner seed 1 with 40 obstructions).
expect_code clutter-alternatives-limit 5 "$hpn" solve "$ex/swap/domain.hpn" "$I/clutter_corner_40_1.hpn" --max-expansions 1000
expect_grep clutter-alternatives-limit-named "$tmp/err" ': the expansion limit of 1000 was reached$'
# (Seed 9: since first-step penalties, most seeds of it reach the goal, and
# with serialization, on by default with a world, all 20 tried do; off, this
# one still cycles.)
expect_code no-progress 4 "$hpn" solve "$I/wash_blind.hpn" "$I/wash_two.hpn" --fail-rate 0.3 --seed 9 \
  --serialize off
expect_grep no-progress-why "$tmp/err" '^no progress on \{.*\}: the run came back to a state it had left \(visit [0-9]+\), after (pick|place)\(a, '
# A time limit that cuts reading short ends `limit` with no other error:
# what the unread rest of the files declares is not reported as unknown.
for t in 0 0.0005 0.001 0.002 0.004; do
  expect_code "timeout-$t" 5 "$hpn" solve "$ex/wash/domain.hpn" "$ex/wash/problem.hpn" --timeout "$t"
  if grep -E "error: (unknown|expected)" "$tmp/err" > /dev/null; then fail=$((fail + 1)); echo "FAIL timeout-$t-errors:"; head -3 "$tmp/err"; else pass=$((pass + 1)); fi
done
# Progress: on stderr when it is a terminal (through script(1), when there is
# one), never otherwise, never with --quiet.
W="$ex/wash"
"$hpn" solve "$W/domain.hpn" "$W/problem.hpn" --flat --timeout 1.5 > "$tmp/out" 2> "$tmp/err"
if grep -q "hpn: planning" "$tmp/out" "$tmp/err"; then fail=$((fail + 1)); echo "FAIL progress without a terminal"; else pass=$((pass + 1)); fi
if command -v script > /dev/null; then
  script -qc "'$hpn' solve '$W/domain.hpn' '$W/problem.hpn' --flat --timeout 1.5" /dev/null > "$tmp/tty" 2>&1
  expect_grep progress-on-tty "$tmp/tty" 'hpn: planning, [0-9]+ expansions in this search'
  script -qc "'$hpn' solve '$W/domain.hpn' '$W/problem.hpn' --flat --timeout 1.5 --quiet" /dev/null > "$tmp/tty" 2>&1
  if grep -q "hpn: planning" "$tmp/tty"; then fail=$((fail + 1)); echo "FAIL progress with --quiet"; else pass=$((pass + 1)); fi
else
  skipped progress-on-tty "no script(1) (util-linux) to give hpn a terminal"
  skipped progress-quiet-on-tty "no script(1) (util-linux) to give hpn a terminal"
fi
# A body that fits nowhere: the explanation names the suggester call and why, in text and JSON.
expect_code no-fit 3 "$hpn" solve "$ex/fits/domain.hpn" "$ex/fits/no_fit.hpn"
expect_grep no-fit-why "$tmp/err" 'no candidates for L \(suggest_placements\(a, bin, start\) returned nothing: a \(0\.5 x 0\.5 m\) fits no placement inside bin \(4 orientations tried\)\)'
expect_code no-fit-json 3 "$hpn" solve "$ex/fits/domain.hpn" "$ex/fits/no_fit.hpn" --json
expect_grep no-fit-json-why "$tmp/out" '"explanation": ".*suggest_placements\(a, bin, start\) returned nothing: a \(0\.5 x 0\.5 m\) fits no placement inside bin'

# Bad input at scale: a megabyte line, 200,000 nested parentheses, random bytes.
python3 -c "print('domain big'); print('type ' + 'A' * 1048576 + ' \$')" > "$tmp/mega.hpn"
expect_code megabyte-line 1 "$hpn" lint "$tmp/mega.hpn"
expect_grep megabyte-diag "$tmp/err" "mega.hpn:2:1048583: error: unexpected character"
[ "$(wc -c < "$tmp/err")" -lt 2000 ] && pass=$((pass + 1)) || { fail=$((fail + 1)); echo "FAIL megabyte line: the diagnostic echoes the whole line"; }
python3 -c "print('domain d\noperator A achieves F() { define X = ' + '(' * 200000 + '1' + ')' * 200000 + ' }')" > "$tmp/deep.hpn"
expect_code deep-nesting 1 "$hpn" lint "$tmp/deep.hpn"
expect_grep deep-diag "$tmp/err" "nesting is deeper than 256 levels"
python3 -c "import random,sys; r=random.Random(3); sys.stdout.buffer.write(bytes(r.randrange(256) for _ in range(100000)))" > "$tmp/noise.hpn"
expect_code random-bytes 1 "$hpn" lint "$tmp/noise.hpn"
expect_code random-bytes-solve 1 "$hpn" solve "$tmp/noise.hpn" "$tmp/noise.hpn"

# JSON output is valid and complete.
expect_code json 0 "$hpn" solve "$B/blocks_hier.hpn" "$B/sussman_hier.hpn" --json --tree --peephole off
python3 - "$tmp/out" <<'PY' && pass=$((pass + 1)) || { fail=$((fail + 1)); echo "FAIL json-shape"; }
import json, sys
j = json.load(open(sys.argv[1]))
assert j["status"] == "solved" and j["domain"] == "blocks_hier" and j["problem"] == "sussman_hier"
assert set(j["stats"]) == {"problems", "longest", "steps", "replans", "expansions", "seconds"}
assert j["final"]["holds"] is True
assert j["final"]["literals"] == ["On(a, b) = true", "On(b, c) = true"]
assert all(set(s) == {"step", "prim", "args", "operator", "depth", "ok"} for s in j["plan"])
assert any(s["depth"] > 0 for s in j["plan"])
assert "children" in j["tree"] and "levels" in j["tree"]
assert "peephole" not in j
PY
# The peephole (on by default): Sussman's anomaly in 6 steps, its cost beside the statistics.
expect_code json-peephole 0 "$hpn" solve "$B/blocks_hier.hpn" "$B/sussman_hier.hpn" --json --tree
python3 - "$tmp/out" <<'PY' && pass=$((pass + 1)) || { fail=$((fail + 1)); echo "FAIL json-peephole-shape"; }
import json, sys
j = json.load(open(sys.argv[1]))
assert j["stats"]["steps"] == 6, j["stats"]
assert set(j["stats"]) == {"problems", "longest", "steps", "replans", "expansions", "seconds"}
assert set(j["peephole"]) == {"plans", "adopted", "expansions", "seconds"} and j["peephole"]["adopted"] == 1
assert j["tree"]["peephole"] == {"result": "adopted", "expansions": j["peephole"]["expansions"]}
PY
expect_code json-no-plan 3 "$hpn" solve "$B/domain.hpn" "$B/impossible.hpn" --json
python3 -c "import json,sys; j=json.load(open('$tmp/out')); assert j['status']=='no-plan' and j['explanation']" \
  && pass=$((pass + 1)) || { fail=$((fail + 1)); echo "FAIL json-explanation"; }
expect_code lint-json 1 "$hpn" lint --json "$src/tests/golden/lint/fail_unknown_fluent.hpn"
python3 -c "import json; d=json.load(open('$tmp/out')); assert d[0]['code']=='E0302' and d[0]['line']==7 and d[0]['column']==10" \
  && pass=$((pass + 1)) || { fail=$((fail + 1)); echo "FAIL lint-json-shape"; }

# Determinism: identical output apart from seconds, with faults too. Both
# runs must succeed (exit 0, something on stdout): two crashes are not alike.
same_twice() {  # command... -> 0 when two runs exit 0 and print the same; else why, on stdout
  local a b
  "$@" > "$tmp/det_a" 2> "$tmp/det_a_err"; a=$?
  "$@" > "$tmp/det_b" 2> "$tmp/det_b_err"; b=$?
  if [ "$a" -ne 0 ] || [ "$b" -ne 0 ]; then echo "the runs exited $a and $b"; return 1; fi
  if [ ! -s "$tmp/det_a" ]; then echo "the runs printed nothing"; return 1; fi
  sed -i 's/seconds=[0-9.]*//' "$tmp/det_a" "$tmp/det_b"
  if ! cmp -s "$tmp/det_a" "$tmp/det_b" || ! cmp -s "$tmp/det_a_err" "$tmp/det_b_err"; then
    echo "the runs differ"; return 1
  fi
}
for opts in "" "--fail-rate 0.3 --seed 7" "--tree"; do
  if why=$(same_twice "$hpn" solve "$B/blocks_hier.hpn" "$B/tower4_hier.hpn" $opts); then pass=$((pass + 1));
  else fail=$((fail + 1)); echo "FAIL determinism $opts: $why"; fi
done
# The check itself: two runs that crash alike, or print nothing, are no pass.
if (same_twice sh -c 'kill -SEGV $$') > /dev/null 2>&1; then fail=$((fail + 1)); echo "FAIL determinism check: two crashes passed";
else pass=$((pass + 1)); fi
if same_twice true > /dev/null; then fail=$((fail + 1)); echo "FAIL determinism check: two silent runs passed";
else pass=$((pass + 1)); fi

# Tree as DOT, plan in IPC format.
expect_code tree-dot 0 "$hpn" solve "$B/blocks_hier.hpn" "$B/sussman_hier.hpn" --tree-dot "$tmp/t.dot" --plan-out "$tmp/plan.txt"
expect_grep dot "$tmp/t.dot" '^digraph hpn \{'
expect_grep dot-peephole "$tmp/t.dot" 'achieved \(peephole: flat plan adopted\)'
expect_grep ipc "$tmp/plan.txt" '^\(unstack c a\)$'

# hpn test fails on a changed expectation and shows a diff.
mkdir -p "$tmp/t"
cp "$B/domain.hpn" "$B/problem.hpn" "$tmp/t/"
sed 's/^6\. stack(a, b)$/6. stack(b, a)/' "$B/problem.expected" > "$tmp/t/problem.expected"
expect_code test-mismatch 1 "$hpn" test "$tmp/t"
expect_grep test-diff "$tmp/out" '^-6\. stack\(b, a\)$'
expect_grep test-summary "$tmp/out" '^0 passed, 1 failed$'
# The diff names the expected file once, and the actual output after it.
expect_grep test-diff-from "$tmp/out" "^--- $tmp/t/problem\.expected\$"
expect_grep test-diff-to "$tmp/out" "^\+\+\+ $tmp/t/problem \(actual\)\$"
cp "$B/problem.expected" "$tmp/t/problem.expected"
{ echo "# hpn-test seeded: --seed 3"; cat "$B/problem.hpn"; } > "$tmp/t/problem.hpn"
sed 's/^6\. stack(a, b)$/6. stack(b, a)/' "$B/problem.expected" > "$tmp/t/problem.seeded.expected"
expect_code test-variant-mismatch 1 "$hpn" test "$tmp/t"
expect_grep test-variant-diff-from "$tmp/out" "^--- $tmp/t/problem\.seeded\.expected\$"
expect_grep test-variant-diff-to "$tmp/out" "^\+\+\+ $tmp/t/problem\.seeded \(actual\)\$"
rm "$tmp/t/problem.seeded.expected"
cp "$B/problem.hpn" "$tmp/t/problem.hpn"
cp "$B/problem.expected" "$tmp/t/problem.expected"
expect_code test-pass 0 "$hpn" test "$tmp/t"
# hpn-test lines are parsed as solve's options, with the same ranges.
{ echo "# hpn-test: --fail-rate 2"; cat "$B/problem.hpn"; } > "$tmp/t/problem.hpn"
expect_code test-bad-option 1 "$hpn" test "$tmp/t"
expect_grep test-bad-option-why "$tmp/out" 'problem.hpn:1:1: error: bad hpn-test options: --fail-rate: 2 is not a number in \[0, 1\]$'
# Every numeric option there is range-checked too: E0809 at the line.
for bad in "--seed -1" "--seed 99999999999999999999999" "--max-expansions -5" "--max-replans -1" \
  "--fail-rate nan" "--slip inf" "--timeout nan" "--weight -inf" "--memory-limit 0" "--max-replans x"; do
  { echo "# hpn-test: $bad"; cat "$B/problem.hpn"; } > "$tmp/t/problem.hpn"
  expect_code "test-range $bad" 1 "$hpn" test "$tmp/t"
  expect_grep "test-range-why $bad" "$tmp/out" "problem.hpn:1:1: error: bad hpn-test options: ${bad%% *}: ${bad#* } is not (an integer|a number) in \[[0-9]+, [0-9]+\]$"
  expect_grep "test-range-summary $bad" "$tmp/out" '^0 passed, 1 failed$'
done
{ echo "# hpn-test: --search astar --heuristic goal-count --weight 1"; cat "$B/problem.hpn"; } > "$tmp/t/problem.hpn"
expect_code test-search-options 0 "$hpn" test "$tmp/t"

# A golden is the whole answer: a solved run's is its stdout alone; otherwise
# `exit: N` and `--- stderr` with the explanation follow, and both are compared.
if grep -qE '^(exit: |--- stderr$)' "$B/problem.expected"; then
  fail=$((fail + 1)); echo "FAIL test-golden-solved: a solved run's golden has more than its stdout"; else pass=$((pass + 1)); fi
expect_grep test-golden-exit "$B/impossible.expected" '^exit: 3$'
expect_grep test-golden-stderr "$B/impossible.expected" '^--- stderr$'
expect_grep test-golden-why "$B/impossible.expected" '^  the goal is inconsistent: On\(a, c\) = true and On\(b, c\) = true conflict$'
mkdir -p "$tmp/w"
cp "$B/domain.hpn" "$B/impossible.hpn" "$tmp/w/"
sed 's/^exit: 3$/exit: 5/' "$B/impossible.expected" > "$tmp/w/impossible.expected"
expect_code test-exit-code 1 "$hpn" test "$tmp/w"
expect_grep test-exit-code-diff "$tmp/out" '^-exit: 5$'
expect_grep test-exit-code-diff-actual "$tmp/out" '^\+exit: 3$'
sed 's/the goal is inconsistent/the goal is odd/' "$B/impossible.expected" > "$tmp/w/impossible.expected"
expect_code test-stderr 1 "$hpn" test "$tmp/w"
expect_grep test-stderr-diff "$tmp/out" '^\+  the goal is inconsistent: '
head -1 "$B/impossible.expected" > "$tmp/w/impossible.expected"  # stdout alone, as goldens were
expect_code test-stdout-only 1 "$hpn" test "$tmp/w"
expect_grep test-stdout-only-diff "$tmp/out" '^\+--- stderr$'
# Diagnostics name the files as they are in the problem's folder, so the
# answer is the same wherever `hpn test` runs.
mkdir -p "$tmp/e/sub"
cp "$B/domain.hpn" "$tmp/e/sub/"
sed 's/^goal On(a, b)/goal Onn(a, b)/' "$B/problem.hpn" > "$tmp/e/sub/typo.hpn"
expect_code test-update-creates 0 "$hpn" test --update "$tmp/e"
expect_grep test-update-created "$tmp/out" "^updated $tmp/e/sub/typo\.expected$"
expect_grep test-input-error-exit "$tmp/e/sub/typo.expected" '^exit: 1$'
expect_grep test-input-error-where "$tmp/e/sub/typo.expected" "^typo\.hpn:9:6: error: unknown fluent 'Onn'"
(cd "$tmp" && "$hpn" test e > "$tmp/out" 2>&1)
expect_grep test-relative-path "$tmp/out" '^1 passed, 0 failed$'
(cd "$tmp/e/sub" && "$hpn" test > "$tmp/out" 2>&1)
expect_grep test-from-the-folder "$tmp/out" '^1 passed, 0 failed$'
# Every problem is a test and every expected file belongs to one: a problem
# without its golden fails (P.expected and each P.NAME.expected), and so does
# a golden without its case, unless the problem says why with `# hpn-test: none`.
mkdir -p "$tmp/o"
cp "$B/domain.hpn" "$B/problem.hpn" "$tmp/o/"
expect_code test-no-expected 1 "$hpn" test "$tmp/o"
expect_grep test-no-expected-why "$tmp/out" "^FAIL $tmp/o/problem\.hpn: no $tmp/o/problem\.expected \(run with --update"
{ echo "# hpn-test tree: --tree"; cat "$B/problem.hpn"; } > "$tmp/o/problem.hpn"
cp "$B/problem.expected" "$tmp/o/"
expect_code test-no-variant-expected 1 "$hpn" test "$tmp/o"
expect_grep test-no-variant-expected-why "$tmp/out" "^FAIL $tmp/o/problem\.hpn \[tree\]: no $tmp/o/problem\.tree\.expected"
cp "$B/problem.hpn" "$tmp/o/problem.hpn"
cp "$B/problem.expected" "$tmp/o/problem.tree.expected"
expect_code test-orphan-variant 1 "$hpn" test "$tmp/o"
expect_grep test-orphan-variant-why "$tmp/out" "^FAIL $tmp/o/problem\.tree\.expected: no case compares with it: .*, and no .# hpn-test tree:. line in a problem $tmp/o/problem\.hpn$"
rm "$tmp/o/problem.tree.expected"
cp "$B/problem.expected" "$tmp/o/gone.expected"
expect_code test-orphan 1 "$hpn" test "$tmp/o"
expect_grep test-orphan-why "$tmp/out" "^FAIL $tmp/o/gone\.expected: no case compares with it: no problem $tmp/o/gone\.hpn$"
expect_grep test-orphan-summary "$tmp/out" '^1 passed, 1 failed$'
mv "$tmp/o/gone.expected" "$tmp/o/domain.expected"  # beside a domain: no case either
expect_code test-orphan-domain 1 "$hpn" test "$tmp/o"
rm "$tmp/o/domain.expected"
{ echo "# hpn-test: none solved by the other suite"; cat "$B/problem.hpn"; } > "$tmp/o/problem.hpn"
expect_code test-none-and-expected 1 "$hpn" test "$tmp/o"
expect_grep test-none-and-expected-why "$tmp/out" "^FAIL $tmp/o/problem\.hpn: $tmp/o/problem\.expected exists, but the problem says"
rm "$tmp/o/problem.expected"
expect_code test-none 0 "$hpn" test "$tmp/o"
expect_grep test-none-printed "$tmp/out" "^unchecked $tmp/o/problem\.hpn: solved by the other suite$"
expect_grep test-none-summary "$tmp/out" '^0 passed, 0 failed, 1 unchecked$'
{ echo "# hpn-test: none"; cat "$B/problem.hpn"; } > "$tmp/o/problem.hpn"
expect_code test-none-no-reason 1 "$hpn" test "$tmp/o"
expect_grep test-none-no-reason-why "$tmp/out" "problem\.hpn:1:1: error: bad hpn-test options: 'none' needs a reason"

# Search options: every heuristic solves the Sussman anomaly; A* on h_max finds the optimum.
for h in goal-count hmax hadd hff; do
  expect_code "heuristic-$h" 0 "$hpn" solve "$B/domain.hpn" "$B/problem.hpn" --search gbfs --heuristic "$h"
done
expect_code astar-hmax 0 "$hpn" solve "$B/domain.hpn" "$B/problem.hpn" --search astar --heuristic hmax
expect_grep astar-hmax-optimal "$tmp/out" '^solved: problems=1 longest=6 steps=6 '
expect_code bad-heuristic 2 "$hpn" solve "$B/domain.hpn" "$B/problem.hpn" --heuristic lmcut
expect_code memory-limit 5 "$hpn" solve "$B/domain.hpn" "$B/problem.hpn" --memory-limit 1
expect_grep memory-limit-why "$tmp/err" 'memory limit \(--memory-limit\) was reached while'
expect_code peak-memory 0 "$hpn" solve "$B/domain.hpn" "$B/problem.hpn" --peak-memory --json
expect_grep peak-memory-json "$tmp/out" '"peak_memory_mb": [0-9.]+'

# Geometry: SVG output is well-formed XML; impossible start states are diagnosed.
D="$ex/doorway"
expect_code render 0 "$hpn" render "$D/domain.hpn" "$D/problem.hpn" -o "$tmp/w.svg"
expect_code render-plan 0 "$hpn" render "$D/domain.hpn" "$D/problem.hpn" -o "$tmp/p.svg" --plan
expect_code solve-svg 0 "$hpn" solve "$D/domain.hpn" "$D/problem.hpn" --svg "$tmp/s.svg"
for f in w p s; do
  python3 -c "import xml.dom.minidom,sys; xml.dom.minidom.parse(sys.argv[1])" "$tmp/$f.svg" \
    && pass=$((pass + 1)) || { fail=$((fail + 1)); echo "FAIL svg $f is not well-formed"; }
done
expect_code render-symbolic 1 "$hpn" render "$B/domain.hpn" "$B/problem.hpn" -o "$tmp/x.svg"
# solve --svg of a problem without a world is refused before the run: no
# steps, no file, one `hpn: error:` line.
rm -f "$tmp/x.svg"
expect_code solve-svg-symbolic 1 "$hpn" solve "$B/domain.hpn" "$B/problem.hpn" --svg "$tmp/x.svg"
expect_grep solve-svg-symbolic-why "$tmp/err" "^hpn: error: cannot write '$tmp/x.svg': --svg draws a world, and the problem has no \`world \{ \}\` block$"
if [ -s "$tmp/out" ] || [ -e "$tmp/x.svg" ] || [ "$(wc -l < "$tmp/err")" -ne 1 ]; then
  fail=$((fail + 1)); echo "FAIL solve-svg-symbolic: solved first, wrote a file or said more"; else pass=$((pass + 1)); fi
# A plugin wraps the geometric world (driver/extensions.h): the drawing and
# the viewer still find it, so the SVG has the bodies and the page the scene.
roads="$(dirname "$hpn")/../lib/hpn/plugins/roads.so"
if [ -f "$roads" ]; then
  expect_code plugin-svg-html 0 "$hpn" solve "$D/domain.hpn" "$D/problem.hpn" --plugin "$roads" --svg "$tmp/pl.svg" \
    --html "$tmp/pl.html" --json
  expect_grep plugin-json-bodies "$tmp/out" '^  "bodies": \['
  expect_grep plugin-svg-body-a "$tmp/pl.svg" '>a</text>'
  expect_grep plugin-svg-body-blocker "$tmp/pl.svg" '>blocker</text>'
  expect_grep plugin-svg-robot "$tmp/pl.svg" '>robot</text>'
  python3 - "$tmp/pl.html" <<'PY' && pass=$((pass + 1)) || { fail=$((fail + 1)); echo "FAIL plugin-html-scene"; }
import json, re, sys
page = open(sys.argv[1]).read()
doc = json.loads(re.search(r'<script type="application/json" id="hpn-data">(.*?)</script>', page, re.S).group(1))
scene = doc["scene"]
assert scene and scene["workspace"] and [b["name"] for b in scene["bodies"]] == ["a", "blocker"], scene
assert doc["frames"] and all("motions" in f for f in doc["frames"]), doc["frames"]
PY
  expect_code plugin-by-name 0 "$hpn" solve "$D/domain.hpn" "$D/problem.hpn" --plugin roads.so --svg "$tmp/pl2.svg"
  expect_grep plugin-by-name-svg "$tmp/pl2.svg" '>blocker</text>'
else
  fail=$((fail + 1)); echo "FAIL plugin: no $roads (examples/plugin builds it)"
fi
# The HTML viewer (the browser checks are tests/viewer): one self-contained page,
# the run's data inlined, no reference to another file; the JSON's final bodies.
expect_code solve-html 0 "$hpn" solve "$D/domain.hpn" "$D/problem.hpn" --html "$tmp/run.html"
expect_grep html-data "$tmp/run.html" '<script type="application/json" id="hpn-data">\{"domain":"doorway"'
if grep -qE '(src|href)="' "$tmp/run.html"; then fail=$((fail + 1)); echo "FAIL html refers to another file"; else pass=$((pass + 1)); fi
expect_code symbolic-html 0 "$hpn" solve "$B/domain.hpn" "$B/problem.hpn" --html "$tmp/b.html"
expect_grep symbolic-html-no-scene "$tmp/b.html" '"scene":null'
expect_code render-html 0 "$hpn" render "$D/domain.hpn" "$D/problem.hpn" --html "$tmp/w.html"
expect_grep render-html-world "$tmp/w.html" '"status":"world"'
expect_code render-no-output 2 "$hpn" render "$D/domain.hpn" "$D/problem.hpn"
expect_grep render-no-output-why "$tmp/err" "hpn: error: render needs -o FILE.svg, --html FILE.html or both"
expect_code html-cannot-write 1 "$hpn" solve "$D/domain.hpn" "$D/problem.hpn" --html "$tmp/no/such/dir/x.html"
expect_grep html-cannot-write-why "$tmp/err" "cannot write"
expect_code json-bodies 0 "$hpn" solve "$D/domain.hpn" "$D/problem.hpn" --json
expect_grep json-bodies-top-level "$tmp/out" '^  "bodies": \['
expect_code overlap 1 "$hpn" solve "$D/domain.hpn" "$src/tests/e2e/inputs/overlap.hpn"
expect_grep overlap-why "$tmp/err" "overlap.hpn:10:3: error: bodies 'a' and 'b' overlap at the start"
# The doorway under faults, ten seeds: always solved, and the blocker moves before a.
for seed in 0 1 2 3 4 5 6 7 8 9; do
  expect_code "doorway-faults-$seed" 0 "$hpn" solve "$D/domain.hpn" "$D/problem.hpn" --fail-rate 0.2 --seed $seed
done
"$hpn" solve "$D/domain.hpn" "$D/problem.hpn" > "$tmp/d.txt"
if [ "$(grep -n 'place(blocker' "$tmp/d.txt" | head -1 | cut -d: -f1)" -lt "$(grep -n 'pick(a' "$tmp/d.txt" | head -1 | cut -d: -f1)" ]; then
  pass=$((pass + 1)); else fail=$((fail + 1)); echo "FAIL doorway: the blocker is not moved before a"; fi
# Five bodies, three in a row before the doorway: solved in the least steps
# (each blocker moved once, nearest first, then a), under faults and slips too.
F="$src/bench/inputs/doorway_five.hpn"
"$hpn" solve "$D/domain.hpn" "$F" > "$tmp/f.txt"
if [ "$(grep -cE '^[0-9]+\. ' "$tmp/f.txt")" -eq 8 ] && [ "$(grep -E '^[0-9]+\. pick' "$tmp/f.txt" | sed -E 's/.*pick\(([a-z]+),.*/\1/' | tr -d '\n')" = dbca ]; then
  pass=$((pass + 1)); else fail=$((fail + 1)); echo "FAIL doorway_five: not d, b, c, then a in 8 steps"; cat "$tmp/f.txt"; fi
for opts in "--fail-rate 0.2 --seed 1" "--fail-rate 0.2 --seed 2" "--slip 0.05 --seed 1"; do
  expect_code "doorway_five $opts" 0 "$hpn" solve "$D/domain.hpn" "$F" $opts
done

# fmt: the examples are in canonical layout; fmt never changes a file twice.
for f in "$ex"/*/*.hpn; do
  expect_code "fmt-check ${f#$src/}" 0 "$hpn" fmt --check "$f"
done
cp "$src/tests/golden/fmt/messy.hpn" "$tmp/m.hpn"
expect_code fmt-rewrites 0 "$hpn" fmt "$tmp/m.hpn"
expect_code fmt-idempotent 0 "$hpn" fmt --check "$tmp/m.hpn"

# Every example: it lints without errors and every problem solves (the three
# that show a no-plan end in one: exit 3). A problem is found as hpn finds
# one: by the first word after blank lines and comments, anywhere under examples/.
first_word() { awk '/^[ \t\r]*(#|$)/ { next } { w = $1; sub(/[#\r].*/, "", w); print w; exit }' "$1"; }
found=0
while IFS= read -r p; do
  [ "$(first_word "$p")" = problem ] || continue
  found=$((found + 1))
  d=$("$hpn" lint "$p" > /dev/null 2>&1; echo $?)
  if [ "$d" != 0 ]; then fail=$((fail + 1)); echo "FAIL lint ${p#$src/}"; continue; fi
  opts=$(grep -oE '#\s*hpn-test:.*' "$p" | sed 's/#\s*hpn-test://')
  [[ $opts =~ ^[[:space:]]*none([[:space:]]|$) ]] && opts=""
  domain=$(dirname "$p")/domain.hpn
  name=$(grep -oE '^problem [A-Za-z0-9_]+ for [A-Za-z0-9_]+' "$p" | awk '{print $4}')
  [ -f "$(dirname "$p")/$name.hpn" ] && domain="$(dirname "$p")/$name.hpn"
  want=0
  case "$p" in */impossible.hpn|*/no_room.hpn|*/no_fit.hpn|*/home_bin.hpn|*/walled_in.hpn|*/against_edge.hpn) want=3 ;; esac
  expect_code "solve ${p#$src/}" "$want" "$hpn" solve "$domain" "$p" $opts
done < <(find "$ex" -name '*.hpn' | sort)
# ... and it found every one: as many as there are plain goldens P.expected
# beside a P.hpn and `# hpn-test: none` lines (`hpn test examples` makes
# every problem have one or the other).
goldens=0
while IFS= read -r e; do [ -f "${e%.expected}.hpn" ] && goldens=$((goldens + 1)); done < <(find "$ex" -name '*.expected')
unchecked=$(grep -rlE '^#\s*hpn-test:\s*none(\s|$)' --include='*.hpn' "$ex" | wc -l)
if [ "$found" -gt 0 ] && [ "$found" -eq $((goldens + unchecked)) ]; then pass=$((pass + 1)); else
  fail=$((fail + 1)); echo "FAIL example problems: the loop found $found, there are $goldens goldens and $unchecked unchecked"; fi
# The finder itself: comments and blank lines before `problem`, a domain, a comment alone.
printf '# a comment\n\n  # another\n\nproblem p for d\n' > "$tmp/fw1.hpn"
printf 'domain d\n# problem p for d\n' > "$tmp/fw2.hpn"
printf '# problem p for d\n' > "$tmp/fw3.hpn"
if [ "$(first_word "$tmp/fw1.hpn")" = problem ] && [ "$(first_word "$tmp/fw2.hpn")" = domain ] &&
   [ -z "$(first_word "$tmp/fw3.hpn")" ]; then pass=$((pass + 1)); else fail=$((fail + 1)); echo "FAIL the example finder"; fi

# The README's solve examples print what the README says (timings aside).
python3 - "$hpn" "$src" <<'PY' && pass=$((pass + 1)) || { fail=$((fail + 1)); echo "FAIL README examples"; }
import re, subprocess, sys
hpn, src = sys.argv[1], sys.argv[2]
readme = open(f"{src}/README.md").read()
ok, blocks = True, re.findall(r"\$ build/cli/hpn (solve [^\n]*examples[^\n]*)\n(.*?)```", readme, re.S)
assert blocks, "no examples found"
for cmd, want in blocks:
    got = subprocess.run([hpn] + cmd.split(), cwd=src, capture_output=True, text=True).stdout
    strip = lambda t: re.sub(r"seconds=[0-9.]+", "", t).strip()
    if strip(got) != strip(want):
        ok = False
        print("README example differs:", cmd, "\n", got)
sys.exit(0 if ok else 1)
PY

# The paper's five domains: solved, the goal checked in the world, in no more
# primitive steps than the paper's Steps column.
for pair in swap:8 wash:13 wash_all:22 clean_house:36 clean_and_tidy:65; do
  name=${pair%%:*} most=${pair##*:}
  "$hpn" solve "$ex/$name/domain.hpn" "$ex/$name/problem.hpn" --json > "$tmp/paper.json"
  if python3 - "$tmp/paper.json" "$most" <<'PY'
import json, sys
j = json.load(open(sys.argv[1]))
ok = j["status"] == "solved" and j["final"]["holds"] is True and j["stats"]["steps"] <= int(sys.argv[2])
ok = ok and all(s["ok"] for s in j["plan"])  # fault-free: every primitive went through
sys.exit(0 if ok else 1)
PY
  then pass=$((pass + 1)); else fail=$((fail + 1)); echo "FAIL paper domain $name (more than $most steps, or the goal does not hold)"; fi
done
# wash succeeds for every one of 10 seeds with a quarter of the primitives failing.
for seed in 1 2 3 4 5 6 7 8 9 10; do
  expect_code "wash faults seed $seed" 0 "$hpn" solve "$ex/wash/domain.hpn" "$ex/wash/problem.hpn" --fail-rate 0.25 --seed "$seed"
done

# No region is special by its name: the wash domain with its washer renamed
# washes in the sink its operator names.
mkdir -p "$tmp/sink"
sed 's/washer/sink/g' "$ex/wash/domain.hpn" > "$tmp/sink/domain.hpn"
sed 's/washer/sink/g' "$ex/wash/problem.hpn" > "$tmp/sink/problem.hpn"
expect_code wash-in-a-sink 0 "$hpn" solve "$tmp/sink/domain.hpn" "$tmp/sink/problem.hpn"

# The language reference explains every diagnostic code.
for code in $(grep -oE '"[EW][0-9]{4}"' "$src/frontend/diagnostics.def" | tr -d '"'); do
  if grep -q "^| $code |" "$src/docs/language.md"; then pass=$((pass + 1)); else fail=$((fail + 1)); echo "FAIL docs: $code is not explained in docs/language.md"; fi
done

echo "$pass passed, $fail failed, $skip skipped"
[ "$fail" -eq 0 ]
