#!/usr/bin/env python3
"""An independent PDDL plan validator for the tests (it shares no code with
hpn): typing (types with several parents, `either`), ADL preconditions and
goals (and, or, not, imply, forall, exists, equality), conditional effects
(forall and when in an effect), derived predicates (stratified), and action costs
(constants, and functions of the objects given in :init).

  validate.py DOMAIN PROBLEM PLAN     exit 0 when the plan is valid
"""
import re, sys


def sexpr(text):
    # A "?" starts a word wherever it stands, as Fast Downward's reader has
    # it: zenotravel writes (aircraft?a).
    text = re.sub(r";[^\n]*", "", text).lower().replace("?", " ?")
    tokens = re.findall(r"[()]|[^\s()]+", text)
    stack = [[]]
    for t in tokens:
        if t == "(":
            stack.append([])
        elif t == ")":
            top = stack.pop()
            stack[-1].append(top)
        else:
            stack[-1].append(t)
    return stack[0][0]


def typed(items):
    out, pending = [], []
    i = 0
    while i < len(items):
        if items[i] == "-":
            out += [(n, items[i + 1]) for n in pending]
            pending = []
            i += 2
        else:
            pending.append(items[i])
            i += 1
    return out + [(n, "object") for n in pending]


class Invalid(Exception):
    pass


def conj(f):
    if not f:
        return []
    if f[0] == "and":
        return [lit for g in f[1:] for lit in conj(g)]
    return [f]


