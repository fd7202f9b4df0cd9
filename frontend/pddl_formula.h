// ADL conditions as what the translation writes: a disjunction of
// conjuncts, each a set of literals, existential variables (bound by the
// operator, as parameters that are not printed) and universally quantified
// literals (`pre: forall X in SET. LITERAL`). Every step is exact:
//   * negation is pushed to the literals and `imply` is `or`;
//   * `exists` gives fresh local variables;
//   * `forall ?x (imply (S ?x ...) L)`, with S static and L literals, stays
//     one quantified literal per L over S's atoms in the start state, and
//     `forall ?x L` one over the objects of the type; any other `forall` is
//     expanded over the problem's objects;
//   * ground static atoms and equalities of constants are decided against
//     the initial state;
//   * the disjunctive normal form is multiplied out, up to a limit.
#pragma once
#include <functional>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "frontend/pddl.h"
#include "frontend/pddl_types.h"

namespace hpn::frontend::pddl {

struct Conjunct {
  std::vector<Literal> lits;
  std::vector<TypedName> locals;  // existential variables
  std::vector<ForallLiteral> foralls;
};

struct ExpansionContext {
  const TypeTable* types = nullptr;
  std::function<bool(const std::string&)> is_static;
  // The problem's objects and constants with their types, and its initial
  // atoms as "(p a b)"; null without a problem (only constants then).
  const std::map<std::string, std::string>* objects = nullptr;
  const std::set<std::string>* init = nullptr;
  std::set<std::string> taken;  // variable names in use (fresh ones avoid them)
  // Expand every quantifier over the objects (`exists` as a disjunction), so
  // that each conjunct is literals alone: for the condition of an effect.
  bool ground_quantifiers = false;
};

// Replaces variables by terms (a quantifier's own variables shadow).
void substitute(Formula* f, const std::map<std::string, Term>& by);

// `f` (negated: `not f`) with `not` on literals only and no `imply`.
Formula negation_normal_form(const Formula& f, bool negated = false);

// At most this many conjuncts; a larger normal form is refused.
constexpr size_t kMaxConjuncts = 256;

// `f`'s disjunctive normal form; false (out cut short) beyond kMaxConjuncts.
// An empty `out` means `f` cannot hold.
bool disjunctive_form(const Formula& f, ExpansionContext& x, std::vector<Conjunct>* out);

// "(p a b)" of a ground atom.
std::string ground_text(const Atom& a);

}  // namespace hpn::frontend::pddl
