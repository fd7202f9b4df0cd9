#!/usr/bin/env bash
# PDDL end to end: solve our own small domains and a quick subset of the IPC
# instances in ../shared/pddl (read in place, never copied), and check every
# plan with `hpn validate` and with the independent validate.py; a corrupted
# plan must be rejected at the step at fault. Without the IPC instances
# ($HPN_PDDL_DIR, default ../shared/pddl) the rest still runs, and then the
# suite exits 77 (skipped in ctest) unless something failed.
#   tests/pddl/run.sh BUILD/cli/hpn SOURCE_DIR
set -u
hpn=$(realpath "$1")
src=$(realpath "$2")
here="$src/tests/pddl"
ipc="${HPN_PDDL_DIR:-$src/../shared/pddl}"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
pass=0
fail=0
skip=0
ipc_cases="blocks/probBLOCKS-4-0 blocks/probBLOCKS-6-0 blocks/probBLOCKS-8-0 gripper/prob01 gripper/prob02 miconic/s1-0"

check() {  # domain problem [solve options...]
  local d=$1 p=$2 name
  name=$(basename "$(dirname "$p")")/$(basename "$p")
  if ! "$hpn" solve "$d" "$p" --timeout 60 "${@:3}" --plan-out "$tmp/plan" > "$tmp/out" 2> "$tmp/err"; then
    fail=$((fail + 1)); echo "FAIL solve $name: $(tail -1 "$tmp/out")"; return
  fi
  if "$hpn" validate "$d" "$p" "$tmp/plan" > /dev/null 2> "$tmp/verr"; then pass=$((pass + 1));
  else fail=$((fail + 1)); echo "FAIL hpn validate $name: $(cat "$tmp/verr")"; fi
  if python3 "$here/validate.py" "$d" "$p" "$tmp/plan" > "$tmp/vout"; then pass=$((pass + 1));
  else fail=$((fail + 1)); echo "FAIL validate.py $name: $(cat "$tmp/vout")"; fi
}

# A plan both validators must refuse; hpn validate's diagnostic matches `want` (grep -E).
rejected() {  # domain problem plan want what
  local d=$1 p=$2 plan=$3 want=$4 what=$5
  if "$hpn" validate "$d" "$p" "$plan" 2> "$tmp/why"; then
    fail=$((fail + 1)); echo "FAIL: $what was accepted"
  elif grep -qE "$want" "$tmp/why"; then pass=$((pass + 1));
  else fail=$((fail + 1)); echo "FAIL: $what: $(cat "$tmp/why")"; fi
  python3 "$here/validate.py" "$d" "$p" "$plan" > /dev/null \
    && { fail=$((fail + 1)); echo "FAIL: validate.py accepted $what"; } || pass=$((pass + 1))
}

check "$here/deliver-domain.pddl" "$here/deliver-p1.pddl"
check "$here/roads-domain.pddl" "$here/roads-p1.pddl"
check "$here/kinds-domain.pddl" "$here/kinds-p1.pddl"
check "$here/adl-domain.pddl" "$here/adl-p1.pddl"
check "$here/choice-domain.pddl" "$here/choice-p1.pddl"
check "$here/doubling-domain.pddl" "$here/doubling-p1.pddl"
check "$here/when-domain.pddl" "$here/when-p1.pddl"
check "$here/derived-domain.pddl" "$here/derived-p1.pddl"
check "$here/lift-domain.pddl" "$here/lift-p1.pddl"
check "$here/wide-domain.pddl" "$here/wide-p1.pddl"
check "$here/wide-domain.pddl" "$here/wide-p1.pddl" --direction regression
check "$src/tests/golden/ir/inputs/toggle-domain.pddl" "$src/tests/golden/ir/inputs/toggle-p1.pddl"
# Conditional effects: without the steps that pick i2 up and put it down, the robot's moves
# leave it where it was, and both validators say the goal fails.
"$hpn" solve "$here/when-domain.pddl" "$here/when-p1.pddl" --plan-out "$tmp/when" > /dev/null
grep -v -e '^(grab i2' -e '^(drop i2' "$tmp/when" > "$tmp/when-bad"
rejected "$here/when-domain.pddl" "$here/when-p1.pddl" "$tmp/when-bad" \
  'the goal \(at i2 c\) does not hold' "a plan that leaves i2 behind"
