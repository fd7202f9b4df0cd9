#!/usr/bin/env bash
# Learning operators end to end (docs/learning.md): for blocks, gripper and
# delivery, `hpn record` walks five training problems of bench/learn_gen.py,
# `hpn learn` learns a domain from the walks, and the learned domain
#   - is in `hpn fmt`'s layout and lints with no warning the original's lint
#     of the same problem does not give too;
#   - solves 8 fresh problems larger than any walked, in both directions,
#     every plan accepted by `hpn validate` against the original domain;
# recording and learning are deterministic per seed; a learned domain with a
# precondition taken out (a planted bug) has some plan the original rejects.
#   tests/learn/run.sh HPN SOURCE_DIR
set -u
hpn=$1
src=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
pass=0
fail=0
check() {  # check NAME COMMAND...: passes when the command succeeds
  local name=$1
  shift
  if "$@" > "$work/out" 2>&1; then
    pass=$((pass + 1))
  else
    fail=$((fail + 1))
    echo "FAIL $name"
    sed 's/^/  /' "$work/out" | head -20
  fi
}
gen() { python3 "$src/bench/learn_gen.py" "$@"; }
original() { python3 -c "import sys; sys.path.insert(0, '$src/bench'); import learn_gen; print('$src/' + learn_gen.DOMAINS['$1'])"; }
fresh() {  # fresh DOMAIN SEED: a problem larger than the training ones
  python3 -c "import sys; sys.path.insert(0, '$src/bench'); import learn_gen
print(learn_gen.problem('$1', $2, learn_gen.fresh_size('$1', $2)), end='')"
}
# Every plan of the learned domain on the fresh problems is valid in the original.
solve_fresh() {  # solve_fresh DOMAIN LEARNED [SOLVE OPTIONS]
  local d=$1 learned=$2
  shift 2
  for s in $(seq 101 108); do
    fresh "$d" "$s" > "$work/fresh.hpn"
    "$hpn" solve "$learned" "$work/fresh.hpn" --plan-out "$work/fresh.plan" --timeout 20 "$@" > /dev/null ||
      { echo "no plan for fresh problem $s"; return 1; }
    "$hpn" validate "$(original "$d")" "$work/fresh.hpn" "$work/fresh.plan" ||
      { echo "fresh problem $s: the original rejects the plan"; return 1; }
  done
}
# The warnings of lint on DOMAIN with PROBLEM, without the file names.
warnings() { "$hpn" lint "$1" "$2" 2>&1 | grep -o 'warning: .*' | sort -u; }
for d in blocks gripper delivery; do
  files=()
  for seed in 1 2 3 4 5; do
    gen "$d" "$seed" > "$work/$d-train$seed.hpn"
    "$hpn" record "$(original "$d")" "$work/$d-train$seed.hpn" --steps 20 --seed "$seed" \
      -o "$work/$d-$seed.jsonl" 2> /dev/null
    files+=("$work/$d-$seed.jsonl")
  done
  check "$d: record is deterministic per seed" bash -c \
    "'$hpn' record '$(original "$d")' '$work/$d-train1.hpn' --steps 20 --seed 1 | cmp - '$work/$d-1.jsonl'"
  check "$d: another seed walks another way" bash -c \
    "! '$hpn' record '$(original "$d")' '$work/$d-train1.hpn' --steps 20 --seed 9 | cmp -s - '$work/$d-1.jsonl'"
  check "$d: learn" "$hpn" learn "${files[@]}" -o "$work/$d.hpn" --name "$d"
  check "$d: learn is deterministic" bash -c "'$hpn' learn ${files[*]} --name $d | cmp - '$work/$d.hpn'"
  check "$d: the learned domain is formatted" "$hpn" fmt --check "$work/$d.hpn"
  fresh "$d" 101 > "$work/lint.hpn"
  check "$d: the learned domain lints as the original does" bash -c \
    "diff <(warnings '$work/$d.hpn' '$work/lint.hpn' | sed 's/operator .[A-Za-z0-9]*./operator/') \
          <(warnings '$(original "$d")' '$work/lint.hpn' | sed 's/operator .[A-Za-z0-9]*./operator/') |
       grep '^<' && exit 1 || exit 0"
  check "$d: fresh problems, regression (the default)" solve_fresh "$d" "$work/$d.hpn"
  check "$d: fresh problems, progression" solve_fresh "$d" "$work/$d.hpn" --direction progression
