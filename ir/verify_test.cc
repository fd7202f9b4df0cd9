// Unit tests of the IR verifier: a small module compiled from text verifies
// clean, and each check the verifier makes is broken by hand, once, with the
// whole list of messages it then gives asserted.
#include "ir/verify.h"

#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "frontend/compile.h"

namespace hpn::ir {
namespace {

using Errors = std::vector<std::string>;

// Slots of Wash: $0 D, $1 Others, $2 X, $3 H (pattern), $4 Held, $5 Y, $6 Z.
// Clauses: 0 define Others, 1 exists X, 2 define Held (a comprehension over
// start), 3 pre 0, 4 pre 1 forall, 5 effect forall, 6 effect, 7 prim, 8 cost.
const char* const kDomain = R"(domain d
type Object
type Dish < Object
fluent Clean(o: Object): bool
fluent Marked(o: Object): bool
fluent Holding(): Object?

conflict Holding() = X, Clean(Y) when X != Y

operator Wash(D: Dish) achieves Clean(D) {
  define Others = objects(Object) - {D}
  exists X in Others
  define Held = { H for Holding() = H in start if H != nothing }
  pre 0: Holding() = nothing
  pre 1: forall Y in Others. Marked(Y)
  effect forall Z: Object. Marked(Z) = false
  effect Holding() = X
  prim wash(D, X)
  cost 2 + 1
}

operator Mark(O: Object) achieves Marked(O) {
  prim mark(O)
}
)";

const char* const kProblem = R"(problem p for d
object cup: Dish
object rock: Object
init Holding() = nothing
goal Clean(cup)
)";

class Verify : public ::testing::Test {
 protected:
  void SetUp() override {
    frontend::Compilation c("");
    bool ok = c.compile_text(kDomain, kProblem);
    std::string messages;
    for (const auto& d : c.diags().diagnostics()) messages += d.message + "\n";
    ASSERT_TRUE(ok) << messages;
    m_ = c.take_module();
    // The module as lowered is well formed: every test below breaks it once.
    ASSERT_EQ(verify_module(*m_), Errors{});
    ASSERT_EQ(wash().clauses.size(), 9u);
    ASSERT_EQ(wash().slots.size(), 7u);
  }

  Operator& wash() { return m_->operators[0]; }
  Clause& clause(size_t i) { return wash().clauses[i]; }
  Errors errors() const { return verify_module(*m_); }

  // A variable expression of `slot`, typed as the slot is.
  Expr var(uint32_t slot) {
    Expr e;
    e.kind = ExprKind::kVar;
    e.ref = slot;
    e.type = slot < wash().slots.size() ? wash().slots[slot].type : m_->types.unknown();
    return e;
  }
  Expr of_kind(ExprKind kind, uint32_t ref) {
    Expr e;
    e.kind = kind;
    e.ref = ref;
    e.type = m_->types.unknown();
    return e;
  }

  std::unique_ptr<Module> m_;
};

TEST_F(Verify, ExpressionTypeOutOfRange) {
  clause(8).expr.type = TypeRef(static_cast<uint32_t>(m_->types.size()));
  EXPECT_EQ(errors(), Errors{"operator Wash: expression type out of range"});
  // The last valid type is accepted.
  clause(8).expr.type = TypeRef(static_cast<uint32_t>(m_->types.size() - 1));
  EXPECT_EQ(errors(), Errors{});
}

TEST_F(Verify, ExpressionTypeCheckedInNestedExpressions) {
  // cost (2 + 1): the right operand's type.
  ASSERT_EQ(clause(8).expr.kids.size(), 2u);
  clause(8).expr.kids[1].type = TypeRef(9999);
  EXPECT_EQ(errors(), Errors{"operator Wash: expression type out of range"});
}

TEST_F(Verify, VariableSlotOutOfRange) {
  // prim wash(D, $7): Wash has 7 slots.
  clause(7).args[1] = var(7);
  EXPECT_EQ(errors(), Errors{"operator Wash: variable slot out of range"});
}

TEST_F(Verify, ClausesBindInOrder) {
  // `exists X in Others` before `define Others = ...` reads $1 before it is bound.
  std::swap(clause(0), clause(1));
  EXPECT_EQ(errors(), Errors{"operator Wash: slot $1 used before bound"});
}

TEST_F(Verify, TargetSeesOnlyParameters) {
  // achieves Clean(X): X is bound by a clause, after the target unifies.
  wash().target.args[0] = var(2);
  EXPECT_EQ(errors(), Errors{"operator Wash: slot $2 used before bound"});
  // With X among the parameters, it is bound for the target.
  wash().num_params = 3;
  EXPECT_EQ(errors(), Errors{});
}

