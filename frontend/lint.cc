// The authoring checks.
#include "frontend/lint.h"

#include <algorithm>
#include <map>
#include <set>
#include <string>

#include "frontend/conflict_match.h"
#include "ir/dump.h"

namespace hpn::frontend {
namespace {

using ir::ClauseKind;
using ir::ExprKind;

void count_uses(const ir::Expr& e, std::vector<int>* uses) {
  if (e.kind == ExprKind::kVar && e.ref < uses->size()) ++(*uses)[e.ref];
  for (const auto& k : e.kids) count_uses(k, uses);
}
void count_uses(const ir::Literal& l, std::vector<int>* uses) {
  for (const auto& a : l.args) count_uses(a, uses);
  count_uses(l.value, uses);
}

bool is_constant(const ir::Expr& e) {
  switch (e.kind) {
    case ExprKind::kBool:
    case ExprKind::kInt:
    case ExprKind::kReal:
    case ExprKind::kString:
    case ExprKind::kNothing:
    case ExprKind::kObject:
    case ExprKind::kRegion: return true;
    default: return false;
  }
}

// Values that can never be equal: two different constants, or `nothing` and a
// variable whose type does not admit it.
bool different_values(const ir::Module& m, const std::vector<ir::Slot>& slots, const ir::Expr& a,
                      const ir::Expr& b) {
  if (is_constant(a) && is_constant(b)) {
    return ir::expr_to_string(m, a, &slots) != ir::expr_to_string(m, b, &slots);
  }
  auto var_vs_nothing = [&](const ir::Expr& v, const ir::Expr& n) {
    return v.kind == ExprKind::kVar && n.kind == ExprKind::kNothing && v.ref < slots.size() &&
           m.types.kind(slots[v.ref].type) != ir::TypeKind::kOptional &&
           m.types.kind(slots[v.ref].type) != ir::TypeKind::kUnknown;
  };
  return var_vs_nothing(a, b) || var_vs_nothing(b, a);
}

struct Linter {
  const ir::Module& m;
  DiagEngine& d;
  const LintOptions& options;
  std::set<uint32_t> achieved;     // fluents some target or side effect sets
  std::set<uint32_t> initialised;  // fluents init sets

  // A PDDL domain is translated into one operator per effect of each action
  // (`move/1`, `move/2`, ...), each with the action's preconditions and its
  // `prim` naming the action. Warnings name what the user wrote: the action,
  // the predicate, the literal in PDDL syntax.
  bool pddl() const { return m.effects_mirrored; }
  const char* op_noun() const { return pddl() ? "action" : "operator"; }
  const char* fluent_noun() const { return pddl() ? "predicate" : "fluent"; }
  std::string op_name(const ir::Operator& o) const {
    if (pddl()) {
      for (const auto& c : o.clauses) {
        if (c.kind == ClauseKind::kPrim && c.prim.valid()) return m.name(c.prim);
      }
    }
    return m.name(o.name);
  }
  std::string lit_text(const ir::Literal& l, const std::vector<ir::Slot>* slots) const {
    if (!pddl() || l.value.kind != ExprKind::kBool) return ir::literal_to_string(m, l, slots);
    std::string atom = "(" + m.name(m.fluents[l.fluent.index()].name);
    for (const auto& a : l.args) atom += " " + ir::expr_to_string(m, a, slots);
    atom += ")";
    return l.value.i ? atom : "(not " + atom + ")";
  }

  void run() {
    for (const auto& o : m.operators) {
      achieved.insert(o.target.fluent.index());
      for (const auto& c : o.clauses) {
        if (c.kind == ClauseKind::kEffect || c.kind == ClauseKind::kEffectForall) {
          achieved.insert(c.lit.fluent.index());
        }
      }
    }
    for (size_t f = 0; f < m.fluents.size(); ++f) {
      if (m.fluents[f].derived) achieved.insert(static_cast<uint32_t>(f));  // by its rules
    }
    for (const auto& l : m.problem.init) initialised.insert(l.fluent.index());
    // The siblings of one PDDL action share its preconditions: check them once.
    std::set<std::string> checked;
    for (const auto& o : m.operators) {
      if (!pddl() || checked.insert(op_name(o)).second) check_operator(o);
    }
    unachieved();
    if (m.problem.present) {
      never_initialised();
      unusable_operators();
    }
  }

