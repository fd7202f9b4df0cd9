// Unit tests of the expression evaluator (eval.h): every kind of expression
// it computes, the value of each, and each failure as kNoValue with the
// whole error text; constant_value on the constants of init and goal.
#include "planner/eval.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "planner/testing.h"

namespace hpn::planner {
namespace {

using ir::Expr;
using ir::ExprKind;

// Probe's slots: $0 A, $1 B, then each comprehension's pattern before its define.
const std::string kDomain = R"(domain d
type Object
type Dish < Object
fluent Clean(o: Object): bool
fluent Holding(): Object?
fluent Count(o: Object): int
fluent Done(a: Object, b: Object): bool

operator Probe(A: Object, B: Object) achieves Done(A, B) {
  define InStart = { X for Clean(X) in start }
  define InGoal = { X for Clean(X) in goal if X != A }
  define Held = { H for Holding() = H in start if H != nothing }
  define OfA = { N for Count(A) = N in start }
  define Big = { Y for Count(Y) = N in start if N > 3 }
  define Others = { B } + objects(Dish) - { A }
  prim probe(A, B)
}

operator Wipe(D: Dish) achieves Clean(D) { prim wipe(D) }
)";

const std::string kProblem = R"(problem p for d
object a, b: Object
object cup: Dish
init Clean(a), Clean(cup), Clean(b) = false, Holding() = cup, Count(a) = 3, Count(b) = 4, Count(cup) = 5
goal Done(a, b) and Clean(b) and Clean(cup)
)";

Expr make(ExprKind kind, std::vector<Expr> kids = {}) {
  Expr e;
  e.kind = kind;
  e.kids = std::move(kids);
  return e;
}
Expr integer(int64_t i) {
  Expr e = make(ExprKind::kInt);
  e.i = i;
  return e;
}
Expr real(double r) {
  Expr e = make(ExprKind::kReal);
  e.r = r;
  return e;
}
Expr boolean(bool b) {
  Expr e = make(ExprKind::kBool);
  e.i = b;
  return e;
}
Expr string(const std::string& s) {
  Expr e = make(ExprKind::kString);
  e.s = s;
  return e;
}
Expr with_ref(ExprKind kind, uint32_t ref, std::vector<Expr> kids = {}) {
  Expr e = make(kind, std::move(kids));
  e.ref = ref;
  return e;
}
Expr object(uint32_t o) { return with_ref(ExprKind::kObject, o); }  // 0 a, 1 b, 2 cup
Expr var(uint32_t slot) { return with_ref(ExprKind::kVar, slot); }
Expr nothing() { return make(ExprKind::kNothing); }
Expr bin(ExprKind kind, Expr a, Expr b) { return make(kind, {std::move(a), std::move(b)}); }

// A world whose built-ins answer: every test true, every function and
// suggester an empty sequence with `note`, or a failure for `refused`.
class AnsweringWorld : public SymbolicWorld {
 public:
  explicit AnsweringWorld(Task& task) : SymbolicWorld(task) {}
  ValueId test(ir::BuiltinId, const std::vector<ValueId>&) override { return kTrue; }
  CallResult call(ir::BuiltinId b, const std::vector<ValueId>& args) override {
    ++calls;
    if (b == refused) return CallResult{false, kNothing, "no such place"};
    CallResult r{true, task_.values.seq(answer), ""};
    r.note = note;
    seen = args;
    return r;
  }
  ir::BuiltinId refused;
  std::vector<ValueId> answer;
  std::string note;
  std::vector<ValueId> seen;
  int calls = 0;
};

class Eval : public ::testing::Test {
 protected:
  const ir::Operator& probe() const { return f.c.module().operators[0]; }
  const Expr& define(size_t i) const { return probe().clauses[i].expr; }
  ValueId obj(const std::string& name) { return f.loaded.obj(name); }

  // The value printed, or "error: " and why it failed (then eval returned kNoValue).
  std::string show(const Expr& e, const Goal* goal = nullptr, World* world = nullptr) {
    Evaluator ev(*f.task, world ? *world : f.world, goal);
    last = ev.eval(e, env);
    if (last == kNoValue) return "error: " + ev.error();
    EXPECT_EQ(ev.error(), "");
    return f.task->print(last);
  }
  VKind kind() const { return f.task->values.kind(last); }

