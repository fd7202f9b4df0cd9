// Building the run-time task from a module, and the queries on it.
#include "planner/task.h"

#include "ir/deadline.h"
#include "planner/eval.h"

namespace hpn::planner {

// The constructor's steps, in order; those over the problem's lists return
// false when the deadline passed (the task is then incomplete).
struct Task::Builder {
  Task& t;
  const ir::Module& m;
  ir::Deadline& limit;

  bool objects() {
    for (size_t i = 0; i < m.problem.objects.size(); ++i) {
      if (limit.passed()) return false;
      Value v = Value::of(VKind::kEntity);
      v.i = static_cast<int64_t>(i);
      t.p_.object_values.push_back(t.values.intern(v));
      t.p_.object_names.push_back(m.name(m.problem.objects[i].name));
    }
    return true;
  }

  // Each entity's type and the subtype relation (for has_type), and the regions.
  void types() {
    t.types_.entity.assign(t.values.size(), ir::TypeId());
    for (size_t i = 0; i < t.object_values.size(); ++i)
      t.types_.entity[t.object_values[i]] = m.problem.objects[i].type;
    size_t nt = m.entity_types.size();
    t.types_.subtype.assign(nt * nt, false);
    for (size_t a = 0; a < nt; ++a) {
      for (size_t b = 0; b < nt; ++b) {
        t.types_.subtype[a * nt + b] = t.hierarchy().is_subtype(ir::TypeId(static_cast<uint32_t>(a)),
                                                                ir::TypeId(static_cast<uint32_t>(b)));
      }
    }
    for (size_t i = 0; i < m.problem.world.regions.size(); ++i) {
      t.p_.region_values.push_back(
          t.values.named_region(static_cast<uint32_t>(i), m.name(m.problem.world.regions[i].name)));
    }
  }

  // Which fluents no operator writes, and every operator's writes by fluent.
  void writers() {
    t.writes_.fluent_static.assign(m.fluents.size(), true);
    t.writes_.writers.resize(m.fluents.size());
    for (size_t f = 0; f < m.fluents.size(); ++f)
      t.writes_.fluent_static[f] = !m.fluents[f].computed && !m.fluents[f].derived;
    for (const auto& o : m.operators) {
      t.writes_.fluent_static[o.target.fluent.index()] = false;
      t.writes_.writers[o.target.fluent.index()].emplace_back(&o, &o.target);
      for (const auto& c : o.clauses) {
        if (c.kind == ir::ClauseKind::kEffect || c.kind == ir::ClauseKind::kEffectForall) {
          t.writes_.fluent_static[c.lit.fluent.index()] = false;
          t.writes_.writers[c.lit.fluent.index()].emplace_back(&o, &c.lit);
        }
      }
    }
  }

  bool ground(const ir::Literal& l, Lit* out) {
    std::vector<ValueId> args;
    for (const auto& a : l.args) {
      ValueId v = constant_value(t, a);
      if (v == kNoValue) return false;
      args.push_back(v);
    }
    ValueId v = constant_value(t, l.value);
    if (v == kNoValue) return false;
    *out = Lit{t.atoms.intern(l.fluent, std::move(args)), v};
    return true;
  }

  bool init() {
    for (const auto& l : m.problem.init) {
      if (limit.passed()) return false;
      Lit lit;
      if (ground(l, &lit))
        t.state.store.set(lit.atom, lit.value);
      else
        t.p_.init_errors.push_back({l.loc, "cannot evaluate this init literal"});
    }
    return true;
  }

  void goal() {
    for (const auto& l : m.problem.goal) {
      Lit lit;
      if (ground(l, &lit))
        t.p_.goal.push_back(lit);
      else
        t.p_.init_errors.push_back({l.loc, "cannot evaluate this goal literal"});
    }
  }

