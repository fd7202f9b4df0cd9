// PDDL in: a reader for the classical subset (:strips, :typing,
// :negative-preconditions, :equality, ADL conditions, conditional effects,
// :action-costs with constant costs and with functions of the objects) with the same
// diagnostics as .hpn, and its translation into the .hpn AST, so that one
// lowering produces the IR (docs/pddl.md):
//   * each action becomes one operator per effect literal, that literal its
//     target and the other effects side effects, every precondition at level 0;
//   * parameters not in the target are bound by `exists`, over the atoms of a
//     static predicate in the start state when a precondition allows, else
//     over the objects of their type; equalities become filters;
//   * mutex invariants found by a monotonicity analysis become `conflict`s.
// And PDDL out: plans in the IPC format read and simulated as PDDL says
// (pddl_plan.cc), and the symbolic part of a module written as PDDL
// (pddl_write.cc).
#pragma once
#include <chrono>
#include <string>
#include <vector>

#include "frontend/ast.h"
#include "frontend/diagnostics.h"
#include "ir/module.h"

namespace hpn::frontend::pddl {

struct Term {
  std::string name;  // lower case; variables keep their '?'
  bool var = false;
  ir::SourceLoc loc;
};

struct Atom {
  std::string pred;
  std::vector<Term> args;
  ir::SourceLoc loc;
};

struct Literal {
  Atom atom;
  bool negated = false;
  bool equality = false;  // (= a b): atom.args holds a and b
};

struct TypedName {
  std::string name;
  std::string type = "object";
  ir::SourceLoc loc;
  ir::SourceLoc type_loc;  // of the type after '-' (invalid: `object` by default, at the name)
  const ir::SourceLoc& where_type() const { return type_loc.valid ? type_loc : loc; }
};

// A precondition or goal as PDDL writes it (ADL): literals under and, or,
// not, imply, forall and exists.
struct Formula {
  enum Kind { kLit, kAnd, kOr, kNot, kImply, kForall, kExists } kind = kAnd;
  Literal lit;                  // kLit
  std::vector<Formula> kids;    // kAnd, kOr: any number; kNot, kForall, kExists: one; kImply: two
  std::vector<TypedName> vars;  // kForall, kExists
  ir::SourceLoc loc;
};

// `forall ?x L` (over the objects of ?x's type), or `forall ?x (imply (S
// ?x ...) L)` with S static (over S's atoms in the start state): written as
// `pre: forall X in SET. L` (pddl_formula.h).
struct ForallLiteral {
  TypedName var;
  bool guarded = false;
  Atom guard;
  Literal body;
};

struct Predicate {
  std::string name;
  std::vector<TypedName> params;
  ir::SourceLoc loc;
};

// An effect literal under `forall` or `when`: it happens, for each value of
// its variables, when every condition holds in the state before the action.
struct ConditionalEffect {
  std::vector<TypedName> vars;  // of the foralls around it, outermost first
  std::vector<Formula> when;    // of the whens around it
  Literal eff;
};

struct Action {
  std::string name;
  ir::SourceLoc loc;
  std::vector<TypedName> params;
  Formula precondition;
  bool adl = false;          // the precondition is more than a conjunction of literals
  std::vector<Literal> pre;  // otherwise its literals
  // Set by the translation for each conjunct of an ADL precondition.
  std::vector<TypedName> locals;  // existential variables: bound, not printed
  std::vector<ForallLiteral> foralls;
  bool definitional = false;  // prim none: the translation's action for an ADL goal
  std::vector<Literal> eff;
  std::vector<ConditionalEffect> cond_eff;  // as written; the translation grounds their variables
  double cost = 0;                          // the constant part of its (increase (total-cost) ...) effects
  std::vector<Atom> cost_terms;             // and the functions it adds: (increase (total-cost) (f ?a))
  bool has_cost = false;
};

// `(:derived (p ?x - t) CONDITION)`: p holds of the values for which the
// condition holds, as the least fixpoint of the rules, stratum by stratum
// (negation only of predicates of lower strata).
struct DerivedRule {
  Atom head;                      // its arguments the parameters, in order
  std::vector<TypedName> params;  // typed as in the head
  Formula body;
  ir::SourceLoc loc;
};

struct Domain {
  std::string name;
  ir::SourceLoc loc, name_loc;
  std::vector<TypedName> types;  // name with its parent type
  std::vector<TypedName> constants;
  std::vector<Predicate> predicates;
  std::vector<Action> actions;
  std::vector<Predicate> functions;  // numeric functions of objects, but total-cost
  std::vector<DerivedRule> derived;
  bool action_costs = false;
};

// `(= (f a b) 5)` in :init.
struct Assignment {
  Atom atom;
  double value = 0;
};

struct Problem {
  std::string name, domain;
  ir::SourceLoc loc, name_loc, domain_loc;
  std::vector<TypedName> objects;
  std::vector<Atom> init;
  std::vector<Assignment> values;
  Formula goal_formula;
  bool adl_goal = false;      // the goal is more than a conjunction of literals
  std::vector<Literal> goal;  // otherwise its literals
};

struct File {
  enum Kind { kUnknown, kDomain, kProblem } kind = kUnknown;
  Domain domain;
  Problem problem;
};

// Does this text look like PDDL (its first token is '(')?
bool looks_like_pddl(const std::string& text);

// Past `deadline` (hpn solve's --timeout) it stops with E0811.
File parse(const SourceManager& sm, uint32_t file, DiagEngine& diags,
           std::chrono::steady_clock::time_point deadline = std::chrono::steady_clock::time_point::max());

// The .hpn AST of a PDDL domain (and problem: constants become objects, and
// invariants the initial state breaks are dropped).
// Past `deadline` (hpn solve's --timeout) it stops between actions with E0811.
void translate(const Domain& d, const Problem* p, ast::Domain* out_domain, ast::Problem* out_problem,
               DiagEngine& diags,
               std::chrono::steady_clock::time_point deadline = std::chrono::steady_clock::time_point::max());

// One step of a plan in the IPC format, `(name arg ...)`, lower-cased.
struct PlanStep {
  ir::SourceLoc loc;  // the step's text in the plan file
  std::string text;   // as written, from '(' to ')'
  std::string name;
  std::vector<std::string> args;
};

// Reads a plan (one step per line, `;` comments, blank lines) from file
// `file` of `sm`; false with a PlanSyntax diagnostic at the first bad line.
bool parse_plan(const SourceManager& sm, uint32_t file, DiagEngine& diags, std::vector<PlanStep>* out);

// Simulates the plan on the problem as PDDL says (ground atoms; types of the
// arguments checked; deletes, then adds), independently of the operators hpn
// plans with. False with a PlanInvalid diagnostic at the first illegal step,
// or (nowhere) naming the first goal literal that does not hold at the end.
// `cost`: the plan's cost (its length without :action-costs).
bool simulate_plan(const Domain& d, const Problem& p, const std::vector<PlanStep>& plan, DiagEngine& diags,
                   double* cost);

// The symbolic part of a module as PDDL text: the domain, and the problem
// when the module has one. On failure both are empty and `error` says which
// operator (at `loc`) or which part of the problem PDDL cannot say.
struct Export {
  std::string domain, problem;
  std::string error;
  ir::SourceLoc loc;
};
Export write_pddl(const ir::Module& m);
// The PDDL spelling of an .hpn name: lower case, '_' written as '-'.
std::string pddl_name(const std::string& hpn_name);

}  // namespace hpn::frontend::pddl