done
# Proposed abstraction levels: the learned blocks domain with them still
# solves the fresh problems with valid plans, and has a level-1 precondition.
check "blocks --levels: learn" "$hpn" learn "$work"/blocks-?.jsonl -o "$work/blocks_levels.hpn" --name blocks --levels
check "blocks --levels: a precondition at level 1" grep -q '^  pre 1: ' "$work/blocks_levels.hpn"
check "blocks --levels: fresh problems" solve_fresh blocks "$work/blocks_levels.hpn"
# A planted bug: blocks' stack without Clear(B2) stacks on covered blocks.
sed '/^operator StackOn(/,/^}/{/pre: Clear(B2)/d}' "$work/blocks.hpn" > "$work/planted.hpn"
planted_rejected() {
  for s in $(seq 101 130); do
    fresh blocks "$s" > "$work/fresh.hpn"
    "$hpn" solve "$work/planted.hpn" "$work/fresh.hpn" --plan-out "$work/fresh.plan" --timeout 20 > /dev/null 2>&1 ||
      continue
    "$hpn" validate "$(original blocks)" "$work/fresh.hpn" "$work/fresh.plan" > /dev/null 2>&1 || return 0
  done
  return 1
}
check "the planted bug's plans are rejected by the original" bash -c "! cmp -s '$work/planted.hpn' '$work/blocks.hpn'"
check "some plan of the planted bug is rejected" planted_rejected
# A precondition that must be false (a door not locked) is learned from the
# refused steps: the learned domain's plan for a fresh problem with two
# locked doors is accepted by the original.
for seed in 1 2 3; do
  "$hpn" record "$src/tests/learn/doors.hpn" "$src/tests/learn/doors_train.hpn" --steps 100 --seed "$seed" \
    -o "$work/doors-$seed.jsonl" 2> /dev/null
done
check "doors: learn" "$hpn" learn "$work"/doors-?.jsonl -o "$work/doors.hpn" --name doors
check "doors: the door must not be locked" grep -q 'pre: Locked(R., R.) = false' "$work/doors.hpn"
check "doors: a fresh problem's plan is valid" bash -c "
  '$hpn' solve '$work/doors.hpn' '$src/tests/learn/doors_fresh.hpn' --plan-out '$work/doors.plan' > /dev/null &&
  '$hpn' validate '$src/tests/learn/doors.hpn' '$src/tests/learn/doors_fresh.hpn' '$work/doors.plan'"
check "--name must be an identifier" bash -c "
  '$hpn' learn '$work/doors-1.jsonl' --name 'foo bar' 2> '$work/err'; [ \$? -eq 2 ] && grep -q 'not an identifier' '$work/err'"
# Suggesters that learn: --experience logs every suggester call of a world's
# run (candidates, 8 features each, which the executed plan used); hpn train
# is deterministic; a model trained to prefer each call's last candidate
# puts it first, and the run still solves (checked in the world by solve).
wash="$src/examples/wash"
check "--experience logs the suggester calls" bash -c "
  '$hpn' solve '$wash/domain.hpn' '$wash/problem.hpn' --experience '$work/exp.jsonl' > /dev/null &&
  python3 -c \"
import json, sys
calls = [json.loads(l) for l in open('$work/exp.jsonl')]
used = [c for c in calls if any(x['used'] for x in c['candidates'])]
assert calls and used, 'no calls or none used'
assert all(len(x['features']) == 8 for c in calls for x in c['candidates'])
assert all(c['solved'] and c['problem'] == 'wash_one' for c in calls)
\""
python3 -c "
import json
out = open('$work/last.jsonl', 'w')
for l in open('$work/exp.jsonl'):
    c = json.loads(l)
    for i, x in enumerate(c['candidates']):
        x['used'] = i == len(c['candidates']) - 1
    out.write(json.dumps(c) + '\n')
"
check "train" "$hpn" train "$work/last.jsonl" -o "$work/last.json"
check "train is deterministic" bash -c "'$hpn' train '$work/last.jsonl' -o '$work/again.json' && cmp '$work/last.json' '$work/again.json'"
check "a model puts the candidates it prefers first" bash -c "
  '$hpn' solve '$wash/domain.hpn' '$wash/problem.hpn' --suggester-model '$work/last.json' \
    --experience '$work/ranked.jsonl' > /dev/null &&
  python3 -c \"
import json
calls = [json.loads(l) for l in open('$work/ranked.jsonl')]
multi = [c for c in calls if len(c['candidates']) > 1]
assert multi, 'no call with two candidates'
last_first = sum(c['candidates'][0]['features'][1] == len(c['candidates']) - 1 for c in multi)
assert last_first == len(multi), f'{last_first} of {len(multi)} calls put their last candidate first'
\""
check "a file that is not a model is refused" bash -c "
  echo '{' > '$work/bad.json'; ! '$hpn' solve '$wash/domain.hpn' '$wash/problem.hpn' --suggester-model '$work/bad.json' 2> '$work/err' &&
  grep -q 'is not a model hpn train wrote' '$work/err'"
echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]
