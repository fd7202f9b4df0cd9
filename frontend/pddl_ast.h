// Small builders of .hpn AST nodes for the PDDL translation (names, sets,
// differences, objects(T), literals, named types).
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "frontend/ast.h"
#include "frontend/pddl.h"

namespace hpn::frontend::pddl {

using ast::ExprPtr;

inline ExprPtr name_expr(const std::string& n, ir::SourceLoc loc) {
  auto e = std::make_unique<ast::Expr>();
  e->kind = ast::ExprKind::kName;
  e->name = n;
  e->loc = e->name_loc = loc;
  return e;
}

inline ExprPtr set_of(std::vector<ExprPtr> elems, ir::SourceLoc loc) {
  auto e = std::make_unique<ast::Expr>();
  e->kind = ast::ExprKind::kSetLit;
  e->loc = loc;
  e->kids = std::move(elems);
  return e;
}

inline ExprPtr minus(ExprPtr a, ExprPtr b) {
  auto e = std::make_unique<ast::Expr>();
  e->kind = ast::ExprKind::kBinary;
  e->bin = ast::BinOp::kSub;
  e->loc = a->loc;
  e->kids.push_back(std::move(a));
  e->kids.push_back(std::move(b));
  return e;
}

inline ExprPtr objects_of(const std::string& type, ir::SourceLoc loc) {
  auto e = std::make_unique<ast::Expr>();
  e->kind = ast::ExprKind::kObjects;
  e->name = type;
  e->loc = e->name_loc = loc;
  return e;
}

inline ast::Literal to_literal(const Atom& a, bool negated) {
  ast::Literal l;
  l.loc = a.loc;
  l.fluent = a.pred;
  l.fluent_loc = a.loc;
  l.negated = negated;
  for (const auto& t : a.args) l.args.push_back(name_expr(t.name, t.loc));
  return l;
}

inline ast::TypeExpr named_type(const std::string& t, ir::SourceLoc loc) {
  ast::TypeExpr e;
  e.kind = ast::TypeExpr::kNamed;
  e.name = t;
  e.loc = loc;
  return e;
}

}  // namespace hpn::frontend::pddl