  Fixture f{kDomain, kProblem};
  std::vector<ValueId> env = std::vector<ValueId>(probe().slots.size(), kNoValue);
  ValueId last = kNoValue;
};

TEST_F(Eval, Variables) {
  env[0] = obj("a");
  EXPECT_EQ(show(var(0)), "a");
  EXPECT_EQ(show(var(1)), "error: unbound variable");
  EXPECT_EQ(show(var(static_cast<uint32_t>(env.size()))), "error: unbound variable");
  EXPECT_EQ(show(with_ref(ExprKind::kBind, 0)), "error: pattern variable outside a pattern");
  Expr name = with_ref(ExprKind::kUnresolved, f.c.module().problem.objects[2].name.index());
  EXPECT_EQ(show(name), "error: name 'cup' is not in the problem");
}

TEST_F(Eval, Constants) {
  EXPECT_EQ(show(integer(-7)), "-7");
  EXPECT_EQ(kind(), VKind::kInt);
  EXPECT_EQ(show(real(2.5)), "2.5");
  EXPECT_EQ(kind(), VKind::kReal);
  EXPECT_EQ(show(boolean(true)), "true");
  EXPECT_EQ(last, kTrue);
  EXPECT_EQ(show(boolean(false)), "false");
  EXPECT_EQ(last, kFalse);
  EXPECT_EQ(show(string("dry")), "\"dry\"");
  EXPECT_EQ(show(nothing()), "nothing");
  EXPECT_EQ(last, kNothing);
  EXPECT_EQ(show(object(2)), "cup");
  EXPECT_EQ(last, obj("cup"));
}

TEST_F(Eval, StartGoalAndHome) {
  EXPECT_EQ(show(make(ExprKind::kStart)), "start");
  ValueId start = last;
  EXPECT_FALSE(f.task->values.is_flat_start(start));
  Evaluator flat(*f.task, f.world, nullptr, /*flat_start=*/true);
  ValueId flat_start = flat.eval(make(ExprKind::kStart), env);
  EXPECT_TRUE(f.task->values.is_flat_start(flat_start));
  EXPECT_NE(flat_start, start);
  EXPECT_EQ(show(make(ExprKind::kGoal)), "goal");
  EXPECT_EQ(kind(), VKind::kGoal);
  EXPECT_EQ(show(make(ExprKind::kHome)), "nothing");  // the symbolic world has no home pose
}

TEST_F(Eval, ObjectsAndSets) {
  Expr all = with_ref(ExprKind::kObjects, 0);  // type Object: subtypes included
  EXPECT_EQ(show(all), "{a, b, cup}");
  EXPECT_EQ(show(with_ref(ExprKind::kObjects, 1)), "{cup}");
  EXPECT_EQ(show(make(ExprKind::kSetLit, {object(2), object(0), object(2)})), "{a, cup}");
  EXPECT_EQ(show(make(ExprKind::kSetLit, {})), "{}");
  EXPECT_EQ(show(make(ExprKind::kSetLit, {object(0), var(1)})), "error: unbound variable");
  env[0] = obj("a");
  env[1] = obj("b");
  EXPECT_EQ(show(define(5)), "{b, cup}");  // {B} + objects(Dish) - {A}
  env[0] = obj("cup");
  EXPECT_EQ(show(define(5)), "{b}");
}

TEST_F(Eval, Candidates) {
  // Sets and sequences are flattened in order, `nothing` skipped, scalars kept.
  Expr c = make(ExprKind::kCandidates,
                {object(2), nothing(), make(ExprKind::kSetLit, {nothing(), object(1), object(0)})});
  EXPECT_EQ(show(c), "[cup, a, b]");
  EXPECT_EQ(kind(), VKind::kSeq);
  EXPECT_EQ(show(make(ExprKind::kCandidates, {nothing()})), "[]");
  EXPECT_EQ(show(make(ExprKind::kCandidates, {object(0), var(1)})), "error: unbound variable");
}

