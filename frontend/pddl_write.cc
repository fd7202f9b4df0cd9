// Writing the symbolic part of an .hpn domain and problem as PDDL a
// classical planner accepts (pddl.h, write_pddl). Stored fluents become
// predicates (a non-bool fluent F(args): T? becomes F(args, value) and
// F-nothing(args)); the operators that share a primitive and agree on its
// preconditions and effects become one action named after the primitive,
// with the primitive's arguments as parameters. What PDDL cannot say
// (computed fluents, built-ins, comprehensions, costs that are not constants)
// is refused with a message naming the operator.
#include <map>
#include <set>

#include "frontend/pddl.h"
#include "ir/dump.h"

namespace hpn::frontend::pddl {
namespace {

std::string pname(std::string s) {
  for (auto& c : s) c = c == '_' ? '-' : static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

struct Exporter {
  const ir::Module& m;
  std::string error;
  ir::SourceLoc where;  // what is being written: an operator, or the problem

  std::string type_name(ir::TypeRef t) {
    const auto& n = m.types.node(strip(t));
    if (n.kind == ir::TypeKind::kEntity) return pname(m.name(m.entity_types[n.entity.index()].name));
    return "";
  }
  ir::TypeRef strip(ir::TypeRef t) { return ir::strip_optional(m.types, t); }
  bool is_bool(const ir::Fluent& f) { return m.types.kind(f.value) == ir::TypeKind::kBool; }

  // A term: a variable (by its position among the action's parameters) or a constant.
  std::string term(const ir::Expr& e, const std::map<uint32_t, std::string>& vars, const std::string& what) {
    if (e.kind == ir::ExprKind::kVar && vars.count(e.ref)) return vars.at(e.ref);
    if (e.kind == ir::ExprKind::kObject) return pname(m.name(m.problem.objects[e.ref].name));
    if (e.kind == ir::ExprKind::kNothing) return "nothing";
    if (error.empty())
      error = what + ": '" + ir::expr_to_string(m, e, nullptr) + "' cannot be written in PDDL";
    return "?";
  }

  // (pred args) or (not (pred args)) for a literal, in the positive/negative sense.
  std::string atom(const ir::Literal& l, const std::map<uint32_t, std::string>& vars, bool* negated,
                   const std::string& what) {
    const ir::Fluent& f = m.fluent(l.fluent);
    if (f.computed) {
      if (error.empty()) error = what + ": computed fluent '" + m.name(f.name) + "' has no PDDL form";
      return "";
    }
    std::string args;
    for (const auto& a : l.args) args += " " + term(a, vars, what);
    if (is_bool(f)) {
      if (l.value.kind != ir::ExprKind::kBool) {
        if (error.empty()) error = what + ": a bool value must be a constant";
        return "";
      }
      *negated = l.value.i == 0;
      return "(" + pname(m.name(f.name)) + args + ")";
    }
    *negated = false;
    std::string v = term(l.value, vars, what);
    if (v == "nothing") return "(" + pname(m.name(f.name)) + "-nothing" + args + ")";
    return "(" + pname(m.name(f.name)) + args + " " + v + ")";
  }

  struct Action {
    std::string name;
    std::vector<std::pair<std::string, std::string>> params;  // ?var, type
    std::set<std::string> pre, add, del;
    std::vector<std::string> inequalities;
  };

  // One operator as an action over its primitive's arguments.
  bool action_of(const ir::Operator& o, Action* out) {
    where = o.loc;
    std::string what = "operator " + m.name(o.name);
    const ir::Clause* prim = nullptr;
    for (const auto& c : o.clauses) {
      if (c.kind == ir::ClauseKind::kPrim) prim = &c;
    }
    if (!prim) return false;  // definitional: no action
    std::map<uint32_t, std::string> vars;
    out->name = pname(m.name(prim->prim));
    if (!parameters_of(o, *prim, &vars, out, what)) return false;
    for (const auto& c : o.clauses) {
      if (!clause_into(o, c, vars, out, what)) return false;
    }
    bool neg = false;
    std::string t = atom(o.target, vars, &neg, what);
    (neg ? out->del : out->add).insert(t);
    delete_old_values(o, vars, out, what);
    for (const auto& a : out->add) out->del.erase(a);
    return error.empty();
  }

  // The primitive's arguments as the action's parameters: distinct
  // variables, and every variable of the operator among them.
  bool parameters_of(const ir::Operator& o, const ir::Clause& prim, std::map<uint32_t, std::string>* vars,
                     Action* out, const std::string& what) {
    for (size_t i = 0; i < prim.args.size(); ++i) {
      const ir::Expr& a = prim.args[i];
      if (a.kind != ir::ExprKind::kVar || vars->count(a.ref)) {
        error = what + ": primitive arguments must be distinct variables";
        return false;
      }
      (*vars)[a.ref] = "?a" + std::to_string(i);
      out->params.emplace_back((*vars)[a.ref], type_name(o.slots[a.ref].type));
    }
    for (uint32_t s = 0; s < o.slots.size(); ++s) {
      if (o.slots[s].kind != ir::SlotKind::kPattern && o.slots[s].kind != ir::SlotKind::kQuantifier &&
          !vars->count(s)) {
        error = what + ": variable '" + m.name(o.slots[s].name) + "' is not an argument of its primitive";
        return false;
      }
    }
    return true;
  }

  // One clause into the action; false (with `error`) where PDDL has no form for it.
  bool clause_into(const ir::Operator& o, const ir::Clause& c, std::map<uint32_t, std::string>& vars,
                   Action* out, const std::string& what) {
    bool neg = false;
    if (c.when_target || !c.when.empty()) {
      error = what + ": a conditional effect is not written in PDDL yet";
      return false;
    }
    switch (c.kind) {
      case ir::ClauseKind::kPre: {
        std::string a = atom(c.lit, vars, &neg, what);
        out->pre.insert(neg ? "(not " + a + ")" : a);
        return true;
      }
      case ir::ClauseKind::kEffect: {
        std::string a = atom(c.lit, vars, &neg, what);
        (neg ? out->del : out->add).insert(a);
        return true;
      }
      case ir::ClauseKind::kExists: {
        // objects(T) and objects(T) - {X, ...} (inequalities) are expressible.
        const ir::Expr* e = &c.expr;
        std::vector<const ir::Expr*> minus;
        while (e->kind == ir::ExprKind::kDiff && e->kids[1].kind == ir::ExprKind::kSetLit) {
          for (const auto& k : e->kids[1].kids) minus.push_back(&k);
          e = &e->kids[0];
        }
        if (e->kind != ir::ExprKind::kObjects) {
          error = what + ": 'exists " + m.name(o.slots[c.slot.index()].name) +
                  "' ranges over more than objects(TYPE)";
          return false;
        }
        for (const auto* k : minus) {
          out->inequalities.push_back("(not (= " + vars[c.slot.index()] + " " + term(*k, vars, what) + "))");
        }
        return true;
      }
      case ir::ClauseKind::kCost:
        if (c.expr.kind != ir::ExprKind::kInt || c.expr.i != 1) {
          error = what + ": only unit costs are exported";
          return false;
        }
        return true;
      case ir::ClauseKind::kPrim: return true;
      default:
        error = what + ": its '" + std::string(c.kind == ir::ClauseKind::kDefine ? "define" : "forall") +
                "' clauses have no PDDL form";
        return false;
    }
  }

  // A non-bool stored fluent set to a new value loses its old one: the
  // precondition names it (F(args) = old), so delete that atom.
  void delete_old_values(const ir::Operator& o, std::map<uint32_t, std::string>& vars, Action* out,
                         const std::string& what) {
    for (const auto& c : o.clauses) {
      if (c.kind != ir::ClauseKind::kPre) continue;
      const ir::Fluent& f = m.fluent(c.lit.fluent);
      if (is_bool(f)) continue;
      auto same_atom_set = [&](const ir::Literal& l) {
        if (l.fluent != c.lit.fluent) return false;
        for (size_t i = 0; i < l.args.size(); ++i) {
          if (ir::expr_to_string(m, l.args[i], &o.slots) != ir::expr_to_string(m, c.lit.args[i], &o.slots))
            return false;
        }
        return true;
      };
      bool changed = same_atom_set(o.target);
      for (const auto& e : o.clauses)
        changed = changed || (e.kind == ir::ClauseKind::kEffect && same_atom_set(e.lit));
      bool n2 = false;
      if (changed) out->del.insert(atom(c.lit, vars, &n2, what));
    }
  }

  std::string domain_text() {
    std::string s = "(define (domain " + pname(m.name(m.domain_name)) +
                    ")\n  (:requirements :strips :typing :negative-preconditions :equality)\n  (:types";
    for (const auto& t : m.entity_types) {
      s += " " + pname(m.name(t.name)) +
           (t.parent.valid() ? " - " + pname(m.name(m.entity_types[t.parent.index()].name)) : "");
    }
    s += ")\n  (:predicates";
    for (const auto& f : m.fluents) {
      if (f.computed) continue;
      std::string params;
      for (size_t i = 0; i < f.params.size(); ++i)
        params += " ?p" + std::to_string(i) + " - " + type_name(f.params[i].type);
      if (is_bool(f)) {
        s += "\n    (" + pname(m.name(f.name)) + params + ")";
      } else {
        s += "\n    (" + pname(m.name(f.name)) + params + " ?v - " + type_name(f.value) + ")";
        if (m.types.kind(f.value) == ir::TypeKind::kOptional)
          s += "\n    (" + pname(m.name(f.name)) + "-nothing" + params + ")";
      }
    }
    s += ")\n";
    std::map<std::string, Action> actions;
    std::vector<std::string> order;
    for (const auto& o : m.operators) {
      Action a;
      if (!action_of(o, &a)) {
        if (!error.empty()) return "";
        continue;
      }
      auto it = actions.find(a.name);
      if (it == actions.end()) {
        order.push_back(a.name);
        actions.emplace(a.name, std::move(a));
      } else if (it->second.pre != a.pre || it->second.add != a.add || it->second.del != a.del) {
        error = "operators with the primitive '" + a.name + "' describe different actions";
        return "";
      }
    }
    for (const auto& name : order) {
      const Action& a = actions[name];
      s += "  (:action " + a.name + "\n    :parameters (";
      for (size_t i = 0; i < a.params.size(); ++i)
        s += (i ? " " : "") + a.params[i].first + " - " + a.params[i].second;
      s += ")\n    :precondition (and";
      for (const auto& p : a.pre) s += " " + p;
      for (const auto& q : a.inequalities) s += " " + q;
      s += ")\n    :effect (and";
      for (const auto& d : a.del) s += " (not " + d + ")";
      for (const auto& d : a.add) s += " " + d;
      s += "))\n";
    }
    return s + ")\n";
  }

  std::string problem_text() {
    where = m.problem.loc;
    std::string s = "(define (problem " + pname(m.name(m.problem.name)) + ")\n  (:domain " +
                    pname(m.name(m.domain_name)) + ")\n  (:objects";
    for (const auto& o : m.problem.objects)
      s += " " + pname(m.name(o.name)) + " - " + pname(m.name(m.entity_types[o.type.index()].name));
    s += ")\n  (:init";
    std::map<uint32_t, std::string> none;
    for (const auto& l : m.problem.init) {
      bool neg = false;
      std::string a = atom(l, none, &neg, "init");
      if (!neg) s += "\n    " + a;
    }
    s += ")\n  (:goal (and";
    for (const auto& l : m.problem.goal) {
      bool neg = false;
      std::string a = atom(l, none, &neg, "goal");
      s += " " + (neg ? "(not " + a + ")" : a);
    }
    return s + ")))\n";
  }
};

}  // namespace

std::string pddl_name(const std::string& hpn_name) { return pname(hpn_name); }

Export write_pddl(const ir::Module& m) {
  Export out;
  Exporter ex{m, {}, m.domain_loc};
  out.domain = ex.domain_text();
  if (ex.error.empty() && m.problem.present) out.problem = ex.problem_text();
  if (!ex.error.empty()) {
    out.domain.clear();
    out.problem.clear();
    out.error = ex.error;
    out.loc = ex.where;
  }
  return out;
}

}  // namespace hpn::frontend::pddl
