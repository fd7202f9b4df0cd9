// Checks of the IR's structural invariants.
#include "ir/verify.h"

namespace hpn::ir {
namespace {

struct Verifier {
  const Module& m;
  std::vector<std::string> errors;
  std::string where;

  void fail(const std::string& what) { errors.push_back(where + ": " + what); }

  void expr(const Expr& e, const std::vector<bool>& bound, size_t nslots) {
    if (e.type.index() >= m.types.size()) fail("expression type out of range");
    switch (e.kind) {
      case ExprKind::kVar:
        if (e.ref >= nslots)
          fail("variable slot out of range");
        else if (!bound[e.ref])
          fail("slot $" + std::to_string(e.ref) + " used before bound");
        break;
      case ExprKind::kBind:
        if (e.ref >= nslots) fail("pattern slot out of range");
        break;
      case ExprKind::kObject:
        if (e.ref >= m.problem.objects.size()) fail("object id out of range");
        break;
      case ExprKind::kRegion:
        if (e.ref >= m.problem.world.regions.size()) fail("region id out of range");
        break;
      case ExprKind::kCall:
        if (e.ref >= m.builtins.size()) fail("builtin id out of range");
        break;
      case ExprKind::kObjects:
        if (e.ref >= m.entity_types.size()) fail("type id out of range");
        break;
      case ExprKind::kCompr: {
        if (e.ref >= m.fluents.size()) {
          fail("comprehension fluent out of range");
          return;
        }
        size_t n = m.fluents[e.ref].params.size();
        if (e.kids.size() != n + 2 && e.kids.size() != n + 3) {
          fail("comprehension has the wrong number of parts");
          return;
        }
        // Pattern variables are bound for the element and the condition.
        std::vector<bool> inner = bound;
        for (size_t i = 1; i < n + 2; ++i) {
          if (e.kids[i].kind == ExprKind::kBind && e.kids[i].ref < nslots)
            inner[e.kids[i].ref] = true;
          else
            expr(e.kids[i], bound, nslots);
        }
        expr(e.kids[0], inner, nslots);
        if (e.kids.size() == n + 3) expr(e.kids[n + 2], inner, nslots);
        return;
      }
      default: break;
    }
    for (const auto& k : e.kids) expr(k, bound, nslots);
  }

  void literal(const Literal& l, const std::vector<bool>& bound, size_t nslots) {
    if (l.fluent.index() >= m.fluents.size()) {
      fail("literal fluent out of range");
      return;
    }
    if (l.args.size() != m.fluents[l.fluent.index()].params.size()) fail("literal arity");
    for (const auto& a : l.args) expr(a, bound, nslots);
    expr(l.value, bound, nslots);
  }

  void op(const Operator& o) {
    where = "operator " + m.name(o.name);
    size_t n = o.slots.size();
    std::vector<bool> bound(n, false);
    for (uint32_t i = 0; i < o.num_params && i < n; ++i) bound[i] = true;
    literal(o.target, bound, n);
    for (size_t i = 1; i < o.levels.size(); ++i) {
      if (o.levels[i - 1] >= o.levels[i]) fail("levels not strictly ascending");
    }
    bool after_when = false;  // a condition of the target was seen: only such preconditions follow
    for (const auto& c : o.clauses) {
      if (after_when && (c.kind == ClauseKind::kPreForall || (c.kind == ClauseKind::kPre && !c.when_target)))
        fail("a precondition after a condition of the target");
      switch (c.kind) {
        case ClauseKind::kDefine:
        case ClauseKind::kExists:
          expr(c.expr, bound, n);
          if (c.slot.index() >= n)
            fail("clause slot out of range");
          else
            bound[c.slot.index()] = true;
          break;
        case ClauseKind::kPre:
          literal(c.lit, bound, n);
          if (c.when_target) after_when = true;
          break;
        case ClauseKind::kPreForall:
        case ClauseKind::kEffectForall: {
          if (c.kind == ClauseKind::kPreForall) expr(c.expr, bound, n);
          if (c.slot.index() >= n) {
            fail("quantifier slot out of range");
            break;
          }
          std::vector<bool> inner = bound;
          inner[c.slot.index()] = true;
          literal(c.lit, inner, n);
          break;
        }
        case ClauseKind::kEffect:
          literal(c.lit, bound, n);
          for (const auto& w : c.when) literal(w, bound, n);
          break;
        case ClauseKind::kPrim:
          for (const auto& a : c.args) expr(a, bound, n);
          break;
        case ClauseKind::kCost: expr(c.expr, bound, n); break;
      }
    }
  }
};

}  // namespace

std::vector<std::string> verify_module(const Module& m) {
  Verifier v{m, {}, {}};
  for (size_t i = 0; i < m.fluents.size(); ++i) {
    const auto& f = m.fluents[i];
    v.where = "fluent " + m.name(f.name);
    if (f.computed && f.test.index() >= m.builtins.size()) v.fail("test out of range");
  }
  for (const auto& o : m.operators) v.op(o);
  for (const auto& c : m.conflicts) {
    v.where = "conflict";
    std::vector<bool> bound(c.slots.size(), true);
    for (const auto& l : c.lits) v.literal(l, bound, c.slots.size());
    if (c.has_when) v.expr(c.when, bound, c.slots.size());
  }
  v.where = "problem";
  std::vector<bool> none;
  for (const auto& l : m.problem.init) v.literal(l, none, 0);
  for (const auto& l : m.problem.goal) v.literal(l, none, 0);
  return v.errors;
}

}  // namespace hpn::ir
