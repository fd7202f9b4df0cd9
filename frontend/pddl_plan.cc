// Plans in the IPC format: reading them (one `(name arg ...)` per line, `;`
// comments) and simulating them on a PDDL problem as PDDL says, for
// `hpn validate` (pddl.h).
#include <algorithm>
#include <functional>
#include <map>
#include <set>
#include <sstream>

#include "frontend/pddl.h"
#include "frontend/pddl_types.h"
#include "ir/symbols.h"

namespace hpn::frontend::pddl {
namespace {

using Bindings = std::map<std::string, std::string>;

std::string atom_text(const Atom& a, const Bindings& b) {
  std::string s = "(" + a.pred;
  for (const auto& t : a.args) {
    auto it = t.var ? b.find(t.name) : b.end();
    s += " " + (it != b.end() ? it->second : t.name);
  }
  return s + ")";
}

// A condition's text, its bound variables replaced by their values.
std::string render(const Formula& f, const Bindings& b) {
  static const char* names[] = {"", "and", "or", "not", "imply", "forall", "exists"};
  if (f.kind == Formula::kLit) {
    std::string t = f.lit.equality ? "(= " + atom_text(f.lit.atom, b).substr(3) : atom_text(f.lit.atom, b);
    return f.lit.negated ? "(not " + t + ")" : t;
  }
  std::string s = std::string("(") + names[f.kind];
  if (!f.vars.empty()) {
    s += " (";
    for (size_t i = 0; i < f.vars.size(); ++i) s += (i ? " " : "") + f.vars[i].name + " - " + f.vars[i].type;
    s += ")";
  }
  for (const auto& k : f.kids) s += " " + render(k, b);
  return s + ")";
}

// Evaluates conditions in a state, quantifiers over the objects.
struct Evaluator {
  const std::set<std::string>& state;
  const std::map<std::string, std::string>& type_of;
  const TypeTable& types;

  bool holds(const Formula& f, const Bindings& b) const {
    switch (f.kind) {
      case Formula::kLit: {
        bool v;
        if (f.lit.equality) {
          auto val = [&](const Term& t) {
            auto it = t.var ? b.find(t.name) : b.end();
            return it != b.end() ? it->second : t.name;
          };
          v = val(f.lit.atom.args[0]) == val(f.lit.atom.args[1]);
        } else {
          v = state.count(atom_text(f.lit.atom, b)) > 0;
        }
        return v != f.lit.negated;
      }
      case Formula::kAnd:
        for (const auto& k : f.kids) {
          if (!holds(k, b)) return false;
        }
        return true;
      case Formula::kOr:
        for (const auto& k : f.kids) {
          if (holds(k, b)) return true;
        }
        return false;
      case Formula::kNot: return !holds(f.kids[0], b);
      case Formula::kImply: return !holds(f.kids[0], b) || holds(f.kids[1], b);
      case Formula::kForall:
      case Formula::kExists: return quantified(f, 0, b);
    }
    return false;
  }

  bool quantified(const Formula& f, size_t var, const Bindings& b) const {
    bool all = f.kind == Formula::kForall;
    if (var == f.vars.size()) return holds(f.kids[0], b);
    for (const auto& [name, type] : type_of) {
      if (!types.is_a(type, f.vars[var].type)) continue;
      Bindings nb = b;
      nb[f.vars[var].name] = name;
      if (quantified(f, var + 1, nb) != all) return !all;
    }
    return all;
  }

  // The atoms a conditional effect adds or deletes, for each value of its
  // variables (from `var` on) where its conditions hold.
  void conditional(const ConditionalEffect& c, size_t var, const Bindings& b,
                   std::vector<std::pair<bool, std::string>>* out) const {
    if (var == c.vars.size()) {
      for (const auto& w : c.when) {
        if (!holds(w, b)) return;
      }
      out->emplace_back(!c.eff.negated, atom_text(c.eff.atom, b));
      return;
    }
    for (const auto& [name, type] : type_of) {
      if (!types.is_a(type, c.vars[var].type)) continue;
      Bindings nb = b;
      nb[c.vars[var].name] = name;
      conditional(c, var + 1, nb, out);
    }
  }