TEST_F(Eval, ComprehensionOverStart) {
  env[0] = obj("a");
  EXPECT_EQ(show(define(0)), "{a, cup}");  // Clean(b) is set, to false
  EXPECT_EQ(show(define(2)), "{cup}");     // Held
  EXPECT_EQ(show(define(3)), "{3}");       // Count(A) = N: A is bound and compared
  env[0] = obj("b");
  EXPECT_EQ(show(define(3)), "{4}");
  EXPECT_EQ(show(define(4)), "{b, cup}");  // Count(Y) = N if N > 3
  // The pattern's variables are unbound again afterwards.
  for (size_t s = 2; s < env.size(); ++s) EXPECT_EQ(env[s], kNoValue) << "slot " << s;
  // The condition filters: Holding() = nothing is not held.
  f.task->state.store.set(f.task->atoms.intern(f.c.module().problem.init[3].fluent, {}), kNothing);
  EXPECT_EQ(show(define(2)), "{}");
}

TEST_F(Eval, ComprehensionOverGoal) {
  Goal g = f.top();
  env[0] = obj("a");
  EXPECT_EQ(show(define(1), &g), "{b, cup}");
  env[0] = obj("cup");
  EXPECT_EQ(show(define(1), &g), "{b}");
  EXPECT_EQ(show(define(1)), "error: 'goal' is not available here");
  // A condition that cannot be evaluated fails the whole comprehension.
  env[0] = kNoValue;
  EXPECT_EQ(show(define(1), &g), "error: unbound variable");
}

TEST_F(Eval, ComprehensionPatternTypes) {
  // { X for Holding() = X in start } with X a Dish, then a Dish-typed pattern that rock fails.
  Expr held = define(2);
  held.kids.resize(2);  // no condition
  EXPECT_EQ(show(held), "{cup}");
  held.kids[1].type = f.c.module().operators[1].slots[0].type;  // Dish
  EXPECT_EQ(show(held), "{cup}");
  f.task->state.store.set(f.task->atoms.intern(f.c.module().problem.init[3].fluent, {}), obj("a"));
  EXPECT_EQ(show(held), "{}");
  // An element that cannot be evaluated fails it.
  held.kids[0] = var(1);
  held.kids[1].type = f.c.module().operators[0].slots[0].type;  // Object
  EXPECT_EQ(show(held), "error: unbound variable");
}

TEST_F(Eval, Arithmetic) {
  EXPECT_EQ(show(bin(ExprKind::kAdd, integer(2), integer(3))), "5");
  EXPECT_EQ(kind(), VKind::kInt);
  EXPECT_EQ(show(bin(ExprKind::kSub, integer(2), integer(5))), "-3");
  EXPECT_EQ(show(bin(ExprKind::kMul, integer(4), integer(-3))), "-12");
  EXPECT_EQ(kind(), VKind::kInt);
  EXPECT_EQ(show(bin(ExprKind::kDiv, integer(7), integer(2))), "3.5");
  EXPECT_EQ(show(bin(ExprKind::kDiv, integer(6), integer(3))), "2");
  EXPECT_EQ(kind(), VKind::kReal);  // division is always real
  EXPECT_EQ(show(bin(ExprKind::kAdd, integer(2), real(0.5))), "2.5");
  EXPECT_EQ(kind(), VKind::kReal);
  EXPECT_EQ(show(bin(ExprKind::kMul, real(1.5), integer(2))), "3");
  EXPECT_EQ(kind(), VKind::kReal);
  EXPECT_EQ(show(bin(ExprKind::kSub, real(1), real(0.25))), "0.75");
}