# Derived predicates: without closing the door the robot came through, r3
# is still reachable, so not cut off.
"$hpn" solve "$here/derived-domain.pddl" "$here/derived-p1.pddl" --plan-out "$tmp/derived" > /dev/null
grep -v '^(close-door' "$tmp/derived" > "$tmp/derived-bad"
rejected "$here/derived-domain.pddl" "$here/derived-p1.pddl" "$tmp/derived-bad" \
  'the goal \(cut-off r3\) does not hold' "a plan that leaves r3 reachable"
# ADL: a plan without its first step fails at step 3 (someone is in the hall),
# one without its last fails the quantified goal; both validators say so.
"$hpn" solve "$here/adl-domain.pddl" "$here/adl-p1.pddl" --plan-out "$tmp/adl" > /dev/null
sed '1d' "$tmp/adl" > "$tmp/adl-bad"
if "$hpn" validate "$here/adl-domain.pddl" "$here/adl-p1.pddl" "$tmp/adl-bad" 2> "$tmp/why"; then
  fail=$((fail + 1)); echo "FAIL: an ADL plan without its first step was accepted"
elif grep -q 'adl-bad:3:1: error: step 3 (open-door ann hall): precondition (not (exists (?b - agent) (in ?b hall))) does not hold' "$tmp/why"; then
  pass=$((pass + 1))
else fail=$((fail + 1)); echo "FAIL: ADL precondition diagnosis: $(cat "$tmp/why")"; fi
sed '$d' "$tmp/adl" > "$tmp/adl-short"
"$hpn" validate "$here/adl-domain.pddl" "$here/adl-p1.pddl" "$tmp/adl-short" 2> "$tmp/why" \
  && { fail=$((fail + 1)); echo "FAIL: an ADL plan short of its goal was accepted"; } || pass=$((pass + 1))
for bad in adl-bad adl-short; do
  python3 "$here/validate.py" "$here/adl-domain.pddl" "$here/adl-p1.pddl" "$tmp/$bad" > /dev/null \
    && { fail=$((fail + 1)); echo "FAIL: validate.py accepted $bad"; } || pass=$((pass + 1))
done
# Costs that are functions: a drive on a road without a length is refused by both validators.
printf '(drive car a c)\n(drive car c d)\n' > "$tmp/roads-bad"
rejected "$here/roads-domain.pddl" "$here/roads-p1.pddl" "$tmp/roads-bad" \
  'roads-bad:2:1: error: step 2 \(drive car c d\): its cost \(road-length c d\) has no value in :init' \
  "a plan with an undefined cost"
if [ -d "$ipc" ]; then
  for p in $ipc_cases; do
    check "$ipc/$(dirname $p)/domain.pddl" "$ipc/$p.pddl"
  done
  # A corrupted plan: the fourth step removed.
  "$hpn" solve "$ipc/blocks/domain.pddl" "$ipc/blocks/probBLOCKS-6-0.pddl" --plan-out "$tmp/good" > /dev/null
  sed '4d' "$tmp/good" > "$tmp/bad"
  rejected "$ipc/blocks/domain.pddl" "$ipc/blocks/probBLOCKS-6-0.pddl" "$tmp/bad" \
    '^.*bad:4:1: error: step 4 .*: precondition .* does not hold$' "a corrupted plan"
else
  for p in $ipc_cases; do echo "SKIP $p: no $ipc"; skip=$((skip + 2)); done  # hpn validate, validate.py
  echo "SKIP the corrupted plan: no $ipc"
  skip=$((skip + 2))
fi
# --timeout holds while operators are instantiated: an action of 8
# parameters over 12 objects has 12^8 instances (hours of enumeration);
# --timeout 1 must end with `limit` (exit 5) long before.
python3 - "$tmp" <<'PY'
import sys
n, k = 8, 12
params = " ".join(f"?x{i}" for i in range(n))
pres = " ".join(f"(p ?x{i})" for i in range(n))
objs = " ".join(f"o{i}" for i in range(k))
open(sys.argv[1] + "/wide-d.pddl", "w").write(
    "(define (domain wide) (:requirements :strips :typing) (:types t)"
    " (:predicates (p ?x - t) (q ?x - t) (goal))"
    " (:action flip :parameters (?x - t) :precondition (q ?x) :effect (and (p ?x) (not (q ?x))))"
    f" (:action all :parameters ({params} - t) :precondition (and {pres}) :effect (goal)))")