  // The first conjunct of a condition that does not hold (the condition itself if not a conjunction).
  const Formula* failing(const Formula& f, const Bindings& b) const {
    if (f.kind == Formula::kAnd) {
      for (const auto& k : f.kids) {
        if (const Formula* x = failing(k, b)) return x;
      }
      return nullptr;
    }
    return holds(f, b) ? nullptr : &f;
  }
};

// The stratum of each derived predicate: the least numbering where a rule's
// head is at least as high as each derived predicate it uses, and higher
// than each it negates (the translation refuses domains without one).
std::map<std::string, int> strata_of(const Domain& d) {
  std::map<std::string, int> out;
  for (const auto& r : d.derived) out[r.head.pred] = 0;
  std::function<void(const Formula&, bool, std::vector<std::pair<std::string, bool>>*)> uses =
      [&](const Formula& f, bool neg, std::vector<std::pair<std::string, bool>>* u) {
        if (f.kind == Formula::kLit) {
          if (out.count(f.lit.atom.pred)) u->emplace_back(f.lit.atom.pred, neg != f.lit.negated);
          return;
        }
        for (size_t i = 0; i < f.kids.size(); ++i)
          uses(f.kids[i], neg != (f.kind == Formula::kNot || (f.kind == Formula::kImply && i == 0)), u);
      };
  for (size_t round = 0; round <= d.derived.size(); ++round) {
    for (const auto& r : d.derived) {
      std::vector<std::pair<std::string, bool>> u;
      uses(r.body, false, &u);
      for (const auto& [p, negated] : u)
        out[r.head.pred] = std::max(out[r.head.pred], out[p] + (negated ? 1 : 0));
    }
  }
  return out;
}

// Recomputes the derived atoms of `state`: each stratum's rules, for every
// value of their parameters, until nothing more holds.
void derive(const Domain& d, const std::map<std::string, int>& strata, const Evaluator& eval,
            std::set<std::string>* state) {
  if (d.derived.empty()) return;
  for (auto it = state->begin(); it != state->end();) {
    std::string pred = it->substr(1, it->find_first_of(" )") - 1);
    it = strata.count(pred) ? state->erase(it) : std::next(it);
  }
  int top = 0;
  for (const auto& [p, k] : strata) top = std::max(top, k);
  for (int k = 0; k <= top; ++k) {
    for (bool changed = true; changed;) {
      changed = false;
      for (const auto& r : d.derived) {
        if (strata.at(r.head.pred) != k) continue;
        std::vector<Bindings> all{{}};
        for (const auto& v : r.params) {
          std::vector<Bindings> next;
          for (const auto& b : all) {
            for (const auto& [name, type] : eval.type_of) {
              if (!eval.types.is_a(type, v.type)) continue;
              Bindings nb = b;
              nb[v.name] = name;
              next.push_back(std::move(nb));
            }
          }
          all = std::move(next);
        }
        for (const auto& b : all) {
          std::string atom = atom_text(r.head, b);
          if (!state->count(atom) && eval.holds(r.body, b)) changed = state->insert(atom).second || changed;
        }
      }
    }
  }
}

}  // namespace

bool parse_plan(const SourceManager& sm, uint32_t file, DiagEngine& diags, std::vector<PlanStep>* out) {
  const SourceFile& f = sm.file(file);
  for (uint32_t n = 1; n <= f.line_starts.size(); ++n) {
    std::string_view line = f.line_text(n);
    std::string body(line.substr(0, line.find(';')));
    if (body.find_first_not_of(" \t\r") == std::string::npos) continue;
    uint32_t start = f.line_starts[n - 1];
    size_t open = body.find('(');
    size_t close = body.rfind(')');
    if (open == std::string::npos || close == std::string::npos || close < open) {
      size_t first = body.find_first_not_of(" \t");
      diags.report(DiagKind::PlanSyntax, ir::SourceLoc::make(file, start + static_cast<uint32_t>(first), 1),
                   {"expected '(action arg ...)'"});
      return false;
    }
    PlanStep s;
    s.loc = ir::SourceLoc::make(file, start + static_cast<uint32_t>(open),
                                static_cast<uint32_t>(close - open + 1));
    s.text = body.substr(open, close - open + 1);
    std::istringstream words(body.substr(open + 1, close - open - 1));
    words >> s.name;
    s.name = ir::ascii_lower(s.name);
    for (std::string w; words >> w;) s.args.push_back(ir::ascii_lower(w));
    if (s.name.empty()) {
      diags.report(DiagKind::PlanSyntax, s.loc, {"a step without an action"});
      return false;
    }
    out->push_back(std::move(s));
  }
  return true;
}

bool simulate_plan(const Domain& d, const Problem& p, const std::vector<PlanStep>& plan, DiagEngine& diags,
                   double* cost) {
  const TypeTable types(d, {}, nullptr);
  std::map<std::string, std::string> type_of;
  for (const auto& o : d.constants) type_of[o.name] = o.type;
  for (const auto& o : p.objects) type_of[o.name] = o.type;
  auto is_a = [&](const std::string& t, const std::string& want) { return types.is_a(t, want); };
  std::set<std::string> state;
  const Evaluator eval{state, type_of, types};
  const std::map<std::string, std::string> none;
  for (const auto& a : p.init) state.insert(atom_text(a, none));
  const std::map<std::string, int> strata = strata_of(d);
  derive(d, strata, eval, &state);
  std::map<std::string, double> value;  // of each function term given in :init
  for (const auto& v : p.values) value[atom_text(v.atom, none)] = v.value;
  *cost = 0;
  for (size_t i = 0; i < plan.size(); ++i) {
    const PlanStep& s = plan[i];
    auto illegal = [&](const std::string& why) {
      diags.report(DiagKind::PlanInvalid, s.loc,
                   {"step " + std::to_string(i + 1) + " " + s.text + ": " + why});
      return false;
    };
    const Action* act = nullptr;
    for (const auto& a : d.actions) {
      if (a.name == s.name) act = &a;
    }
    if (!act) return illegal("no action '" + s.name + "' in domain " + d.name);
    if (act->params.size() != s.args.size()) {
      return illegal("'" + s.name + "' takes " + std::to_string(act->params.size()) + " arguments, not " +
                     std::to_string(s.args.size()));
    }
    std::map<std::string, std::string> b;
    for (size_t k = 0; k < s.args.size(); ++k) {
      if (!type_of.count(s.args[k])) return illegal("unknown object '" + s.args[k] + "'");
      if (!is_a(type_of[s.args[k]], act->params[k].type))
        return illegal("'" + s.args[k] + "' is not a " + act->params[k].type);
      b[act->params[k].name] = s.args[k];
    }
    if (const Formula* f = eval.failing(act->precondition, b))
      return illegal("precondition " + render(*f, b) + " does not hold");
    // Every effect that happens is read in the state before the step, and
    // deletes are applied before adds.
    std::vector<std::pair<bool, std::string>> happen;  // (add, atom)
    for (const auto& l : act->eff) happen.emplace_back(!l.negated, atom_text(l.atom, b));
    for (const auto& c : act->cond_eff) eval.conditional(c, 0, b, &happen);
    for (const auto& [add, atom] : happen) {
      if (!add) state.erase(atom);
    }
    for (const auto& [add, atom] : happen) {
      if (add) state.insert(atom);
    }
    derive(d, strata, eval, &state);
    double step_cost = d.action_costs ? act->cost : 1;
    for (const auto& t : d.action_costs ? act->cost_terms : std::vector<Atom>{}) {
      auto it = value.find(atom_text(t, b));
      if (it == value.end()) return illegal("its cost " + atom_text(t, b) + " has no value in :init");
      step_cost += it->second;
    }
    *cost += step_cost;
  }
  if (const Formula* f = eval.failing(p.goal_formula, none)) {
    // At the plan's last step (nowhere for an empty plan).
    diags.report(
        DiagKind::PlanInvalid, plan.empty() ? ir::SourceLoc::nowhere() : plan.back().loc,
        {"the goal " + render(*f, none) + " does not hold after " + ir::count_of(plan.size(), "step")});
    return false;
  }
  return true;
}

}  // namespace hpn::frontend::pddl