  bool rules() {
    for (const auto& a : m.problem.axioms) {
      if (limit.passed()) return false;
      GroundAxiom g;
      Lit head;
      bool ok = ground(a.head, &head);
      for (const auto& b : a.body) {
        Lit l;
        ok = ok && ground(b, &l);
        g.body.push_back(l);
      }
      if (!ok) {
        t.p_.init_errors.push_back({a.head.loc, "cannot evaluate this derived rule"});
        continue;
      }
      g.head = head.atom;
      g.stratum = a.stratum;
      t.p_.axioms.add(std::move(g));
    }
    return true;
  }
};

Task::Task(const ir::Module& m, std::chrono::steady_clock::time_point deadline)
    : p_(m.hierarchy()), module(m) {
  ir::Deadline limit(deadline);
  Builder b{*this, m, limit};
  if (!b.objects()) {
    p_.incomplete = true;
    return;
  }
  b.types();
  b.writers();
  if (!b.init()) {
    p_.incomplete = true;
    return;
  }
  b.goal();
  if (!b.rules() || limit.passed_now()) {
    p_.incomplete = true;
    return;
  }
  if (!p_.axioms.empty()) p_.axioms.derive(state.store);
}

bool Task::is_bool(ir::FluentId f) const {
  return module.types.kind(module.fluent(f).value) == ir::TypeKind::kBool;
}

bool Task::is_computed(AtomId atom) const { return module.fluent(atoms.get(atom).fluent).computed; }

ValueId Task::current(AtomId atom, World& world) {
  const Atom& a = atoms.get(atom);
  const ir::Fluent& f = module.fluent(a.fluent);
  if (!f.computed) return stored_value(state.store, atom);
  if (atom >= memo_.tests.size()) memo_.tests.resize(atom + 1, {0, kNoValue});
  auto& slot = memo_.tests[atom];
  uint64_t key = world.version() + 1;
  if (slot.first != key) {
    // The atom's args are copied: the world may intern atoms while testing.
    std::vector<ValueId> args = a.args;
    ++memo_.world_calls;
    ValueId v = world.test(f.test, args);
    memo_.tests[atom] = {key, v};
    return v;
  }
  return slot.second;
}

bool Task::holds(Lit lit, World& world) {
  ValueId v = current(lit.atom, world);
  return v != kNoValue && values.equal(v, lit.value);
}

bool Task::holds_all(const Goal& g, World& world) {
  for (size_t i = 0; i < g.size(); ++i) {
    if (!holds(g.at(i), world)) return false;
  }
  return true;
}

ValueId Task::stored_value(const Store& s, AtomId atom) const {
  ValueId v = s.get(atom);
  return v == kNoValue && is_bool(atoms.fluent(atom)) ? kFalse : v;
}

bool Task::is_static(AtomId atom) {
  ir::FluentId f = atoms.fluent(atom);
  if (writes_.fluent_static[f.index()]) return true;
  if (module.fluent(f).computed || module.fluent(f).derived) return false;
  if (atom >= writes_.atom_static.size()) writes_.atom_static.resize(atoms.size(), -1);
  int8_t& memo = writes_.atom_static[atom];
  if (memo >= 0) return memo == 1;
  std::vector<ValueId> args = atoms.get(atom).args;  // a copy: interning below may move the table
  bool any = false;
  std::vector<ValueId> env;
  for (const auto& [op, lit] : writes_.writers[f.index()]) {
    bool may = true;
    env.assign(op->slots.size(), kNoValue);
    for (size_t i = 0; i < lit->args.size() && may; ++i) {
      const ir::Expr& e = lit->args[i];
      if (e.kind == ir::ExprKind::kVar) {
        may = has_type(args[i], op->slots[e.ref].type) && (env[e.ref] == kNoValue || env[e.ref] == args[i]);
        env[e.ref] = args[i];
      } else if (e.kind == ir::ExprKind::kObject) {
        may = args[i] == object_values[e.ref];
      }  // any other expression may evaluate to anything
    }
    // Preconditions on fluents no operator touches, over the slots bound so
    // far (a type predicate such as truck(?x), say), hold now or never.
    for (size_t ci = 0; ci < op->clauses.size() && may; ++ci) {
      const ir::Clause& c = op->clauses[ci];
      if (c.kind != ir::ClauseKind::kPre || !writes_.fluent_static[c.lit.fluent.index()]) continue;
      std::vector<ValueId> pargs;
      for (const auto& e : c.lit.args) {
        ValueId v = e.kind == ir::ExprKind::kVar ? env[e.ref] : constant_value(*this, e);
        if (v == kNoValue) break;
        pargs.push_back(v);
      }
      ValueId want = constant_value(*this, c.lit.value);
      if (pargs.size() != c.lit.args.size() || want == kNoValue) continue;
      ValueId now = stored_value(state.store, atoms.intern(c.lit.fluent, std::move(pargs)));
      may = now != kNoValue && values.equal(now, want);
    }
    if (may) {
      any = true;
      break;
    }
  }
  memo = any ? 0 : 1;
  return !any;
}

bool Task::has_type(ValueId v, ir::TypeRef t) const {
  const ir::TypeNode& n = module.types.node(t);
  VKind k = values.kind(v);
  switch (n.kind) {
    case ir::TypeKind::kUnknown: return true;
    case ir::TypeKind::kOptional: return k == VKind::kNone || has_type(v, n.elem);
    case ir::TypeKind::kBool: return k == VKind::kBool;
    case ir::TypeKind::kInt: return k == VKind::kInt;
    case ir::TypeKind::kReal: return k == VKind::kInt || k == VKind::kReal;
    case ir::TypeKind::kString: return k == VKind::kString;
    case ir::TypeKind::kRegion: return k == VKind::kRegion;
    case ir::TypeKind::kPose: return k == VKind::kPose;
    case ir::TypeKind::kPath: return k == VKind::kPath;
    case ir::TypeKind::kState: return k == VKind::kState;
    case ir::TypeKind::kGoal: return k == VKind::kGoal;
    case ir::TypeKind::kNothing: return k == VKind::kNone;
    case ir::TypeKind::kAnyEntity: return k == VKind::kEntity;
    case ir::TypeKind::kEntity:
      return k == VKind::kEntity && v < types_.entity.size() && types_.entity[v].valid() &&
             n.entity.valid() &&
             types_.subtype[types_.entity[v].index() * module.entity_types.size() + n.entity.index()];
    case ir::TypeKind::kSet:
    case ir::TypeKind::kSeq:
      if (k != VKind::kSet && k != VKind::kSeq) return false;
      for (ValueId e : values.get(v).elems) {
        if (!has_type(e, n.elem)) return false;
      }
      return true;
  }
  return false;
}

ValueId Task::objects_of(ir::TypeId type) {
  if (memo_.objects.empty()) memo_.objects.assign(module.entity_types.size(), kNoValue);
  ValueId& v = memo_.objects[type.index()];
  if (v != kNoValue) return v;
  std::vector<ValueId> elems;
  const auto& objs = module.problem.objects;
  for (size_t i = 0; i < objs.size(); ++i) {
    if (hierarchy().is_subtype(objs[i].type, type)) elems.push_back(object_values[i]);
  }
  v = values.set(std::move(elems));
  return v;
}

size_t Task::CallKeyHash::operator()(const CallKey& k) const {
  uint64_t h = k.builtin * 0x9E3779B97F4A7C15ull ^ k.version;
  for (ValueId v : k.args) h ^= v + 0x9E3779B97F4A7C15ull + (h << 6) + (h >> 2);
  return static_cast<size_t>(h);
}

CallResult Task::call(ir::BuiltinId b, const std::vector<ValueId>& args, World& world) {
  CallKey key{b.value, world.version(), args};
  auto it = memo_.calls.find(key);
  if (it != memo_.calls.end()) return it->second;
  ++memo_.world_calls;
  CallResult r = world.call(b, args);
  memo_.calls.emplace(std::move(key), r);
  return r;
}

std::string Task::print_atom(AtomId a) const {
  const Atom& at = atoms.get(a);
  std::string s = module.name(module.fluent(at.fluent).name) + "(";
  for (size_t i = 0; i < at.args.size(); ++i) s += (i ? ", " : "") + print(at.args[i]);
  return s + ")";
}

std::string Task::print_lit(Lit l) const { return print_atom(l.atom) + " = " + print(l.value); }

}  // namespace hpn::planner