TEST_F(Verify, ExistsBindsItsSlot) {
  // `exists` into slot 7 (out of range): X stays unbound for the effect and the primitive.
  clause(1).slot = SlotId(7);
  EXPECT_EQ(errors(),
            (Errors{"operator Wash: clause slot out of range", "operator Wash: slot $2 used before bound",
                    "operator Wash: slot $2 used before bound"}));
}

TEST_F(Verify, DefineSlotOutOfRange) {
  clause(2).slot = SlotId(100);  // Held: read by nothing else
  EXPECT_EQ(errors(), Errors{"operator Wash: clause slot out of range"});
}

TEST_F(Verify, QuantifierBindsOnlyItsLiteral) {
  // effect Holding() = Z: Z ($6) is bound inside `effect forall Z` alone.
  clause(6).lit.value = var(6);
  EXPECT_EQ(errors(), Errors{"operator Wash: slot $6 used before bound"});
}

TEST_F(Verify, PreForallDomainSeesOuterBindings) {
  // forall Y in Y. ...: the domain is read before Y is bound.
  clause(4).expr = var(5);
  EXPECT_EQ(errors(), Errors{"operator Wash: slot $5 used before bound"});
}

TEST_F(Verify, PreForallSlotOutOfRange) {
  clause(4).slot = SlotId(7);
  EXPECT_EQ(errors(), Errors{"operator Wash: quantifier slot out of range"});
}

TEST_F(Verify, EffectForallSlotOutOfRange) {
  clause(5).slot = SlotId(99);
  EXPECT_EQ(errors(), Errors{"operator Wash: quantifier slot out of range"});
}

TEST_F(Verify, ObjectIdOutOfRange) {
  // define Others = objects(Object) - {#2}: the problem has objects 0 and 1.
  Expr& set = clause(0).expr.kids[1];
  ASSERT_EQ(set.kind, ExprKind::kSetLit);
  set.kids[0] = of_kind(ExprKind::kObject, 2);
  EXPECT_EQ(errors(), Errors{"operator Wash: object id out of range"});
  set.kids[0].ref = 1;
  EXPECT_EQ(errors(), Errors{});
}

TEST_F(Verify, RegionIdOutOfRange) {
  // The problem has no world, so no region at all.
  clause(7).args[1] = of_kind(ExprKind::kRegion, 0);
  EXPECT_EQ(errors(), Errors{"operator Wash: region id out of range"});
}

TEST_F(Verify, BuiltinIdOutOfRange) {
  Expr call = of_kind(ExprKind::kCall, static_cast<uint32_t>(m_->builtins.size()));
  call.kids.push_back(var(0));
  clause(7).args[1] = call;
  EXPECT_EQ(errors(), Errors{"operator Wash: builtin id out of range"});
  // A call's arguments are checked too.
  clause(7).args[1].ref = 0;
  clause(7).args[1].kids[0] = var(2000);
  EXPECT_EQ(errors(), Errors{"operator Wash: variable slot out of range"});
}

TEST_F(Verify, TypeIdOutOfRange) {
  Expr& objects = clause(0).expr.kids[0];
  ASSERT_EQ(objects.kind, ExprKind::kObjects);
  objects.ref = static_cast<uint32_t>(m_->entity_types.size());
  EXPECT_EQ(errors(), Errors{"operator Wash: type id out of range"});
}

TEST_F(Verify, ComprehensionFluentOutOfRange) {
  ASSERT_EQ(clause(2).expr.kind, ExprKind::kCompr);
  clause(2).expr.ref = static_cast<uint32_t>(m_->fluents.size());
  EXPECT_EQ(errors(), Errors{"operator Wash: comprehension fluent out of range"});
}

TEST_F(Verify, ComprehensionParts) {
  // Holding() has no parameters: [elem, value, cond] or [elem, value].
  Expr& c = clause(2).expr;
  ASSERT_EQ(c.kids.size(), 3u);
  Expr extra = c.kids[0];
  c.kids.push_back(extra);
  EXPECT_EQ(errors(), Errors{"operator Wash: comprehension has the wrong number of parts"});
  c.kids.resize(2);  // without the condition: well formed
  EXPECT_EQ(errors(), Errors{});
  c.kids.resize(1);
  EXPECT_EQ(errors(), Errors{"operator Wash: comprehension has the wrong number of parts"});
}

