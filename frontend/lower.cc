// Lowering of declarations, operators and problems: the visible pipeline of
// passes that turns an AST into an ir::Module.
#include "frontend/lower.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "frontend/lower_internal.h"
#include "ir/dump.h"
#include "ir/stdlib_signatures.h"

namespace hpn::frontend {

using ir::ExprKind;
using ir::TypeKind;

Lowerer::Lowerer(const LowerInput& in, DiagEngine& diags, ir::Module& m)
    : in_(in), diags_(diags), m_(m), deadline_(in.deadline), sm_(in.sources) {
  t_unknown_ = m_.types.unknown();
  t_bool_ = m_.types.get(TypeKind::kBool);
  t_int_ = m_.types.get(TypeKind::kInt);
  t_real_ = m_.types.get(TypeKind::kReal);
  t_string_ = m_.types.get(TypeKind::kString);
  t_region_ = m_.types.get(TypeKind::kRegion);
  t_pose_ = m_.types.get(TypeKind::kPose);
  t_path_ = m_.types.get(TypeKind::kPath);
  t_state_ = m_.types.get(TypeKind::kState);
  t_goal_ = m_.types.get(TypeKind::kGoal);
  t_nothing_ = m_.types.get(TypeKind::kNothing);
}

void Lowerer::declare(const std::string& name, GlobalName g) {
  auto [it, inserted] = globals_.emplace(name, g);
  if (inserted) return;
  static const char* kinds[] = {"a type", "a fluent", "a built-in", "an object", "a region"};
  std::string line = it->second.loc.valid ? std::to_string(line_of(it->second.loc)) : "0";
  if (it->second.kind == GlobalName::kBuiltin && !it->second.loc.valid) {
    diags_.report(DiagKind::Duplicate, g.loc, {name, "a built-in of the stdlib"});
  } else {
    diags_.report(DiagKind::Duplicate, g.loc,
                  {name, std::string(kinds[it->second.kind]) + " at line " + line});
  }
}

bool Lowerer::run() {
  has_problem_ = in_.problem != nullptr;
  m_.builtins = stdlib::builtin_signatures();
  for (size_t i = 0; i < m_.builtins.size(); ++i) {
    const auto& b = m_.builtins[i];
    if (in_.builtins)
      globals_.emplace(b.name, GlobalName{GlobalName::kBuiltin, static_cast<uint32_t>(i), {}});
    std::vector<ir::TypeRef> ps;
    for (const auto& p : b.params) ps.push_back(parse_sig_type(p.type));
    builtin_params_.push_back(ps);
    builtin_results_.push_back(parse_sig_type(b.result));
  }
  if (in_.main_domain) {
    m_.domain_name = m_.symbols.intern(in_.main_domain->name);
    m_.domain_loc = in_.main_domain->name_loc;
  }
  int before = diags_.error_count();
  collect_types();
  th_ = m_.hierarchy();
  collect_builtins();
  collect_fluents();
  collect_problem_names();
  if (out_of_time_) return false;
  lower_conflicts();
  lower_operators();
  if (has_problem_ && !out_of_time_) lower_problem();
  // The pass that needs the world.
  if (has_problem_ && in_.problem->has_world) bind_primitives(/*declared_only=*/false);
  if (has_problem_ && !in_.problem->has_world) {
    // A world block that failed to parse is not missing: the parse error says why.
    if (before == 0) check_world_uses();
    bind_primitives(/*declared_only=*/true);
  }
  return diags_.error_count() == before;
}

// A symbolic problem has nothing to run built-ins or computed fluents on.
// A declared built-in (or a computed fluent over a declared test) runs
// outside hpn's worlds, so it needs none.
// One error, at the problem: every use in the domain and the preludes it
// imports would bury the one fix (a world block) under dozens of them.
void Lowerer::check_world_uses() {
  std::vector<std::string> named;
  size_t missing = 0;
  for (const auto& u : world_uses_) {
    if (u.declared) continue;
    if (++missing <= 3) named.push_back(std::string(u.what) + " '" + u.name + "'");
  }
  if (missing == 0) return;
  std::string what = named[0];
  for (size_t i = 1; i < named.size(); ++i)
    what += (i + 1 == named.size() && missing <= 3 ? " and " : ", ") + named[i];
  if (missing > 3) what += " and " + std::to_string(missing - 3) + " more";
  diags_.report(DiagKind::NeedsWorld, in_.problem->name_loc, {in_.problem->name, what});
}

// The pass that needs the world: only a problem with a world executes
// primitives, so there each `prim NAME(...)` must name a registered
// primitive and match its signature; elsewhere the name labels the step.
// In a symbolic problem only declared primitives are bound (their
// implementation runs the step); other names stay labels.
void Lowerer::bind_primitives(bool declared_only) {
  for (auto& op : m_.operators) {
    for (auto& c : op.clauses) {
      if (c.kind != ir::ClauseKind::kPrim || !c.prim.valid()) continue;
      const std::string& name = m_.name(c.prim);
      if (declared_only && !is_declared_builtin(name)) continue;
      const GlobalName* g = global(name);
      if (!g || g->kind != GlobalName::kBuiltin) {
        std::vector<std::string> prims;
        for (const auto& b : m_.builtins) {
          if (b.kind == ir::BuiltinKind::kPrimitive) prims.push_back(b.name);
        }
        diags_.report(DiagKind::UnregisteredPrim, c.prim_loc, {name, did_you_mean(name, prims)});
        continue;
      }
      const auto& sig = m_.builtins[g->index];
      if (sig.kind != ir::BuiltinKind::kPrimitive) continue;  // reported when lowered
      c.prim_builtin = ir::BuiltinId(g->index);
      const auto& ps = builtin_params_[g->index];
      if (ps.size() != c.args.size()) {
        diags_.report(DiagKind::Arity, c.loc,
                      {"primitive", name, std::to_string(ps.size()), ps.size() == 1 ? "" : "s",
                       std::to_string(c.args.size()), c.args.size() == 1 ? "was" : "were"});
        continue;
      }
      for (size_t i = 0; i < ps.size(); ++i) {
        check_assignable(
            c.args[i].type, ps[i], c.args[i].loc,
            "argument " + std::to_string(i + 1) + " ('" + sig.params[i].name + "') of '" + name + "'");
      }
    }
  }
}

void Lowerer::collect_types() {
  std::vector<const ast::TypeDecl*> decls;
  for (const auto* d : in_.domain_parts) {
    for (const auto& t : d->types) {
      GlobalName g{GlobalName::kType, static_cast<uint32_t>(m_.entity_types.size()), t.loc};
      if (globals_.count(t.name)) {
        declare(t.name, g);
        continue;
      }
      declare(t.name, g);
      m_.entity_types.push_back(ir::EntityType{m_.symbols.intern(t.name), {}, t.loc});
      type_in_error_.push_back(false);
      decls.push_back(&t);
    }
  }
  for (size_t i = 0; i < decls.size(); ++i) {
    const auto* t = decls[i];
    if (t->parent.empty()) continue;
    const GlobalName* g = global(t->parent);
    if (!g || g->kind != GlobalName::kType) {
      diags_.report(DiagKind::UnknownType, t->parent_loc,
                    {t->parent, did_you_mean(t->parent, names_of(GlobalName::kType))});
      type_in_error_[i] = true;
      continue;
    }
    m_.entity_types[i].parent = ir::TypeId(g->index);
  }
  // Cycles: walk up from each type; more steps than types means a cycle.
  std::vector<ir::TypeId> parents;  // as declared, before cycles are cut
  for (const auto& t : m_.entity_types) parents.push_back(t.parent);
  for (size_t i = 0; i < m_.entity_types.size(); ++i) {
    ir::TypeId t = m_.entity_types[i].parent;
    for (size_t steps = 0; t.valid(); ++steps) {
      if (t.index() == i || steps > m_.entity_types.size()) {
        diags_.report(DiagKind::TypeCycle, m_.entity_types[i].loc, {m_.name(m_.entity_types[i].name)});
        m_.entity_types[i].parent = ir::TypeId();
        type_in_error_[i] = true;
        break;
      }
      t = m_.entity_types[t.index()].parent;
    }
  }
  // A type below one in error is in error too: its place in the hierarchy is unknown.
  for (size_t i = 0; i < m_.entity_types.size(); ++i) {
    ir::TypeId t = parents[i];
    for (size_t steps = 0; t.valid() && !type_in_error_[i] && steps <= parents.size(); ++steps) {
      type_in_error_[i] = type_in_error_[t.index()];
      t = parents[t.index()];
    }
  }
}

void Lowerer::collect_fluents() {
  for (const auto* d : in_.domain_parts) {
    for (const auto& f : d->fluents) {
      GlobalName g{GlobalName::kFluent, static_cast<uint32_t>(m_.fluents.size()), f.loc};
      if (globals_.count(f.name)) {
        declare(f.name, g);
        continue;
      }
      declare(f.name, g);
      ir::Fluent out;
      out.name = m_.symbols.intern(f.name);
      out.loc = f.loc;
      std::set<std::string> seen;
      for (const auto& p : f.params) {
        if (!seen.insert(p.name).second) {
          diags_.report(DiagKind::DuplicateVariable, p.loc, {p.name, "fluent"});
        }
        out.params.push_back(ir::Param{m_.symbols.intern(p.name), lower_type(p.type)});
      }
      out.value = lower_type(f.value);
      out.derived = f.derived;
      if (!f.test.empty()) {
        out.computed = true;
        const GlobalName* t = global(f.test);
        if (!t || t->kind != GlobalName::kBuiltin) {
          std::vector<std::string> tests;
          for (const auto& b : m_.builtins) {
            if (b.kind == ir::BuiltinKind::kTest) tests.push_back(b.name);
          }
          diags_.report(DiagKind::UnknownBuiltin, f.test_loc, {f.test, did_you_mean(f.test, tests)});
        } else if (m_.builtins[t->index].kind != ir::BuiltinKind::kTest) {
          diags_.report(
              DiagKind::WrongBuiltinKind, f.test_loc,
              {f.test, ir::builtin_kind_name(m_.builtins[t->index].kind), "a computed fluent needs a test"});
        } else {
          out.test = ir::BuiltinId(t->index);
          const auto& ps = builtin_params_[t->index];
          bool fits = ps.size() == out.params.size() &&
                      ir::comparable(m_.types, th_, builtin_results_[t->index], out.value);
          for (size_t i = 0; fits && i < ps.size(); ++i) {
            fits = ir::assignable(m_.types, th_, out.params[i].type, ps[i]);
          }
          if (!fits) {
            const auto& sig = m_.builtins[t->index];
            std::string s = "(";
            for (size_t i = 0; i < sig.params.size(); ++i) {
              s += (i ? ", " : "") + sig.params[i].name + ": " + sig.params[i].type;
            }
            s += ") -> " + sig.result;
            diags_.report(DiagKind::TestSignature, f.test_loc, {f.test, s, f.name});
          }
        }
      }
      m_.fluents.push_back(std::move(out));
    }
  }
}

void Lowerer::collect_problem_names() {
  if (!has_problem_) return;
  const ast::Problem& p = *in_.problem;
  for (const auto& d : p.objects) {
    ir::TypeRef t = lower_type(d.type);
    ir::TypeId tid;
    if (m_.types.kind(t) == TypeKind::kEntity) {
      tid = m_.types.node(t).entity;
    } else if (m_.types.kind(t) != TypeKind::kUnknown) {
      diags_.report(DiagKind::TypeMismatch, d.type.loc, {"object type", "an entity type", tname(t)});
    }
    for (const auto& [name, loc] : d.names) {
      if (out_of_time("compiling the problem's objects", true)) return;
      GlobalName g{GlobalName::kObject, static_cast<uint32_t>(m_.problem.objects.size()), loc};
      if (globals_.count(name)) {
        declare(name, g);
        continue;
      }
      declare(name, g);
      // An unknown type leaves the object's type invalid (the module has an
      // error): its uses are then of type `unknown`, not of some guessed type.
      m_.problem.objects.push_back(ir::Object{m_.symbols.intern(name), tid, loc});
    }
  }
  for (const auto& w : p.world) {
    if (w.kind != ast::WorldItem::kRegion) continue;
    GlobalName g{GlobalName::kRegion, static_cast<uint32_t>(m_.problem.world.regions.size()), w.name_loc};
    if (globals_.count(w.name)) {
      declare(w.name, g);
      continue;
    }
    declare(w.name, g);
    m_.problem.world.regions.push_back(
        ir::NamedRegion{m_.symbols.intern(w.name), lower_area(w.shape), w.loc});
  }
}

void Lowerer::lower_conflicts() {
  for (const auto* d : in_.domain_parts) {
    for (const auto& c : d->conflicts) {
      ir::Conflict out;
      out.loc = c.loc;
      Scope s;
      s.mode = Scope::kConflict;
      s.slots = &out.slots;
      s.what = "conflict";
      for (const auto& l : c.lits) out.lits.push_back(lower_literal(l, s));
      if (c.when) {
        out.has_when = true;
        out.when = lower_expr(*c.when, s);
        check_assignable(out.when.type, t_bool_, out.when.loc, "the condition of a conflict");
      }
      m_.conflicts.push_back(std::move(out));
    }
  }
}

void Lowerer::lower_operators() {
  for (const auto* d : in_.domain_parts) {
    for (const auto& o : d->operators) {
      if (out_of_time("compiling the domain's operators")) return;
      lower_operator(o);
    }
  }
}

bool Lowerer::out_of_time(const char* what, bool often) {
  if (!out_of_time_ && (often ? deadline_.passed() : deadline_.passed_now())) {
    diags_.report_limit(deadline_, what);
    out_of_time_ = true;
  }
  return out_of_time_;
}

namespace {
void collect_vars(const ir::Expr& e, std::set<uint32_t>* out) {
  if (e.kind == ExprKind::kVar) out->insert(e.ref);
  for (const auto& k : e.kids) collect_vars(k, out);
}
}  // namespace

void Lowerer::lower_operator(const ast::OperatorDecl& od) {
  auto [it, inserted] = operator_names_.emplace(od.name, line_of(od.name_loc));
  if (!inserted) {
    diags_.report(DiagKind::DuplicateOperator, od.name_loc, {od.name, std::to_string(it->second)});
    return;
  }
  ir::Operator op;
  op.name = m_.symbols.intern(od.name);
  op.loc = od.name_loc;
  op.wide = od.wide;
  Scope s;
  s.slots = &op.slots;
  for (const auto& p : od.params) {
    if (s.visible.count(p.name)) {
      diags_.report(DiagKind::DuplicateVariable, p.loc, {p.name, "operator"});
      continue;
    }
    add_slot(s, p.name, lower_type(p.type), ir::SlotKind::kParam, p.loc);
  }
  op.num_params = static_cast<uint32_t>(op.slots.size());
  for (const auto& c : od.clauses) {
    if ((c.kind == ast::ClauseKind::kDefine || c.kind == ast::ClauseKind::kExists) &&
        !s.bound_later.count(c.var)) {
      s.bound_later[c.var] = line_of(c.var_loc);
    }
  }
  op.target = lower_literal(od.target, s);
  std::set<uint32_t> used;
  for (const auto& a : op.target.args) collect_vars(a, &used);
  collect_vars(op.target.value, &used);
  for (uint32_t i = 0; i < op.num_params; ++i) {
    if (!used.count(i)) {
      diags_.report(DiagKind::ParamNotInTarget, op.slots[i].loc, {m_.name(op.slots[i].name), od.name});
    }
  }
  bool seen_prim = false, seen_cost = false;
  for (const auto& c : od.clauses) lower_clause(c, op, s, &seen_prim, &seen_cost);
  std::sort(op.levels.begin(), op.levels.end());
  op.levels.erase(std::unique(op.levels.begin(), op.levels.end()), op.levels.end());
  m_.operators.push_back(std::move(op));
}

// `forall X ...`: X is a new slot visible in the literal only (hiding, for
// that literal, any variable of the same name).
void Lowerer::lower_quantified(const ast::Clause& c, ir::TypeRef type, Scope& s, ir::Clause* out) {
  bool shadow = s.visible.count(c.var) > 0;
  uint32_t prev = shadow ? s.visible[c.var] : 0;
  out->slot = ir::SlotId(add_slot(s, c.var, type, ir::SlotKind::kQuantifier, c.var_loc));
  out->lit = lower_literal(c.lit, s);
  if (shadow)
    s.visible[c.var] = prev;
  else
    s.visible.erase(c.var);
}

// The pattern of `effect forall X: T. F(args) = V` matches atoms by their
// arguments: X may be an argument (in any number of places, one value in
// all), and the value only where it is an argument too.
void Lowerer::check_forall_effect(const ast::Clause& c, const ir::Clause& out) {
  std::function<bool(const ir::Expr&)> uses = [&](const ir::Expr& e) {
    if (e.kind == ir::ExprKind::kVar && e.ref == out.slot.index()) return true;
    for (const auto& k : e.kids) {
      if (uses(k)) return true;
    }
    return false;
  };
  auto bare = [&](const ir::Expr& e) { return e.kind == ir::ExprKind::kVar && e.ref == out.slot.index(); };
  bool as_arg = false, wrong = false;
  for (const auto& a : out.lit.args) {
    as_arg = as_arg || bare(a);
    wrong = wrong || (!bare(a) && uses(a));
  }
  wrong = wrong || (uses(out.lit.value) && !(bare(out.lit.value) && as_arg));
  if (wrong) diags_.report(DiagKind::ForallEffectUse, c.var_loc, {c.var});
}

// `pre N: LIT` or `pre N: forall X in E. LIT`.
void Lowerer::lower_pre(const ast::Clause& c, ir::Operator& op, Scope& s, ir::Clause* out) {
  if (c.level < 0 || c.level > 1000000) {
    diags_.report(DiagKind::BadLevel, c.level_loc, {std::to_string(c.level)});
  }
  out->level = static_cast<uint32_t>(std::clamp<int64_t>(c.level, 0, 1000000));
  op.levels.push_back(out->level);
  if (!c.forall) {
    out->kind = ir::ClauseKind::kPre;
    out->lit = lower_literal(c.lit, s);
    out->when_target = c.when_target;
    return;
  }
  out->kind = ir::ClauseKind::kPreForall;
  out->expr = lower_expr(*c.expr, s);
  ir::TypeRef t = t_unknown_;
  if (!ir::is_collection(m_.types, out->expr.type)) {
    diags_.report(DiagKind::NotCollection, out->expr.loc, {"'forall'", tname(out->expr.type)});
  } else {
    t = elem_type(out->expr.type);
  }
  lower_quantified(c, t, s, out);
}

// `prim NAME(ARGS)`; false for `prim none` (a definitional operator: no clause).
bool Lowerer::lower_prim(const ast::Clause& c, ir::Operator& op, Scope& s, ir::Clause* out) {
  out->kind = ir::ClauseKind::kPrim;
  for (const auto& a : c.args) out->args.push_back(lower_expr(*a, s));
  if (c.prim.empty()) return false;
  out->prim = m_.symbols.intern(c.prim);
  out->prim_loc = c.prim_loc;
  if (const GlobalName* g = global(c.prim); g && g->kind == GlobalName::kBuiltin) {
    const auto& sig = m_.builtins[g->index];
    if (sig.kind != ir::BuiltinKind::kPrimitive) {
      diags_.report(DiagKind::WrongBuiltinKind, c.prim_loc,
                    {c.prim, ir::builtin_kind_name(sig.kind), "'prim' needs a primitive"});
    }
  }
  op.has_prim = true;
  return true;
}

void Lowerer::lower_clause(const ast::Clause& c, ir::Operator& op, Scope& s, bool* seen_prim,
                           bool* seen_cost) {
  ir::Clause out;
  out.loc = c.loc;
  const std::string& opname = m_.name(op.name);
  auto bind = [&](ir::TypeRef t, ir::SlotKind kind) {
    if (s.visible.count(c.var)) {
      diags_.report(DiagKind::DuplicateVariable, c.var_loc, {c.var, "operator"});
    }
    s.bound_later.erase(c.var);
    out.slot = ir::SlotId(add_slot(s, c.var, t, kind, c.var_loc));
  };
  switch (c.kind) {
    case ast::ClauseKind::kDefine:
      out.kind = ir::ClauseKind::kDefine;
      out.expr = lower_expr(*c.expr, s);
      bind(out.expr.type, ir::SlotKind::kDefine);
      break;
    case ast::ClauseKind::kExists: {
      out.kind = ir::ClauseKind::kExists;
      out.expr = lower_expr(*c.expr, s);
      ir::TypeRef t = t_unknown_;
      if (!ir::is_collection(m_.types, out.expr.type)) {
        diags_.report(DiagKind::NotCollection, out.expr.loc, {"'exists'", tname(out.expr.type)});
      } else {
        t = ir::strip_optional(m_.types, elem_type(out.expr.type));
      }
      bind(t, ir::SlotKind::kExists);
      break;
    }
    case ast::ClauseKind::kPre: lower_pre(c, op, s, &out); break;
    case ast::ClauseKind::kEffect: {
      if (!c.forall) {
        out.kind = ir::ClauseKind::kEffect;
        out.lit = lower_literal(c.lit, s);
        for (const auto& w : c.when) out.when.push_back(lower_literal(w, s));
        break;
      }
      out.kind = ir::ClauseKind::kEffectForall;
      ir::TypeRef t = lower_type(c.forall_type);
      lower_quantified(c, t, s, &out);
      check_forall_effect(c, out);
      break;
    }
    case ast::ClauseKind::kPrim:
      if (*seen_prim) diags_.report(DiagKind::DuplicateClause, c.loc, {opname, "prim"});
      *seen_prim = true;
      if (!lower_prim(c, op, s, &out)) return;  // prim none: definitional
      break;
    case ast::ClauseKind::kCost:
      out.kind = ir::ClauseKind::kCost;
      if (*seen_cost) diags_.report(DiagKind::DuplicateClause, c.loc, {opname, "cost"});
      *seen_cost = true;
      out.expr = lower_expr(*c.expr, s);
      check_assignable(out.expr.type, t_real_, out.expr.loc, "cost");
      if ((out.expr.kind == ExprKind::kInt && out.expr.i < 0) || out.expr.kind == ExprKind::kNeg) {
        diags_.report(DiagKind::BadNumber, out.expr.loc, {"cost must not be negative"});
      }
      break;
  }
  op.clauses.push_back(std::move(out));
}

}  // namespace hpn::frontend
