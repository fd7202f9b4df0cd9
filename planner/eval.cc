// Evaluation of IR expressions.
#include "planner/eval.h"

#include <cmath>
#include <limits>

namespace hpn::planner {

using ir::ExprKind;

namespace {
// -v for a number; kNoValue otherwise (and for the one int without a negation).
ValueId negate(ValueTable& vt, ValueId v) {
  const Value& x = vt.get(v);
  if (x.kind == VKind::kInt && x.i != INT64_MIN) return vt.integer(-x.i);
  if (x.kind == VKind::kReal) return vt.real(-x.r);
  return kNoValue;
}
}  // namespace

ValueId constant_value(Task& task, const ir::Expr& e) {
  switch (e.kind) {
    case ExprKind::kBool: return task.values.boolean(e.i != 0);
    case ExprKind::kInt: return task.values.integer(e.i);
    case ExprKind::kReal: return task.values.real(e.r);
    case ExprKind::kString: return task.values.string(e.s);
    case ExprKind::kNothing: return kNothing;
    case ExprKind::kObject: return task.object_values[e.ref];
    case ExprKind::kRegion: return task.region_values[e.ref];
    case ExprKind::kNeg: {
      ValueId v = constant_value(task, e.kids[0]);
      return v == kNoValue ? v : negate(task.values, v);
    }
    case ExprKind::kSetLit: {
      std::vector<ValueId> elems;
      for (const auto& k : e.kids) {
        ValueId v = constant_value(task, k);
        if (v == kNoValue) return v;
        elems.push_back(v);
      }
      return task.values.set(std::move(elems));
    }
    default: return kNoValue;
  }
}

ValueId Evaluator::fail(std::string why) {
  error_ = std::move(why);
  return kNoValue;
}

bool Evaluator::match(const ir::Expr& pat, ValueId v, std::vector<ValueId>& env,
                      std::vector<uint32_t>* bound) {
  if (pat.kind == ExprKind::kBind) {
    if (!task_.has_type(v, pat.type)) return false;
    env[pat.ref] = v;
    bound->push_back(pat.ref);
    return true;
  }
  ValueId p = eval(pat, env);
  return p != kNoValue && task_.values.equal(p, v);
}

// The value of a comprehension's argument pattern i before any matching:
// an object, or a variable none of the comprehension's patterns binds,
// not a number; kNoValue otherwise.
ValueId Evaluator::known_arg(const ir::Expr& e, size_t i, const std::vector<ValueId>& env) const {
  const ir::Expr& p = e.kids[1 + i];
  if (p.kind == ExprKind::kObject) return task_.object_values[p.ref];
  if (p.kind != ExprKind::kVar || p.ref >= env.size()) return kNoValue;
  size_t n = task_.module.fluent(ir::FluentId(e.ref)).params.size();
  for (size_t j = 1; j <= n + 1; ++j) {
    if (e.kids[j].kind == ExprKind::kBind && e.kids[j].ref == p.ref) return kNoValue;
  }
  // A number may equal another number of another kind: not by its id.
  return env[p.ref] == kNoValue || task_.values.is_numeric(env[p.ref]) ? kNoValue : env[p.ref];
}

ValueId Evaluator::compr(const ir::Expr& e, std::vector<ValueId>& env) {
  ir::FluentId f(e.ref);
  size_t n = task_.module.fluent(f).params.size();
  bool has_cond = e.compr_has_cond(n);
  std::vector<ValueId> out;
  auto visit = [&](Lit lit) -> bool {
    const Atom& a = task_.atoms.get(lit.atom);
    if (a.fluent != f) return true;
    std::vector<uint32_t> bound;
    bool ok = true;
    for (size_t i = 0; ok && i < n; ++i) ok = match(e.kids[1 + i], a.args[i], env, &bound);
    if (ok) ok = match(e.kids[1 + n], lit.value, env, &bound);
    if (ok && has_cond) {
      ValueId c = eval(e.kids[2 + n], env);
      if (c == kNoValue) return false;
      ok = c == kTrue;
    }
    if (ok) {
      ValueId x = eval(e.kids[0], env);
      if (x == kNoValue) return false;
      out.push_back(x);
    }
    for (uint32_t s : bound) env[s] = kNoValue;
    return true;
  };
  if (e.i == 0) {
    if (!goal_) return fail("'goal' is not available here");
    for (size_t i = 0; i < goal_->size(); ++i) {
      if (!visit(goal_->at(i))) return kNoValue;
    }
  } else {
    // Stored literals that hold at the start: every atom of the fluent with
    // a value, or only those with an argument known before matching (an
    // object, or a variable bound outside the comprehension). The lists are
    // read by index: visiting may intern atoms.
    const std::vector<AtomId>* atoms = &task_.atoms.of_fluent(f);
    for (size_t i = 0; i < n && i < AtomTable::kIndexedArgs; ++i) {
      ValueId v = known_arg(e, i, env);
      if (v == kNoValue) continue;
      atoms = &task_.atoms.with_arg(f, i, v);
      break;
    }
    for (size_t k = 0, count = atoms->size(); k < count; ++k) {
      AtomId a = (*atoms)[k];
      ValueId v = task_.state.store.get(a);
      if (v == kNoValue) continue;
      if (!visit(Lit{a, v})) return kNoValue;
    }
  }
  return task_.values.set(std::move(out));
}

ValueId Evaluator::arith(const ir::Expr& e, ValueId a, ValueId b) {
  const Value& x = task_.values.get(a);
  const Value& y = task_.values.get(b);
  if (!task_.values.is_numeric(a) || !task_.values.is_numeric(b)) return fail("arithmetic on a non-number");
  if (x.kind == VKind::kInt && y.kind == VKind::kInt && e.kind != ExprKind::kDiv) {
    int64_t r;
    bool overflow = e.kind == ExprKind::kAdd   ? __builtin_add_overflow(x.i, y.i, &r)
                    : e.kind == ExprKind::kSub ? __builtin_sub_overflow(x.i, y.i, &r)
                                               : __builtin_mul_overflow(x.i, y.i, &r);
    if (overflow) return fail("integer overflow");
    return task_.values.integer(r);
  }
  double p = task_.values.number(a), q = task_.values.number(b), r = 0;
  switch (e.kind) {
    case ExprKind::kAdd: r = p + q; break;
    case ExprKind::kSub: r = p - q; break;
    case ExprKind::kMul: r = p * q; break;
    default:
      if (q == 0) return fail("division by zero");
      r = p / q;
  }
  if (!std::isfinite(r)) return fail("arithmetic result is not finite");
  return task_.values.real(r);
}

namespace {
// The operators Evaluator::binary computes.
bool binary_kind(ExprKind k) {
  switch (k) {
    case ExprKind::kEq:
    case ExprKind::kNe:
    case ExprKind::kLt:
    case ExprKind::kLe:
    case ExprKind::kGt:
    case ExprKind::kGe:
    case ExprKind::kIn:
    case ExprKind::kNotIn:
    case ExprKind::kUnion:
    case ExprKind::kDiff:
    case ExprKind::kAdd:
    case ExprKind::kSub:
    case ExprKind::kMul:
    case ExprKind::kDiv: return true;
    default: return false;
  }
}
}  // namespace

ValueId Evaluator::eval(const ir::Expr& e, std::vector<ValueId>& env) {
  switch (e.kind) {
    case ExprKind::kVar:
      if (e.ref >= env.size() || env[e.ref] == kNoValue) return fail("unbound variable");
      return env[e.ref];
    case ExprKind::kBind: return fail("pattern variable outside a pattern");
    case ExprKind::kUnresolved:
      return fail("name '" + task_.module.name(ir::SymbolId(e.ref)) + "' is not in the problem");
    case ExprKind::kStart: return task_.values.state(flat_start_);
    case ExprKind::kGoal: return task_.values.intern(Value::of(VKind::kGoal));
    case ExprKind::kHome: return world_.home();
    case ExprKind::kCall: return call(e, env);
    case ExprKind::kObjects: return task_.objects_of(ir::TypeId(e.ref));
    case ExprKind::kSetLit: return elements(e, env, false);
    case ExprKind::kCandidates: return elements(e, env, true);
    case ExprKind::kCompr: return compr(e, env);
    case ExprKind::kAnd:
    case ExprKind::kOr: {
      ValueId a = eval(e.kids[0], env);
      if (a == kNoValue) return a;
      if ((e.kind == ExprKind::kAnd) == (a == kFalse)) return a;
      return eval(e.kids[1], env);
    }
    case ExprKind::kNot: {
      ValueId a = eval(e.kids[0], env);
      if (a == kNoValue) return a;
      return task_.values.boolean(a == kFalse);
    }
    case ExprKind::kNeg: {
      ValueId a = eval(e.kids[0], env);
      if (a == kNoValue) return a;
      const Value& x = task_.values.get(a);
      if (x.kind == VKind::kInt && x.i == std::numeric_limits<int64_t>::min())
        return fail("integer overflow");
      ValueId n = negate(task_.values, a);
      return n == kNoValue ? fail("negation of a non-number") : n;
    }
    default: break;
  }
  if (e.kids.size() == 2) {
    ValueId a = eval(e.kids[0], env);
    if (a == kNoValue) return a;
    ValueId b = eval(e.kids[1], env);
    if (b == kNoValue) return b;
    if (binary_kind(e.kind)) return binary(e, a, b);
  }
  ValueId c = constant_value(task_, e);
  return c == kNoValue ? fail(std::string("cannot evaluate ") + ir::expr_kind_name(e.kind)) : c;
}

ValueId Evaluator::call(const ir::Expr& e, std::vector<ValueId>& env) {
  std::vector<ValueId> args;
  for (const auto& k : e.kids) {
    ValueId v = eval(k, env);
    if (v == kNoValue) return kNoValue;
    args.push_back(v);
  }
  const auto& sig = task_.module.builtins[e.ref];
  if (sig.kind == ir::BuiltinKind::kTest) {
    ValueId v = world_.test(ir::BuiltinId(e.ref), args);
    return v == kNoValue ? fail("test '" + sig.name + "' could not be evaluated") : v;
  }
  CallResult r = task_.call(ir::BuiltinId(e.ref), args, world_);
  if (!r.ok) return fail(sig.name + ": " + r.error);
  not_applicable_ = r.not_applicable && task_.values.get(r.value).elems.empty();
  if (!r.note.empty() && task_.values.get(r.value).elems.empty()) {
    std::string text = sig.name + "(";
    for (size_t i = 0; i < args.size(); ++i) text += (i ? ", " : "") + task_.print(args[i]);
    empty_note_ = text + ") returned nothing: " + r.note;
  }
  return r.value;
}

ValueId Evaluator::elements(const ir::Expr& e, std::vector<ValueId>& env, bool candidates) {
  std::vector<ValueId> elems;
  for (const auto& k : e.kids) {
    ValueId v = eval(k, env);
    if (v == kNoValue) return kNoValue;
    const Value& x = task_.values.get(v);
    if (!candidates) {
      elems.push_back(v);
    } else if (x.kind == VKind::kSeq || x.kind == VKind::kSet) {
      // A candidate list flattens sequences and sets and drops `nothing`.
      for (ValueId el : x.elems) {
        if (el != kNothing) elems.push_back(el);
      }
    } else if (v != kNothing) {
      elems.push_back(v);
    }
  }
  return candidates ? task_.values.seq(std::move(elems)) : task_.values.set(std::move(elems));
}

ValueId Evaluator::binary(const ir::Expr& e, ValueId a, ValueId b) {
  const ValueTable& vt = task_.values;
  switch (e.kind) {
    case ExprKind::kEq: return vt.boolean(vt.equal(a, b));
    case ExprKind::kNe: return vt.boolean(!vt.equal(a, b));
    case ExprKind::kLt:
    case ExprKind::kLe:
    case ExprKind::kGt:
    case ExprKind::kGe: {
      if (!vt.is_numeric(a) || !vt.is_numeric(b)) return fail("comparison of non-numbers");
      double p = vt.number(a), q = vt.number(b);
      bool r = e.kind == ExprKind::kLt   ? p < q
               : e.kind == ExprKind::kLe ? p <= q
               : e.kind == ExprKind::kGt ? p > q
                                         : p >= q;
      return vt.boolean(r);
    }
    case ExprKind::kIn:
    case ExprKind::kNotIn: {
      const Value& s = vt.get(b);
      bool found = false;
      for (ValueId x : s.elems) found = found || vt.equal(x, a);
      return vt.boolean(found == (e.kind == ExprKind::kIn));
    }
    case ExprKind::kUnion:
    case ExprKind::kDiff: {
      std::vector<ValueId> out;
      const auto& xs = vt.get(a).elems;
      const auto& ys = vt.get(b).elems;
      for (ValueId x : xs) {
        bool in_y = false;
        for (ValueId y : ys) in_y = in_y || y == x;
        if (e.kind == ExprKind::kUnion || !in_y) out.push_back(x);
      }
      if (e.kind == ExprKind::kUnion) out.insert(out.end(), ys.begin(), ys.end());
      return task_.values.set(std::move(out));
    }
    case ExprKind::kAdd:
    case ExprKind::kSub:
    case ExprKind::kMul:
    case ExprKind::kDiv: return arith(e, a, b);
    default: break;
  }
  return kNoValue;  // not reached: binary_kind(e.kind)
}

}  // namespace hpn::planner
