"""The differential harness's oracle: the meaning of a generated task
(model.py), computed from the model alone, with no code of hpn's.

* `regression_optimum`: blind uniform-cost search over goals as
  docs/language.md section 6 defines PLAN for .hpn (regression through
  targets, side effects that clobber or achieve, conflicts, every
  precondition at once). No pruning but what the language itself prunes.
* `forward_optimum`: uniform-cost search over states, with PDDL's meaning
  for PDDL tasks (deletes before adds) and the .hpn meaning of execution
  for .hpn tasks (side effects in order, then the target).
* `replay`: runs an executed plan (operator and arguments per step) in the
  model and says whether every step applies and the goal holds at the end.

A search that meets more than `limit` nodes answers None (unknown), and the
harness does not judge that case. Internally a state is a tuple of values,
one per ground atom, and a literal an (atom index, value) pair.
"""
import heapq
import itertools
from collections import deque


class Compiled:
    """A task's ground atoms and instances, indexed."""

    def __init__(self, task, goal=None):
        self.task = task
        self.atoms = task.atoms()
        self.index = {a: i for i, a in enumerate(self.atoms)}
        self.default = tuple(False if task.fluents[f][1] == "bool" else None for f, _ in self.atoms)
        self.instances = hpn_instances(self, goal) if task.kind == "hpn" else pddl_actions(self)

    def state(self, values):
        s = list(self.default)
        for a, v in values.items():
            s[self.index[a]] = v
        return tuple(s)

    def lits(self, pairs):
        return [(self.index[a], v) for a, v in pairs]

    def as_dict(self, s):
        return {a: v for a, v, d in zip(self.atoms, s, self.default) if v != d}


def compiled(task):
    """The task's Compiled form, made once."""
    if getattr(task, "_compiled", None) is None:
        task._compiled = Compiled(task)
    return task._compiled


# ---------------------------------------------------------------- instances


def _bindings(task, op, goal=None):
    """Every complete binding of op's variables: params over their types'
    objects, `exists` over their candidates (a goal-reading one against
    `goal`, a set of (atom, value); None: every candidate, as execution may
    choose any)."""
    envs = [{}]
    for p in op.params:
        envs = [dict(e, **{p.name: o}) for e in envs for o in task.objects_of(p.type)]
    for c in op.clauses:
        if c[0] != "exists":
            continue
        v = c[1]
        nxt = []
        for e in envs:
            if v.source == "goal":
                g, t = op.reads_goal
                done = set() if goal is None else {a[1][0] for a, val in goal if a[0] == g and val is True}
                cands = [o for o in task.objects_of(t) if o not in done]
            else:
                cands = [o for o in task.objects_of(v.type) if o != e.get(v.minus)]
            nxt += [dict(e, **{v.name: o}) for o in cands]
        envs = nxt
    return envs


def _ground(lit, env):
    def term(x):
        if x is True or x is False or x is None:
            return x
        return env.get(x, x)  # a variable, or an object

    return (lit.fluent, tuple(term(a) for a in lit.args)), term(lit.value)


def _type_ok(task, value, vtype):
    if vtype == "bool":
        return value is True or value is False
    return value is None or value in task.objects_of(vtype)


class Inst:
    __slots__ = ("op", "env", "target", "pres", "sides", "cost")


def hpn_instances(c, goal=None):
    """Ground .hpn instances. `sides`: atom -> the value the side effects
    leave it (applied in order, the later wins; a forall expanded over the
    atoms it matches); the target is applied after them."""
    task = c.task
    out = []
    for op in task.operators:
        for env in _bindings(task, op, goal):
            (tatom, tval) = _ground(op.target, env)
            if not _type_ok(task, tval, task.fluents[tatom[0]][1]):
                continue
            i = Inst()
            i.op, i.env, i.cost = op, env, op.cost
            i.target = (c.index[tatom], tval)
            i.pres = [(c.index[a], v) for a, v in (_ground(cl[1], env) for cl in op.clauses if cl[0] == "pre")]
            sides = {}
            for cl in op.clauses:
                if cl[0] != "effect":
                    continue
                lit = cl[1]
                (f, args), v = _ground(lit, env)
                if lit.forall:
                    q, qt = lit.forall
                    for x in task.objects_of(qt):
                        full = tuple(x if lit.args[k] == q else a for k, a in enumerate(args))
                        sides[c.index[(f, full)]] = v
                else:
                    sides[c.index[(f, args)]] = v
            i.sides = sides
            out.append(i)
    return out


def pddl_actions(c):
    """Ground PDDL actions; `sides` holds every effect, adds over deletes."""
    task = c.task
    out = []
    for op in task.operators:
        for env in _bindings(task, op):
            if not all((env[a] == env[b]) == eq for a, b, eq in op.eqs):
                continue
            i = Inst()
            i.op, i.env, i.cost, i.target = op, env, op.cost, None
            i.pres = [(c.index[a], v) for a, v in (_ground(cl[1], env) for cl in op.clauses if cl[0] == "pre")]
            effs = [_ground(cl[1], env) for cl in op.clauses if cl[0] == "effect"]
            sides = {c.index[a]: False for a, v in effs if not v}
            sides.update({c.index[a]: True for a, v in effs if v})
            i.sides = sides
            out.append(i)
    return out


# ---------------------------------------------------------------- forward


def _holds(s, lits):
    return all(s[i] == v for i, v in lits)


def _apply(s, inst):
    n = list(s)
    for i, v in inst.sides.items():
        n[i] = v
    if inst.target is not None:
        n[inst.target[0]] = inst.target[1]
    return tuple(n)


def _successors(c, s):
    return [(inst, _apply(s, inst)) for inst in c.instances if _holds(s, inst.pres)]