TEST_F(Verify, PatternSlotOutOfRange) {
  // { H for Holding() = ?$7 in start if H != nothing }: H is then never bound.
  Expr& c = clause(2).expr;
  ASSERT_EQ(c.kids[1].kind, ExprKind::kBind);
  c.kids[1].ref = 7;
  EXPECT_EQ(errors(),
            (Errors{"operator Wash: pattern slot out of range", "operator Wash: slot $3 used before bound",
                    "operator Wash: slot $3 used before bound"}));
}

TEST_F(Verify, PatternVariableBoundOnlyInItsComprehension) {
  // prim wash(D, H): H ($3) is bound inside the comprehension alone.
  clause(7).args[1] = var(3);
  EXPECT_EQ(errors(), Errors{"operator Wash: slot $3 used before bound"});
}

TEST_F(Verify, LiteralFluentOutOfRange) {
  clause(3).lit.fluent = FluentId(static_cast<uint32_t>(m_->fluents.size()));
  EXPECT_EQ(errors(), Errors{"operator Wash: literal fluent out of range"});
}

TEST_F(Verify, LiteralArity) {
  // pre 0: Holding(D) = nothing; the extra argument is checked too.
  clause(3).lit.args.push_back(var(9));
  EXPECT_EQ(errors(), (Errors{"operator Wash: literal arity", "operator Wash: variable slot out of range"}));
}

TEST_F(Verify, EffectLiteralChecked) {
  clause(6).lit.args.push_back(var(0));
  EXPECT_EQ(errors(), Errors{"operator Wash: literal arity"});
}

TEST_F(Verify, LevelsStrictlyAscending) {
  ASSERT_EQ(wash().levels, (std::vector<uint32_t>{0, 1}));
  wash().levels = {1, 0};
  EXPECT_EQ(errors(), Errors{"operator Wash: levels not strictly ascending"});
  wash().levels = {0, 1, 1};
  EXPECT_EQ(errors(), Errors{"operator Wash: levels not strictly ascending"});
  wash().levels = {0, 2, 1, 0};
  EXPECT_EQ(errors(), (Errors{"operator Wash: levels not strictly ascending",
                              "operator Wash: levels not strictly ascending"}));
}

TEST_F(Verify, ComputedFluentTestOutOfRange) {
  // A stored fluent has no test (an invalid id), and needs none.
  ASSERT_FALSE(m_->fluents[0].test.valid());
  m_->fluents[0].computed = true;
  m_->fluents[0].test = BuiltinId(static_cast<uint32_t>(m_->builtins.size()));
  EXPECT_EQ(errors(), Errors{"fluent Clean: test out of range"});
  m_->fluents[0].test = BuiltinId(0);
  EXPECT_EQ(errors(), Errors{});
}

TEST_F(Verify, ConflictLiteralsAndWhen) {
  // Every slot of a conflict is bound; one past them is not a slot.
  Conflict& c = m_->conflicts[0];
  ASSERT_TRUE(c.has_when);
  ASSERT_EQ(c.slots.size(), 2u);
  c.lits[0].value.ref = 2;
  EXPECT_EQ(errors(), Errors{"conflict: variable slot out of range"});
  c.lits[0].value.ref = 1;
  c.when.kids[1].ref = 5;
  EXPECT_EQ(errors(), Errors{"conflict: variable slot out of range"});
  c.has_when = false;  // a `when` that is not there is not read
  EXPECT_EQ(errors(), Errors{});
  c.lits[1].fluent = FluentId(77);
  EXPECT_EQ(errors(), Errors{"conflict: literal fluent out of range"});
}

TEST_F(Verify, ProblemLiteralsAreGround) {
  m_->problem.goal[0].args[0] = var(0);
  EXPECT_EQ(errors(), Errors{"problem: variable slot out of range"});
  m_->problem.goal[0].args[0] = of_kind(ExprKind::kObject, 2);
  m_->problem.init[0].fluent = FluentId(3);
  EXPECT_EQ(errors(), (Errors{"problem: literal fluent out of range", "problem: object id out of range"}));
}

TEST_F(Verify, ErrorsNameTheirOperatorInOrder) {
  wash().levels = {2, 2};
  m_->operators[1].target.args[0] = var(1);  // Mark has one slot
  m_->fluents[2].computed = true;            // Holding, with no test
  EXPECT_EQ(errors(),
            (Errors{"fluent Holding: test out of range", "operator Wash: levels not strictly ascending",
                    "operator Mark: variable slot out of range"}));
}

}  // namespace
}  // namespace hpn::ir