  void unachieved() {
    std::set<uint32_t> reported;
    if (m.problem.present) {
      for (const auto& g : m.problem.goal) {
        uint32_t f = g.fluent.index();
        if (achieved.count(f) || reported.count(f)) continue;
        const ir::Fluent& fl = m.fluents[f];
        if (!fl.computed && initialised.count(f)) continue;
        if (fl.computed) continue;  // the world may make it hold
        reported.insert(f);
        d.report(DiagKind::Unachieved, g.loc, {fluent_noun(), m.name(fl.name), "the goal", op_noun(), ""});
      }
    }
    for (const auto& o : m.operators) {
      for (const auto& c : o.clauses) {
        if (c.kind != ClauseKind::kPre && c.kind != ClauseKind::kPreForall) continue;
        uint32_t f = c.lit.fluent.index();
        const ir::Fluent& fl = m.fluents[f];
        if (fl.computed || achieved.count(f) || reported.count(f) || initialised.count(f)) continue;
        if (!m.problem.present && options.problems_follow) continue;  // their inits decide
        // `F(...) = false` of a bool fluent holds by default.
        if (c.lit.value.kind == ExprKind::kBool && c.lit.value.i == 0) continue;
        reported.insert(f);
        d.report(DiagKind::Unachieved, c.lit.loc,
                 {fluent_noun(), m.name(fl.name),
                  std::string("a precondition of ") + op_noun() + " '" + op_name(o) + "'", op_noun(),
                  m.problem.present ? " and init never sets it" : "; it must hold in init"});
      }
    }
  }

  void check_operator(const ir::Operator& o) {
    const auto* slots = &o.slots;
    // Unused variables: defined, existential or quantified, never referred to.
    std::vector<int> uses(o.slots.size(), 0);
    count_uses(o.target, &uses);
    for (const auto& c : o.clauses) {
      count_uses(c.expr, &uses);
      count_uses(c.lit, &uses);
      for (const auto& a : c.args) count_uses(a, &uses);
    }
    for (size_t i = o.num_params; i < o.slots.size(); ++i) {
      const auto& s = o.slots[i];
      const std::string& n = m.name(s.name);
      if (s.kind == ir::SlotKind::kPattern || n.empty() || n[0] == '_') continue;
      if (uses[i] == 0) d.report(DiagKind::UnusedVariable, s.loc, {n});
    }
    // Level gaps, from the implicit level 0.
    uint32_t prev = 0;
    for (uint32_t level : o.levels) {
      if (level > prev + 1) {
        for (const auto& c : o.clauses) {
          if ((c.kind == ClauseKind::kPre || c.kind == ClauseKind::kPreForall) && c.level == level) {
            d.report(DiagKind::LevelGap, c.loc, {std::to_string(level), std::to_string(prev)});
            break;
          }
        }
      }
      prev = level;
    }
    // Contradictions and repeats among the plain preconditions.
    std::vector<const ir::Literal*> pres;
    std::map<std::string, const ir::Literal*> by_atom;
    std::set<std::string> seen;
    for (const auto& c : o.clauses) {
      // (A condition of a conditional target is not the step's.)
      if (c.kind != ClauseKind::kPre || c.when_target) continue;
      std::string text = ir::literal_to_string(m, c.lit, slots);
      if (!seen.insert(text).second) {
        d.report(DiagKind::DuplicatePre, c.lit.loc, {lit_text(c.lit, slots)});
        continue;
      }
      pres.push_back(&c.lit);
      std::string atom = text.substr(0, text.rfind(" = "));
      auto [it, inserted] = by_atom.emplace(atom, &c.lit);
      if (!inserted && different_values(m, o.slots, c.lit.value, it->second->value)) {
        d.report(DiagKind::Contradictory, c.lit.loc,
                 {op_noun(), op_name(o), lit_text(*it->second, slots) + " and " + lit_text(c.lit, slots)});
      }
    }
    for (const auto& cf : m.conflicts) {
      if (cf.has_when) continue;
      std::vector<size_t> used;
      if (conflict_matches(m, cf, pres, slots, &used)) {
        std::string what;
        for (size_t k = 0; k < used.size(); ++k) {
          what += (k ? " and " : "") + lit_text(*pres[used[k]], slots);
        }
        // A PDDL domain declares no conflicts: its conflicts are invariants hpn infers.
        d.report(DiagKind::Contradictory, pres[used.back()]->loc,
                 {op_noun(), op_name(o),
                  what + (pddl() ? " (an invariant of the domain)" : " (a declared conflict)")});
      }
    }
    // Variables that hide an object or region of the problem.
    if (m.problem.present) {
      for (const auto& s : o.slots) {
        const std::string& n = m.name(s.name);
        for (const auto& ob : m.problem.objects) {
          if (m.name(ob.name) == n) d.report(DiagKind::Shadowing, s.loc, {n, "object"});
        }
        for (const auto& r : m.problem.world.regions) {
          if (m.name(r.name) == n) d.report(DiagKind::Shadowing, s.loc, {n, "region"});
        }
      }
    }
  }