def forward_states(task, limit):
    """Every state reachable from init (as dicts), or None past `limit`."""
    c = compiled(task)
    start = c.state(task.init)
    seen = {start}
    todo = deque([start])
    while todo:
        s = todo.popleft()
        for _inst, t in _successors(c, s):
            if t not in seen:
                if len(seen) >= limit:
                    return None
                seen.add(t)
                todo.append(t)
    return [c.as_dict(s) for s in seen]


def random_walk(task, rng, steps):
    c = compiled(task)
    s = c.state(task.init)
    for _ in range(steps):
        succ = _successors(c, s)
        if not succ:
            break
        s = rng.choice(succ)[1]
    return c.as_dict(s)


def forward_optimum(task, state=None, limit=50000):
    """The cost of a cheapest plan from `state` (a dict; default init) by
    forward uniform-cost search; inf when none; None past `limit`."""
    c = compiled(task)
    start = c.state(task.init if state is None else state)
    goal = c.lits(task.goal)
    tie = itertools.count()
    heap = [(0, next(tie), start)]
    best = {start: 0}
    while heap:
        g, _t, s = heapq.heappop(heap)
        if g > best[s]:
            continue
        if _holds(s, goal):
            return g
        for inst, t in _successors(c, s):
            ng = g + inst.cost
            if ng < best.get(t, float("inf")):
                if len(best) >= limit:
                    return None
                best[t] = ng
                heapq.heappush(heap, (ng, next(tie), t))
    return float("inf")


# ---------------------------------------------------------------- regression


def _conflict_pairs(c):
    """The literal pairs no goal may hold together: declared conflicts."""
    pairs = set()
    for x, y in c.task.conflicts:
        t = c.task.fluents[x.fluent][0][0]
        for o in c.task.objects_of(t):
            a = (c.index[(x.fluent, (o,))], x.value)
            b = (c.index[(y.fluent, (o,))], y.value)
            pairs.add((a, b))
    return pairs


def _consistent(goal, pairs):
    atoms = {}
    for i, v in goal:
        if atoms.setdefault(i, v) != v:
            return False
    return not any(a in goal and b in goal for a, b in pairs)


def _preimage(goal, lit, inst):
    """The preimage of `goal` regressing `lit` through `inst`, or None when
    a side effect clobbers a literal of the goal."""
    kept = []
    for i, v in goal:
        if (i, v) == lit:
            continue
        e = inst.sides.get(i, _NONE)
        if e is _NONE:
            kept.append((i, v))
        elif e != v:
            return None
    return frozenset(kept).union(inst.pres)


_NONE = object()


def regression_optimum(task, state=None, limit=30000):
    """The cost of a cheapest plan as PLAN's regression defines it (flat:
    every precondition at once), by uniform cost over goals from the
    problem's goal to one that holds in `state`; inf when none, None past
    `limit`."""
    c = compiled(task)
    s = c.state(task.init if state is None else state)
    pairs = _conflict_pairs(c)
    reads_goal = any(op.reads_goal for op in task.operators)
    by_target = {}
    for inst in c.instances:
        by_target.setdefault(inst.target, []).append(inst)
    root = frozenset(c.lits(task.goal))
    if not _consistent(root, pairs):
        return float("inf")
    tie = itertools.count()
    heap = [(0, next(tie), root)]
    best = {root: 0}
    while heap:
        g, _t, goal = heapq.heappop(heap)
        if g > best[goal]:
            continue
        if _holds(s, goal):
            return g
        if reads_goal:
            named = {(c.atoms[i], v) for i, v in goal}
            by_target = {}
            for inst in hpn_instances(c, named):
                by_target.setdefault(inst.target, []).append(inst)
        for lit in sorted(goal, key=repr):  # not a set's order, which varies by process
            for inst in by_target.get(lit, ()):
                pre = _preimage(goal, lit, inst)
                if pre is None or not _consistent(pre, pairs):
                    continue
                ng = g + inst.cost
                if ng < best.get(pre, float("inf")):
                    if len(best) >= limit:
                        return None
                    best[pre] = ng
                    heapq.heappush(heap, (ng, next(tie), pre))
    return float("inf")


# ---------------------------------------------------------------- replay


def replay(task, steps, state=None):
    """Runs executed steps, [(operator name, {variable: value})], from
    `state` (a dict; default init). Returns (ok, final state as a dict, why)."""
    c = compiled(task)
    s = c.state(task.init if state is None else state)
    by_name = {op.name: op for op in task.operators}
    for n, (name, env) in enumerate(steps, 1):
        op = by_name.get(name)
        if op is None:
            return False, c.as_dict(s), f"step {n}: no operator {name}"
        vars_ = op.params if task.kind == "pddl" else op.vars
        for v in vars_:
            if env.get(v.name) not in task.objects_of(v.type):
                return False, c.as_dict(s), f"step {n}: {v.name} = {env.get(v.name)} is not a {v.type}"
        match = [i for i in c.instances if i.op is op and all(i.env[v.name] == env[v.name] for v in vars_)]
        if not match:
            return False, c.as_dict(s), f"step {n}: {name} has no such instance (an equality or exists fails)"
        inst = match[0]
        if not _holds(s, inst.pres):
            return False, c.as_dict(s), f"step {n}: a precondition of {name} fails"
        s = _apply(s, inst)
    if not _holds(s, c.lits(task.goal)):
        return False, c.as_dict(s), "the goal does not hold at the end"
    return True, c.as_dict(s), ""


def plan_cost(task, steps):
    by_name = {op.name: op for op in task.operators}
    return sum(by_name[n].cost for n, _e in steps)
