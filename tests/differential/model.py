"""Random planning tasks for the differential harness: a small model of a
domain and a problem, written out as .hpn or as STRIPS PDDL text.

The model is this harness's own (oracle.py reads it, never hpn's output), so
the oracle shares no code with the planner. What it generates:

* .hpn: entity types (some with a parent), bool and entity-valued (`T?`)
  fluents, operators written per target fluent with `exists` (over
  `objects(T)`, sometimes minus a bound variable), a `define` feeding an
  `exists`, preconditions at levels 0-2, side effects (some on fluents no
  operator targets: side-effect-only literals), sometimes an operator that
  reads `goal`, costs, and conflicts that are invariants of the task.
* PDDL: typed STRIPS actions of up to six parameters with repeated types,
  equalities and inequalities, negative preconditions, domain constants, a
  type hierarchy, add and delete effects that may name one atom (as the
  hiking domain's drive does), and integer action costs.
"""
import random

# ---------------------------------------------------------------- the model


class Var:
    """A variable of an operator: a parameter, an `exists` or a `define`."""

    def __init__(self, name, type_, kind, source=None, minus=None):
        self.name, self.type, self.kind = name, type_, kind
        self.source = source  # "objects" | "define" (exists), or the define's variable
        self.minus = minus    # the name of a bound variable removed from the candidates


class Lit:
    """F(args) = value; args and value are variable names, object names,
    True, False or None (nothing). `forall` names a wildcard variable."""

    def __init__(self, fluent, args, value, level=0, forall=None):
        self.fluent, self.args, self.value, self.level, self.forall = fluent, list(args), value, level, forall


class Operator:
    def __init__(self, name):
        self.name = name
        self.params, self.vars = [], []  # vars: params first, then the clause variables in order
        self.target = None
        self.clauses = []   # ("exists", Var) | ("define", Var, expr) | ("pre", Lit) | ("effect", Lit)
        self.cost = 1
        self.reads_goal = None  # (fluent, type): define Done = {X for fluent(X) = true in goal}
        # PDDL only
        self.eqs = []  # (a, b, equal?) over parameter names


class Task:
    def __init__(self, kind):
        self.kind = kind  # "hpn" | "pddl"
        self.types = {}   # name -> parent (or None)
        self.objects = {}  # name -> type (declaration order kept)
        self.constants = []  # PDDL: objects declared in the domain
        self.fluents = {}  # name -> (param types, value type): "bool" or an entity type (T?)
        self.operators = []
        self.conflicts = []  # pairs of Lit patterns over capital variable names
        self.init = {}  # atom (fluent, args tuple) -> value
        self.goal = []  # (atom, value)
        self.costs = False

    # Types and objects ------------------------------------------------
    def subtypes(self, t):
        out = {t}
        changed = True
        while changed:
            changed = False
            for s, p in self.types.items():
                if p in out and s not in out:
                    out.add(s)
                    changed = True
        return out

    def objects_of(self, t):
        sub = self.subtypes(t)
        return [o for o, ot in self.objects.items() if ot in sub]

    def values_of(self, vtype):
        return [False, True] if vtype == "bool" else [None] + self.objects_of(vtype)

    def atoms(self):
        """Every ground atom, in a fixed order."""
        out = []
        for f, (params, _v) in self.fluents.items():
            combos = [()]
            for t in params:
                combos = [c + (o,) for c in combos for o in self.objects_of(t)]
            out += [(f, c) for c in combos]
        return out


# ---------------------------------------------------------------- generation


def _types(rng, task, n):
    names = ["Ta", "Tb", "Tc", "Td"][:n]
    for i, t in enumerate(names):
        parent = names[rng.randrange(i)] if i > 0 and rng.random() < 0.3 else None
        task.types[t] = parent
    k = 0
    for t in names:
        for _ in range(rng.randint(1, 3)):
            task.objects[f"o{k}"] = t
            k += 1
    # Every type needs an object of its own or of a subtype: all do here.