init = " ".join(f"(q o{i})" for i in range(k))
open(sys.argv[1] + "/wide-p.pddl", "w").write(
    f"(define (problem wide1) (:domain wide) (:objects {objs} - t) (:init {init}) (:goal (goal)))")
PY
start=$(date +%s%N)
"$hpn" solve "$tmp/wide-d.pddl" "$tmp/wide-p.pddl" --timeout 1 > "$tmp/wout" 2> "$tmp/werr"
code=$?
ms=$(( ($(date +%s%N) - start) / 1000000 ))
if [ "$code" -eq 5 ] && [ "$ms" -lt 10000 ] && grep -q "the time limit was reached" "$tmp/werr"; then pass=$((pass + 1));
else fail=$((fail + 1)); echo "FAIL: --timeout 1 during instantiation: exit $code after $ms ms: $(tail -1 "$tmp/werr")"; fi
# --timeout counts from when the command began: with none left, the run ends
# while the input is translated, as a `limit` (exit 5) that says so (E0811).
"$hpn" solve "$here/wide-domain.pddl" "$here/wide-p1.pddl" --timeout 0 > "$tmp/tout" 2> "$tmp/terr"
code=$?
if [ "$code" -eq 5 ] && grep -q "^limit: .*expansions=0" "$tmp/tout" &&
   grep -q "time limit (--timeout) was reached while translating" "$tmp/terr"; then pass=$((pass + 1));
else fail=$((fail + 1)); echo "FAIL: --timeout 0 while translating: exit $code: $(cat "$tmp/tout" "$tmp/terr")"; fi

# Round trip: export an .hpn example, solve the PDDL, validate in the original.
for pair in blocks/domain.hpn:blocks/problem.hpn blocks/domain.hpn:blocks/tower4.hpn blocks/blocks_hier.hpn:blocks/undo_hier.hpn \
            swap_symbolic/domain.hpn:swap_symbolic/problem.hpn swap_symbolic/domain.hpn:swap_symbolic/three.hpn; do
  d="$src/examples/${pair%%:*}"; p="$src/examples/${pair##*:}"
  rm -rf "$tmp/x"
  if ! "$hpn" export-pddl "$d" "$p" -o "$tmp/x" > /dev/null 2> "$tmp/xerr"; then
    fail=$((fail + 1)); echo "FAIL export-pddl $pair: $(cat "$tmp/xerr")"; continue
  fi
  xp=$(ls "$tmp/x"/*.pddl | grep -v domain.pddl)
  if "$hpn" solve "$tmp/x/domain.pddl" "$xp" --plan-out "$tmp/xplan" > /dev/null \
     && "$hpn" validate "$d" "$p" "$tmp/xplan" > /dev/null 2> "$tmp/xerr" \
     && python3 "$here/validate.py" "$tmp/x/domain.pddl" "$xp" "$tmp/xplan" > /dev/null; then
    pass=$((pass + 1))
  else
    fail=$((fail + 1)); echo "FAIL round trip $pair: $(cat "$tmp/xerr")"
  fi
done
# What PDDL cannot say is refused, naming the operator.
if "$hpn" export-pddl "$src/examples/doorway/domain.hpn" "$src/examples/doorway/problem.hpn" -o "$tmp/y" 2> "$tmp/yerr"; then
  fail=$((fail + 1)); echo "FAIL: a geometric problem was exported"
else pass=$((pass + 1)); fi

# Plans of .hpn examples validate against their own domain.
"$hpn" solve "$src/examples/blocks/domain.hpn" "$src/examples/blocks/tower4.hpn" --plan-out "$tmp/b" > /dev/null
"$hpn" validate "$src/examples/blocks/domain.hpn" "$src/examples/blocks/tower4.hpn" "$tmp/b" > /dev/null \
  && pass=$((pass + 1)) || { fail=$((fail + 1)); echo "FAIL: validate of an .hpn plan"; }
echo "$pass passed, $fail failed, $skip skipped"
[ "$fail" -eq 0 ] || exit 1
if [ "$skip" -gt 0 ]; then echo "SKIPPED: the IPC instances (no $ipc)"; exit 77; fi