def main():
    dom, prob = sexpr(open(sys.argv[1]).read()), sexpr(open(sys.argv[2]).read())
    parents, actions, costs, derived = {}, {}, False, []
    for sec in dom[2:]:
        if sec[0] == ":types":
            for n, t in typed(sec[1:]):
                parents.setdefault(n, set()).add(t if isinstance(t, str) else tuple(t))
        elif sec[0] == ":requirements":
            costs = ":action-costs" in sec
        elif sec[0] == ":derived":
            derived.append((sec[1][0], typed(sec[1][1:]), sec[2]))
        elif sec[0] == ":action":
            a = {"params": [], "pre": [], "eff": []}
            for k in range(2, len(sec), 2):
                key, val = sec[k], sec[k + 1]
                if key == ":parameters":
                    a["params"] = typed(val)
                elif key == ":precondition":
                    a["pre"] = conj(val)
                elif key == ":effect":
                    a["eff"] = conj(val)
            actions[sec[1]] = a
    types, state, goal, values = {}, set(), [], {}
    for sec in dom[2:]:
        if sec[0] == ":constants":
            types.update(dict(typed(sec[1:])))
    for sec in prob[2:]:
        if sec[0] == ":objects":
            types.update(dict(typed(sec[1:])))
        elif sec[0] == ":init":
            state |= {tuple(a) for a in sec[1:] if a[0] != "="}
            values.update({tuple(a[1]): float(a[2]) for a in sec[1:] if a[0] == "="})
        elif sec[0] == ":goal":
            goal = conj(sec[1])

    def isa(t, want):
        if isinstance(want, list):  # (either a b ...)
            return any(isa(t, w) for w in want[1:])
        seen, todo = set(), [t]
        while todo:
            u = todo.pop()
            if u == want:
                return True
            if u not in seen:
                seen.add(u)
                todo += parents.get(u, ())
        return want == "object"

    def ground(atom, b):
        return tuple(b.get(x, x) for x in atom)

    def holds(f, b):
        """Evaluates a condition (ADL: and, or, not, imply, forall, exists, =)."""
        if not f:
            return True
        head = f[0]
        if head == "and":
            return all(holds(g, b) for g in f[1:])
        if head == "or":
            return any(holds(g, b) for g in f[1:])
        if head == "not":
            return not holds(f[1], b)
        if head == "imply":
            return not holds(f[1], b) or holds(f[2], b)
        if head in ("forall", "exists"):
            combos = [dict(b)]
            for v, t in typed(f[1]):
                combos = [dict(c, **{v: o}) for c in combos for o in types if isa(types[o], t)]
            results = (holds(f[2], c) for c in combos)
            return all(results) if head == "forall" else any(results)
        if head == "=":
            return b.get(f[1], f[1]) == b.get(f[2], f[2])
        return ground(f, b) in state

    def used(f, neg, out):
        """The derived predicates a condition uses, with whether negated."""
        if not f or not isinstance(f, list):
            return
        head = f[0]
        if head in ("and", "or"):
            for g in f[1:]:
                used(g, neg, out)
        elif head == "not":
            used(f[1], not neg, out)
        elif head == "imply":
            used(f[1], not neg, out)
            used(f[2], neg, out)
        elif head in ("forall", "exists"):
            used(f[2], neg, out)
        elif head in names:
            out.append((head, neg))

    names = {d[0] for d in derived}
    level = {n: 0 for n in names}
    for _ in range(len(derived) + 1):  # each predicate above what it negates
        for head, _, body in derived:
            uses = []
            used(body, False, uses)
            for q, neg in uses:
                level[head] = max(level[head], level[q] + (1 if neg else 0))

    def derive():
        """Recomputes the derived atoms of the state, stratum by stratum."""
        nonlocal state
        state = {a for a in state if a[0] not in names}
        for k in sorted(set(level.values())):
            changed = True
            while changed:
                changed = False
                for head, params, body in derived:
                    if level[head] != k:
                        continue
                    combos = [{}]
                    for v, t in params:
                        combos = [dict(c, **{v: o}) for c in combos for o in types if isa(types[o], t)]
                    for c in combos:
                        atom = (head,) + tuple(c[v] for v, _ in params)
                        if atom not in state and holds(body, c):
                            state.add(atom)
                            changed = True

    derive()
    total = 0
    steps = [l.split(";")[0].strip() for l in open(sys.argv[3])]
    steps = [s for s in steps if s]
    for n, s in enumerate(steps, 1):
        words = s.strip("()").lower().split()
        a = actions.get(words[0])
        if a is None or len(a["params"]) != len(words) - 1:
            print(f"step {n}: bad action {s}")
            return 1
        b = {}
        for (v, t), o in zip(a["params"], words[1:]):
            if o not in types or not isa(types[o], t):
                print(f"step {n}: {o} is not a {t}")
                return 1
            b[v] = o
        for lit in a["pre"]:
            if not holds(lit, b):
                print(f"step {n}: precondition {lit} fails")
                return 1
        adds, dels = [], []

        def effect(lit, b):
            """Collects what an effect does, read in the state before the step."""
            nonlocal total
            if not lit:
                return
            if lit[0] == "and":
                for e in lit[1:]:
                    effect(e, b)
            elif lit[0] == "forall":
                combos = [dict(b)]
                for v, t in typed(lit[1]):
                    combos = [dict(c, **{v: o}) for c in combos for o in types if isa(types[o], t)]
                for c in combos:
                    effect(lit[2], c)
            elif lit[0] == "when":
                if holds(lit[1], b):
                    effect(lit[2], b)
            elif lit[0] == "increase":
                if isinstance(lit[2], list):
                    term = ground(lit[2], b)
                    if term not in values:
                        raise Invalid(f"step {n}: cost {term} has no value")
                    total += values[term]
                else:
                    total += float(lit[2])
            elif lit[0] == "not":
                dels.append(ground(lit[1], b))
            else:
                adds.append(ground(lit, b))

        try:
            for lit in a["eff"]:
                effect(lit, b)
        except Invalid as e:
            print(e)
            return 1
        state -= set(dels)
        state |= set(adds)
        derive()
        if not costs:
            total += 1
    for lit in goal:
        if not holds(lit, {}):
            print(f"goal {lit} fails")
            return 1
    print(f"valid: {len(steps)} steps, cost {total:g}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