def _fluents(rng, task, n, allow_entity):
    types = list(task.types)
    for i in range(n):
        arity = rng.choice([0, 1, 1, 1, 2, 2])
        params = [rng.choice(types) for _ in range(arity)]
        vtype = rng.choice(types) if allow_entity and rng.random() < 0.25 else "bool"
        task.fluents[f"F{i}"] = (params, vtype)


def _pick_term(rng, task, vars_, t, constants_ok=True):
    """A variable of a type that fits a position of type t, or an object."""
    fit = [v for v in vars_ if v.type in task.subtypes(t)]
    if fit and (not constants_ok or rng.random() < 0.85):
        return rng.choice(fit).name
    objs = task.objects_of(t)
    if task.kind == "pddl":
        objs = [o for o in objs if o in task.constants]  # an action names constants only
    if objs:
        return rng.choice(objs)
    return rng.choice(fit).name if fit else None


def _random_value(rng, task, vars_, vtype):
    if vtype == "bool":
        return rng.random() < 0.7
    if rng.random() < 0.3:
        return None
    return _pick_term(rng, task, vars_, vtype)


def _literal(rng, task, vars_, fluent=None, level=0, constants_ok=True):
    f = fluent or rng.choice(list(task.fluents))
    params, vtype = task.fluents[f]
    args = [_pick_term(rng, task, vars_, t, constants_ok) for t in params]
    if any(a is None for a in args):
        return None
    value = _random_value(rng, task, vars_, vtype)
    if vtype != "bool" and value is None and rng.random() < 0.5:
        value = _pick_term(rng, task, vars_, vtype)
    return Lit(f, args, value, level)


def _hpn_operator(rng, task, k, targetable):
    op = Operator(f"Op{k}")
    f = rng.choice(targetable)
    params, vtype = task.fluents[f]
    names = iter("ABCDEFGH")
    for t in params:
        # A parameter may be of a subtype of the position's type.
        sub = [s for s in sorted(task.subtypes(t)) if task.objects_of(s)]
        v = Var(next(names), rng.choice(sub), "param")
        op.params.append(v)
    if vtype == "bool":
        value = rng.random() < 0.75
    elif rng.random() < 0.35:
        value = None
    else:
        v = Var(next(names), vtype, "param")
        op.params.append(v)
        value = v.name
    op.target = Lit(f, [p.name for p in op.params[: len(params)]], value)
    op.vars = list(op.params)
    # Clause variables.
    for _ in range(rng.choice([0, 0, 1, 1, 2])):
        t = rng.choice(list(task.types))
        name = next(names)
        same = [v for v in op.vars if v.type == t]
        if same and rng.random() < 0.3:
            # define S = objects(T) - {X}, then exists V in S
            dname = "S" + name
            minus = rng.choice(same).name
            op.clauses.append(("define", Var(dname, "set", "define"), (t, minus)))
            v = Var(name, t, "exists", source=dname, minus=minus)
        else:
            minus = rng.choice(same).name if same and rng.random() < 0.4 else None
            v = Var(name, t, "exists", source="objects", minus=minus)
        op.clauses.append(("exists", v))
        op.vars.append(v)
    if rng.random() < 0.12:
        # An operator that reads the goal: its candidates exclude what the
        # goal already asks of some unary bool fluent.
        unary = [g for g, (ps, vt) in task.fluents.items() if len(ps) == 1 and vt == "bool"]
        if unary:
            g = rng.choice(unary)
            t = task.fluents[g][0][0]
            name = next(names)
            op.reads_goal = (g, t)
            v = Var(name, t, "exists", source="goal")
            op.clauses.append(("exists", v))
            op.vars.append(v)
    for _ in range(rng.choice([0, 1, 1, 2, 2, 3])):
        lit = _literal(rng, task, op.vars, level=rng.choice([0, 0, 0, 1, 1, 2]))
        if lit:
            op.clauses.append(("pre", lit))
    for _ in range(rng.choice([0, 0, 1, 1, 2])):
        lit = _literal(rng, task, op.vars)
        if lit is None:
            continue
        params_, _vt = task.fluents[lit.fluent]
        if params_ and rng.random() < 0.15:
            # effect forall X: T. F(..., X, ...) = v
            i = rng.randrange(len(params_))
            lit.args[i] = "Q"
            lit.forall = ("Q", params_[i])
        op.clauses.append(("effect", lit))
    op.cost = rng.choice([1, 1, 1, 2, 3])
    return op