TEST_F(Eval, ArithmeticFailures) {
  const int64_t max = std::numeric_limits<int64_t>::max(), min = std::numeric_limits<int64_t>::min();
  EXPECT_EQ(show(bin(ExprKind::kAdd, integer(max), integer(1))), "error: integer overflow");
  EXPECT_EQ(show(bin(ExprKind::kSub, integer(min), integer(1))), "error: integer overflow");
  EXPECT_EQ(show(bin(ExprKind::kMul, integer(max), integer(2))), "error: integer overflow");
  EXPECT_EQ(show(bin(ExprKind::kAdd, integer(max), integer(0))), std::to_string(max));
  EXPECT_EQ(show(bin(ExprKind::kDiv, integer(1), integer(0))), "error: division by zero");
  EXPECT_EQ(show(bin(ExprKind::kDiv, real(0), real(0))), "error: division by zero");
  EXPECT_EQ(show(bin(ExprKind::kMul, real(1e308), integer(10))), "error: arithmetic result is not finite");
  EXPECT_EQ(show(bin(ExprKind::kAdd, real(1e308), real(1e308))), "error: arithmetic result is not finite");
  EXPECT_EQ(show(bin(ExprKind::kAdd, boolean(true), integer(1))), "error: arithmetic on a non-number");
  EXPECT_EQ(show(bin(ExprKind::kMul, integer(2), string("x"))), "error: arithmetic on a non-number");
  // The first operand's failure is the one reported; the second is not evaluated.
  EXPECT_EQ(show(bin(ExprKind::kAdd, var(1), bin(ExprKind::kDiv, integer(1), integer(0)))),
            "error: unbound variable");
  EXPECT_EQ(show(bin(ExprKind::kAdd, integer(1), bin(ExprKind::kDiv, integer(1), integer(0)))),
            "error: division by zero");
}

TEST_F(Eval, Negation) {
  EXPECT_EQ(show(make(ExprKind::kNeg, {integer(3)})), "-3");
  EXPECT_EQ(kind(), VKind::kInt);
  EXPECT_EQ(show(make(ExprKind::kNeg, {real(2.5)})), "-2.5");
  EXPECT_EQ(show(make(ExprKind::kNeg, {boolean(true)})), "error: negation of a non-number");
  EXPECT_EQ(show(make(ExprKind::kNeg, {var(1)})), "error: unbound variable");
  EXPECT_EQ(show(make(ExprKind::kNeg, {integer(std::numeric_limits<int64_t>::max())})),
            "-" + std::to_string(std::numeric_limits<int64_t>::max()));
}

// -x of the one int without a negation is an integer overflow, as x - 1 of
// the same int is (not "the negation of a non-number").
TEST_F(Eval, NegationOverflow) {
  const int64_t min = std::numeric_limits<int64_t>::min();
  EXPECT_EQ(show(bin(ExprKind::kSub, integer(min), integer(1))), "error: integer overflow");
  EXPECT_EQ(show(make(ExprKind::kNeg, {integer(min)})), "error: integer overflow");
}

TEST_F(Eval, Comparisons) {
  EXPECT_EQ(show(bin(ExprKind::kLt, integer(1), integer(2))), "true");
  EXPECT_EQ(show(bin(ExprKind::kLt, integer(2), integer(2))), "false");
  EXPECT_EQ(show(bin(ExprKind::kLe, integer(2), integer(2))), "true");
  EXPECT_EQ(show(bin(ExprKind::kLe, integer(3), integer(2))), "false");
  EXPECT_EQ(show(bin(ExprKind::kGt, integer(3), integer(3))), "false");
  EXPECT_EQ(show(bin(ExprKind::kGt, real(3.5), integer(3))), "true");
  EXPECT_EQ(show(bin(ExprKind::kGe, integer(3), real(3))), "true");
  EXPECT_EQ(show(bin(ExprKind::kGe, integer(2), real(3))), "false");
  EXPECT_EQ(show(bin(ExprKind::kLt, boolean(false), integer(1))), "error: comparison of non-numbers");
  EXPECT_EQ(show(bin(ExprKind::kGe, object(0), object(1))), "error: comparison of non-numbers");
  // Equality: numbers by value, everything else by identity.
  EXPECT_EQ(show(bin(ExprKind::kEq, integer(1), real(1))), "true");
  EXPECT_EQ(show(bin(ExprKind::kNe, integer(1), real(1))), "false");
  EXPECT_EQ(show(bin(ExprKind::kEq, object(0), object(0))), "true");
  EXPECT_EQ(show(bin(ExprKind::kNe, object(0), object(1))), "true");
  EXPECT_EQ(show(bin(ExprKind::kEq, string("x"), string("x"))), "true");
  EXPECT_EQ(show(bin(ExprKind::kEq, nothing(), boolean(false))), "false");
  EXPECT_EQ(show(bin(ExprKind::kEq, integer(1), var(1))), "error: unbound variable");
}