  void never_initialised() {
    // PDDL's init is closed-world: a predicate it leaves out is false by
    // definition, so saying so would only be noise.
    if (pddl()) return;
    for (const auto& f : m.fluents) {
      if (f.computed || m.types.kind(f.value) != ir::TypeKind::kBool) continue;
      uint32_t id = static_cast<uint32_t>(&f - m.fluents.data());
      if (!initialised.count(id)) {
        d.report(DiagKind::NeverInitialised, m.problem.loc, {"bool fluent", m.name(f.name)});
      }
    }
  }

  void unusable_operators() {
    std::set<uint32_t> needed;
    for (const auto& g : m.problem.goal) needed.insert(g.fluent.index());
    for (bool changed = true; changed;) {
      changed = false;
      for (const auto& o : m.operators) {
        if (!needed.count(o.target.fluent.index())) continue;
        for (const auto& c : o.clauses) {
          if ((c.kind == ClauseKind::kPre || c.kind == ClauseKind::kPreForall) &&
              needed.insert(c.lit.fluent.index()).second) {
            changed = true;
          }
        }
      }
      for (const auto& a : m.problem.axioms) {  // what a needed derived fluent's rules read
        if (!needed.count(a.head.fluent.index())) continue;
        for (const auto& b : a.body) changed = needed.insert(b.fluent.index()).second || changed;
      }
    }
    if (!pddl()) {
      for (const auto& o : m.operators) {
        if (!needed.count(o.target.fluent.index())) {
          d.report(DiagKind::UnusableOperator, o.loc,
                   {"operator", m.name(o.name),
                    "fluent '" + m.name(m.fluents[o.target.fluent.index()].name) + "'"});
        }
      }
      return;
    }
    // A PDDL action can be used when one of its effects is needed: report it
    // once, when none is, with the predicates of its effects.
    std::vector<std::string> order;
    std::map<std::string, const ir::Operator*> first;
    std::map<std::string, bool> usable;
    std::map<std::string, std::vector<std::string>> targets;
    for (const auto& o : m.operators) {
      std::string a = op_name(o);
      if (first.emplace(a, &o).second) order.push_back(a);
      if (needed.count(o.target.fluent.index())) usable[a] = true;
      std::string t = m.name(m.fluents[o.target.fluent.index()].name);
      auto& ts = targets[a];
      if (std::find(ts.begin(), ts.end(), t) == ts.end()) ts.push_back(t);
    }
    for (const auto& a : order) {
      if (usable[a]) continue;
      const auto& ts = targets[a];
      std::string what = ts.size() == 1 ? "predicate" : "any of the predicates";
      for (size_t k = 0; k < ts.size(); ++k) what += std::string(k ? ", '" : " '") + ts[k] + "'";
      d.report(DiagKind::UnusableOperator, first[a]->loc, {"action", a, what});
    }
  }
};

}  // namespace

void lint_module(const ir::Module& m, DiagEngine& diags, const LintOptions& options) {
  Linter{m, diags, options, {}, {}}.run();
}

}  // namespace hpn::frontend