def _reachable_states(task, limit=800):
    from oracle import forward_states  # the oracle's own successor function

    return forward_states(task, limit)


def _invariant_conflicts(rng, task):
    """Conflicts between two literals of one variable that no state reachable
    from init has: true invariants, so no pruning on them loses a plan."""
    states = _reachable_states(task)
    if states is None:
        return
    cands = []
    for f, (ps, vf) in task.fluents.items():
        for g, (qs, vg) in task.fluents.items():
            if f >= g or len(ps) != 1 or len(qs) != 1 or vf != "bool" or vg != "bool":
                continue
            if ps[0] != qs[0]:
                continue
            for a in (True, False):
                for b in (True, False):
                    cands.append((f, g, ps[0], a, b))
    rng.shuffle(cands)
    for f, g, t, a, b in cands[:6]:
        ok = all(
            not (s.get((f, (o,)), False) == a and s.get((g, (o,)), False) == b)
            for s in states
            for o in task.objects_of(t)
        )
        # A goal that matches it is an error of the problem (E0502), not
        # a task without a plan: such conflicts are left out.
        in_goal = any(
            ((f, (o,)), a) in task.goal and ((g, (o,)), b) in task.goal for o in task.objects_of(t))
        if ok and not in_goal:
            task.conflicts.append((Lit(f, ["X"], a), Lit(g, ["X"], b)))
        if len(task.conflicts) >= 2:
            break


def _init_and_goal(rng, task, random_walk):
    for atom in task.atoms():
        f, _args = atom
        vtype = task.fluents[f][1]
        if vtype == "bool":
            if rng.random() < 0.35:
                task.init[atom] = True
        else:
            task.init[atom] = rng.choice(task.values_of(vtype))
    atoms = task.atoms()
    if not atoms:
        return
    state = dict(task.init)
    if random_walk:
        from oracle import random_walk as walk

        state = walk(task, rng, rng.randint(1, 6)) or state
    n = rng.randint(1, 3)
    chosen = rng.sample(atoms, min(n, len(atoms)))
    for atom in chosen:
        f, _ = atom
        vtype = task.fluents[f][1]
        if random_walk:
            v = state.get(atom, False if vtype == "bool" else None)
        else:
            v = rng.choice(task.values_of(vtype))
        task.goal.append((atom, v))


def generate_hpn(seed):
    rng = random.Random(seed)
    task = Task("hpn")
    _types(rng, task, rng.randint(1, 3))
    _fluents(rng, task, rng.randint(2, 5), allow_entity=True)
    names = list(task.fluents)
    # Some fluents are never a target: only side effects set them.
    targetable = [f for f in names if rng.random() < 0.8] or names[:1]
    for k in range(rng.randint(2, 6)):
        task.operators.append(_hpn_operator(rng, task, k, targetable))
    _init_and_goal(rng, task, random_walk=rng.random() < 0.6)
    if rng.random() < 0.5:
        _invariant_conflicts(rng, task)
    return task


