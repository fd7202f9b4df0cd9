// The authoring checks.
#include "frontend/lint.h"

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

  void run() {
    for (const auto& o : m.operators) {
      achieved.insert(o.target.fluent.index());
      for (const auto& c : o.clauses) {
        if (c.kind == ClauseKind::kEffect || c.kind == ClauseKind::kEffectForall) {
          achieved.insert(c.lit.fluent.index());
        }
      }
    }
    for (const auto& l : m.problem.init) initialised.insert(l.fluent.index());
    for (const auto& o : m.operators) check_operator(o);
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
        d.report(DiagKind::Unachieved, g.loc, {m.name(fl.name), "the goal", ""});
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
                 {m.name(fl.name), "a precondition of operator '" + m.name(o.name) + "'",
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
      if (c.kind != ClauseKind::kPre) continue;
      std::string text = ir::literal_to_string(m, c.lit, slots);
      if (!seen.insert(text).second) {
        d.report(DiagKind::DuplicatePre, c.lit.loc, {text});
        continue;
      }
      pres.push_back(&c.lit);
      std::string atom = text.substr(0, text.rfind(" = "));
      auto [it, inserted] = by_atom.emplace(atom, &c.lit);
      if (!inserted && different_values(m, o.slots, c.lit.value, it->second->value)) {
        d.report(DiagKind::Contradictory, c.lit.loc,
                 {m.name(o.name), ir::literal_to_string(m, *it->second, slots) + " and " + text});
      }
    }
    for (const auto& cf : m.conflicts) {
      if (cf.has_when) continue;
      std::vector<size_t> used;
      if (conflict_matches(m, cf, pres, slots, &used)) {
        std::string what;
        for (size_t k = 0; k < used.size(); ++k) {
          what += (k ? " and " : "") + ir::literal_to_string(m, *pres[used[k]], slots);
        }
        d.report(DiagKind::Contradictory, pres[used.back()]->loc,
                 {m.name(o.name), what + " (a declared conflict)"});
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
    for (const auto& f : m.fluents) {
      if (f.computed || m.types.kind(f.value) != ir::TypeKind::kBool) continue;
      uint32_t id = static_cast<uint32_t>(&f - m.fluents.data());
      if (!initialised.count(id)) d.report(DiagKind::NeverInitialised, m.problem.loc, {m.name(f.name)});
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
    }
    for (const auto& o : m.operators) {
      if (!needed.count(o.target.fluent.index())) {
        d.report(DiagKind::UnusableOperator, o.loc,
                 {m.name(o.name), m.name(m.fluents[o.target.fluent.index()].name)});
      }
    }
  }
};

}  // namespace

void lint_module(const ir::Module& m, DiagEngine& diags, const LintOptions& options) {
  Linter{m, diags, options, {}, {}}.run();
}

}  // namespace hpn::frontend