TEST_F(Eval, Membership) {
  Expr ab = make(ExprKind::kSetLit, {object(0), object(1)});
  EXPECT_EQ(show(bin(ExprKind::kIn, object(0), ab)), "true");
  EXPECT_EQ(show(bin(ExprKind::kIn, object(2), ab)), "false");
  EXPECT_EQ(show(bin(ExprKind::kNotIn, object(2), ab)), "true");
  EXPECT_EQ(show(bin(ExprKind::kNotIn, object(1), ab)), "false");
  EXPECT_EQ(show(bin(ExprKind::kIn, integer(1), make(ExprKind::kSetLit, {real(1)}))), "true");
  EXPECT_EQ(show(bin(ExprKind::kIn, object(0), make(ExprKind::kSetLit, {}))), "false");
}

TEST_F(Eval, UnionAndDifference) {
  Expr ab = make(ExprKind::kSetLit, {object(0), object(1)});
  Expr bc = make(ExprKind::kSetLit, {object(1), object(2)});
  EXPECT_EQ(show(bin(ExprKind::kUnion, ab, bc)), "{a, b, cup}");
  EXPECT_EQ(kind(), VKind::kSet);
  EXPECT_EQ(show(bin(ExprKind::kDiff, ab, bc)), "{a}");
  EXPECT_EQ(show(bin(ExprKind::kDiff, bc, ab)), "{cup}");
  EXPECT_EQ(show(bin(ExprKind::kDiff, ab, ab)), "{}");
  // A sequence's elements, as a set.
  Expr seq = make(ExprKind::kCandidates, {object(2), object(0)});
  EXPECT_EQ(show(bin(ExprKind::kUnion, seq, make(ExprKind::kSetLit, {}))), "{a, cup}");
}

TEST_F(Eval, LogicShortCircuits) {
  EXPECT_EQ(show(bin(ExprKind::kAnd, boolean(false), var(1))), "false");
  EXPECT_EQ(show(bin(ExprKind::kOr, boolean(true), var(1))), "true");
  EXPECT_EQ(show(bin(ExprKind::kAnd, boolean(true), var(1))), "error: unbound variable");
  EXPECT_EQ(show(bin(ExprKind::kOr, boolean(false), var(1))), "error: unbound variable");
  EXPECT_EQ(show(bin(ExprKind::kAnd, var(1), boolean(false))), "error: unbound variable");
  EXPECT_EQ(show(bin(ExprKind::kAnd, boolean(true), boolean(false))), "false");
  EXPECT_EQ(show(bin(ExprKind::kAnd, boolean(true), boolean(true))), "true");
  EXPECT_EQ(show(bin(ExprKind::kOr, boolean(false), boolean(true))), "true");
  EXPECT_EQ(show(bin(ExprKind::kOr, boolean(false), boolean(false))), "false");
  EXPECT_EQ(show(make(ExprKind::kNot, {boolean(false)})), "true");
  EXPECT_EQ(show(make(ExprKind::kNot, {boolean(true)})), "false");
  EXPECT_EQ(show(make(ExprKind::kNot, {var(1)})), "error: unbound variable");
}

TEST_F(Eval, WhatCannotBeEvaluated) {
  EXPECT_EQ(show(make(ExprKind::kEq, {integer(1)})), "error: cannot evaluate ==");
  EXPECT_EQ(show(make(ExprKind::kAdd, {integer(1), integer(2), integer(3)})), "error: cannot evaluate +");
}

TEST_F(Eval, BuiltinsInTheSymbolicWorld) {
  Expr test = with_ref(ExprKind::kCall, f.loaded.builtin("in_region").index(), {object(0), object(1)});
  EXPECT_EQ(show(test), "error: test 'in_region' could not be evaluated");
  Expr fn =
      with_ref(ExprKind::kCall, f.loaded.builtin("location").index(), {object(0), make(ExprKind::kStart)});
  EXPECT_EQ(show(fn), "error: location: built-ins need a problem with a world");
  // An argument's failure comes first, and the world is not asked.
  fn.kids[0] = var(1);
  EXPECT_EQ(show(fn), "error: unbound variable");
}