def _pddl_action(rng, task, k):
    op = Operator(f"act{k}")
    types = list(task.types)
    n = rng.choice([1, 2, 2, 3, 3, 4, 5, 6])
    base = rng.choice(types)
    for i in range(n):
        # Repeated types are common: many parameters of one type.
        t = base if rng.random() < 0.5 else rng.choice(types)
        op.params.append(Var(f"?x{i}", t, "param"))
    op.vars = list(op.params)
    for _ in range(rng.randint(0, 4)):
        lit = _literal(rng, task, op.vars)
        if lit:
            lit.value = rng.random() < 0.8
            op.clauses.append(("pre", lit))
    for _ in range(rng.choice([0, 0, 1, 2])):
        a, b = rng.sample(op.params, 2) if len(op.params) >= 2 else (op.params[0], op.params[0])
        if a is not b:
            op.eqs.append((a.name, b.name, rng.random() < 0.25))
    effects = []
    for _ in range(rng.randint(1, 4)):
        lit = _literal(rng, task, op.vars)
        if lit:
            lit.value = rng.random() < 0.55
            effects.append(lit)
    if effects and rng.random() < 0.3:
        # An add and a delete of one predicate that may name one atom.
        e = effects[0]
        params_, _ = task.fluents[e.fluent]
        other = Lit(e.fluent, [_pick_term(rng, task, op.vars, t) for t in params_], not e.value)
        if all(a is not None for a in other.args):
            effects.append(other)
    for e in effects:
        op.clauses.append(("effect", e))
    op.cost = rng.choice([1, 1, 2, 3]) if task.costs else 1
    return op


def generate_pddl(seed):
    rng = random.Random(seed)
    task = Task("pddl")
    _types(rng, task, rng.randint(1, 3))
    if rng.random() < 0.3:
        # Constants: the first object of some type lives in the domain.
        task.constants = [rng.choice(list(task.objects))]
    _fluents(rng, task, rng.randint(2, 5), allow_entity=False)
    task.costs = rng.random() < 0.3
    for k in range(rng.randint(2, 5)):
        task.operators.append(_pddl_action(rng, task, k))
    _init_and_goal(rng, task, random_walk=rng.random() < 0.6)
    task.goal = [(a, v) for a, v in task.goal if v] or task.goal[:1]
    return task


# ---------------------------------------------------------------- writing


def _term(x):
    if x is True:
        return "true"
    if x is False:
        return "false"
    if x is None:
        return "nothing"
    return x


def _hpn_lit(l):
    return f"{l.fluent}({', '.join(_term(a) for a in l.args)}) = {_term(l.value)}"


def write_hpn(task):
    d = ["domain gen", ""]
    for t, p in task.types.items():
        d.append(f"type {t}" + (f" < {p}" if p else ""))
    for f, (ps, vt) in task.fluents.items():
        args = ", ".join(f"p{i}: {t}" for i, t in enumerate(ps))
        d.append(f"fluent {f}({args}): {'bool' if vt == 'bool' else vt + '?'}")
    for a, b in task.conflicts:
        d.append(f"conflict {_hpn_lit(a)}, {_hpn_lit(b)}")
    for op in task.operators:
        params = ", ".join(f"{p.name}: {p.type}" for p in op.params)
        head = f"operator {op.name}({params})" if op.params else f"operator {op.name}"
        d += ["", head, f"  achieves {_hpn_lit(op.target)}", "{"]
        for c in op.clauses:
            if c[0] == "define":
                t, minus = c[2]
                d.append(f"  define {c[1].name} = objects({t}) - {{{minus}}}")
            elif c[0] == "exists":
                v = c[1]
                if v.source == "goal":
                    g, t = op.reads_goal
                    d.append(f"  define Done{v.name} = {{ Y for {g}(Y) = true in goal }}")
                    d.append(f"  exists {v.name} in objects({t}) - Done{v.name}")
                elif v.source == "objects":
                    minus = f" - {{{v.minus}}}" if v.minus else ""
                    d.append(f"  exists {v.name} in objects({v.type}){minus}")
                else:
                    d.append(f"  exists {v.name} in {v.source}")
            elif c[0] == "pre":
                d.append(f"  pre {c[1].level}: {_hpn_lit(c[1])}")
            elif c[0] == "effect":
                l = c[1]
                q = f"forall {l.forall[0]}: {l.forall[1]}. " if l.forall else ""
                d.append(f"  effect {q}{_hpn_lit(l)}")
        d.append(f"  prim {op.name.lower()}({', '.join(v.name for v in op.vars)})")
        d.append(f"  cost {op.cost}")
        d.append("}")
    p = ["problem gen_problem for gen", ""]
    by_type = {}
    for o, t in task.objects.items():
        by_type.setdefault(t, []).append(o)
    for t, os_ in by_type.items():
        p.append(f"object {', '.join(os_)}: {t}")
    init = [(a, v) for a, v in task.init.items() if v is not False]
    if init:
        p.append("init " + ", ".join(f"{a[0]}({', '.join(a[1])}) = {_term(v)}" for a, v in init))
    p.append("goal " + " and ".join(f"{a[0]}({', '.join(a[1])}) = {_term(v)}" for a, v in task.goal))
    return "\n".join(d) + "\n", "\n".join(p) + "\n"


