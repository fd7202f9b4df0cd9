// PDDL in: a reader for the classical subset (:strips, :typing,
// :negative-preconditions, :equality, :action-costs) with the same
// diagnostics as .hpn, and its translation into the .hpn AST, so that one
// lowering produces the IR (docs/pddl.md):
//   * each action becomes one operator per effect literal, that literal its
//     target and the other effects side effects, every precondition at level 0;
//   * parameters not in the target are bound by `exists`, over the atoms of a
//     static predicate in the start state when a precondition allows, else
//     over the objects of their type; equalities become filters;
//   * mutex invariants found by a monotonicity analysis become `conflict`s.
#pragma once
#include <string>
#include <vector>

#include "frontend/ast.h"
#include "frontend/diagnostics.h"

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
};

struct Predicate {
  std::string name;
  std::vector<TypedName> params;
  ir::SourceLoc loc;
};

struct Action {
  std::string name;
  ir::SourceLoc loc;
  std::vector<TypedName> params;
  std::vector<Literal> pre;
  std::vector<Literal> eff;
  double cost = 0;
  bool has_cost = false;
};

struct Domain {
  std::string name;
  ir::SourceLoc loc, name_loc;
  std::vector<TypedName> types;  // name with its parent type
  std::vector<TypedName> constants;
  std::vector<Predicate> predicates;
  std::vector<Action> actions;
  bool action_costs = false;
};

struct Problem {
  std::string name, domain;
  ir::SourceLoc loc, name_loc, domain_loc;
  std::vector<TypedName> objects;
  std::vector<Atom> init;
  std::vector<Literal> goal;
};

struct File {
  enum Kind { kUnknown, kDomain, kProblem } kind = kUnknown;
  Domain domain;
  Problem problem;
};

// Does this text look like PDDL (its first token is '(')?
bool looks_like_pddl(const std::string& text);

File parse(const SourceManager& sm, uint32_t file, DiagEngine& diags);

// The .hpn AST of a PDDL domain (and problem: constants become objects, and
// invariants the initial state breaks are dropped).
void translate(const Domain& d, const Problem* p, ast::Domain* out_domain, ast::Problem* out_problem,
               DiagEngine& diags);

}  // namespace hpn::frontend::pddl