TEST_F(Eval, BuiltinsAnswered) {
  AnsweringWorld world(*f.task);
  world.refused = f.loaded.builtin("location");
  const ir::BuiltinId parking = f.loaded.builtin("suggest_parking");
  Expr test = with_ref(ExprKind::kCall, f.loaded.builtin("in_region").index(), {object(0), object(1)});
  EXPECT_EQ(show(test, nullptr, &world), "true");
  Expr fn = with_ref(ExprKind::kCall, world.refused.index(), {object(0), make(ExprKind::kStart)});
  EXPECT_EQ(show(fn, nullptr, &world), "error: location: no such place");

  Expr suggest = with_ref(ExprKind::kCall, parking.index(),
                          {object(0), make(ExprKind::kSetLit, {object(1)}), make(ExprKind::kStart)});
  world.note = "no room left";
  const int before = world.calls;
  Evaluator ev(*f.task, world, nullptr);
  EXPECT_EQ(f.task->print(ev.eval(suggest, env)), "[]");
  EXPECT_EQ(ev.empty_note(), "suggest_parking(a, {b}, start) returned nothing: no room left");
  EXPECT_EQ(world.seen,
            (std::vector<ValueId>{obj("a"), f.task->values.set({obj("b")}), f.task->values.state(false)}));
  // Memoised: the same call at the same world version does not ask again.
  EXPECT_EQ(world.calls, before + 1);
  ev.eval(suggest, env);
  EXPECT_EQ(world.calls, before + 1);

  // An answer that is not empty leaves no note; neither does an empty one without a reason.
  Evaluator ev2(*f.task, world, nullptr);
  world.answer = {obj("cup")};
  suggest.kids[0] = object(1);
  EXPECT_EQ(f.task->print(ev2.eval(suggest, env)), "[cup]");
  EXPECT_EQ(ev2.empty_note(), "");
  world.answer = {};
  world.note = "";
  suggest.kids[0] = object(2);
  EXPECT_EQ(f.task->print(ev2.eval(suggest, env)), "[]");
  EXPECT_EQ(ev2.empty_note(), "");
}

TEST_F(Eval, ConstantValue) {
  Task& t = *f.task;
  EXPECT_EQ(constant_value(t, boolean(true)), kTrue);
  EXPECT_EQ(constant_value(t, boolean(false)), kFalse);
  EXPECT_EQ(t.print(constant_value(t, integer(42))), "42");
  EXPECT_EQ(t.print(constant_value(t, real(0.5))), "0.5");
  EXPECT_EQ(t.print(constant_value(t, string("s"))), "\"s\"");
  EXPECT_EQ(constant_value(t, nothing()), kNothing);
  EXPECT_EQ(constant_value(t, object(1)), obj("b"));
  EXPECT_EQ(t.print(constant_value(t, make(ExprKind::kNeg, {integer(4)}))), "-4");
  EXPECT_EQ(t.print(constant_value(t, make(ExprKind::kNeg, {real(0.25)}))), "-0.25");
  EXPECT_EQ(t.print(constant_value(t, make(ExprKind::kSetLit, {object(2), object(0), integer(1)}))),
            "{a, cup, 1}");
  // What is not a constant.
  EXPECT_EQ(constant_value(t, var(0)), kNoValue);
  EXPECT_EQ(constant_value(t, make(ExprKind::kStart)), kNoValue);
  EXPECT_EQ(constant_value(t, make(ExprKind::kSetLit, {object(0), var(0)})), kNoValue);
  EXPECT_EQ(constant_value(t, make(ExprKind::kNeg, {var(0)})), kNoValue);
  EXPECT_EQ(constant_value(t, make(ExprKind::kNeg, {boolean(true)})), kNoValue);
  EXPECT_EQ(constant_value(t, make(ExprKind::kNeg, {integer(std::numeric_limits<int64_t>::min())})),
            kNoValue);
  EXPECT_EQ(constant_value(t, bin(ExprKind::kAdd, integer(1), integer(2))), kNoValue);
}

}  // namespace
}  // namespace hpn::planner