def _pddl_atom(f, args):
    return f"({f.lower()}{''.join(' ' + a for a in args)})"


def write_pddl(task):
    req = ":strips :typing :negative-preconditions :equality" + (" :action-costs" if task.costs else "")
    d = ["(define (domain gen)", f"  (:requirements {req})"]
    tl = " ".join(f"{t.lower()} - {(p or 'object').lower()}" for t, p in task.types.items())
    d.append(f"  (:types {tl})")
    if task.constants:
        d.append("  (:constants " + " ".join(f"{o} - {task.objects[o].lower()}" for o in task.constants) + ")")
    preds = []
    for f, (ps, _vt) in task.fluents.items():
        preds.append(f"({f.lower()}" + "".join(f" ?p{i} - {t.lower()}" for i, t in enumerate(ps)) + ")")
    d.append("  (:predicates " + " ".join(preds) + ")")
    if task.costs:
        d.append("  (:functions (total-cost) - number)")
    for op in task.operators:
        d.append(f"  (:action {op.name}")
        d.append("   :parameters (" + " ".join(f"{p.name} - {p.type.lower()}" for p in op.params) + ")")
        pre = []
        for c in op.clauses:
            if c[0] == "pre":
                a = _pddl_atom(c[1].fluent, c[1].args)
                pre.append(a if c[1].value else f"(not {a})")
        for a, b, eq in op.eqs:
            pre.append(f"(= {a} {b})" if eq else f"(not (= {a} {b}))")
        d.append("   :precondition (and " + " ".join(pre) + ")")
        eff = []
        for c in op.clauses:
            if c[0] == "effect":
                a = _pddl_atom(c[1].fluent, c[1].args)
                eff.append(a if c[1].value else f"(not {a})")
        if task.costs:
            eff.append(f"(increase (total-cost) {op.cost})")
        d.append("   :effect (and " + " ".join(eff) + "))")
    d.append(")")
    p = ["(define (problem gen-problem) (:domain gen)"]
    objs = [o for o in task.objects if o not in task.constants]
    if objs:
        p.append("  (:objects " + " ".join(f"{o} - {task.objects[o].lower()}" for o in objs) + ")")
    init = [_pddl_atom(a[0], a[1]) for a, v in task.init.items() if v is True]
    if task.costs:
        init.append("(= (total-cost) 0)")
    p.append("  (:init " + " ".join(init) + ")")
    goal = [(_pddl_atom(a[0], a[1]) if v else f"(not {_pddl_atom(a[0], a[1])})") for a, v in task.goal]
    p.append("  (:goal (and " + " ".join(goal) + "))")
    if task.costs:
        p.append("  (:metric minimize (total-cost))")
    p.append(")")
    return "\n".join(d) + "\n", "\n".join(p) + "\n"
