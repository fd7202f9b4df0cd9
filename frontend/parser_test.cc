// Unit tests of the parser: structure, precedence, comprehensions, problems,
// nesting limits and recovery.
#include "frontend/parser.h"

#include <gtest/gtest.h>

namespace hpn::frontend {
namespace {

struct Parsed {
  SourceManager sm;
  DiagEngine diags;
  ast::File file;
  std::string messages() const {
    std::string s;
    for (const auto& d : diags.diagnostics()) s += d.message + "\n";
    return s;
  }
};

std::unique_ptr<Parsed> run(const std::string& text) {
  auto p = std::make_unique<Parsed>();
  uint32_t f = p->sm.add("t.hpn", text);
  p->file = parse_file(p->sm, f, p->diags);
  return p;
}

const char* kDomain = R"(domain wash
type Object
type Dish < Object
fluent Holding(): Object?
fluent In(o: Object, r: region): bool = test in_region
conflict Holding() = O, In(O, R) = true
operator Pick(O: Object)
  achieves Holding() = O
{
  define Ts = { T for ClearX(T, X) = true in goal if O not in X }
  exists L in { location(O, start), suggest_parking(O, Ts, start) }
  pre 0: Holding() = nothing
  pre 1: forall D in objects(Dish). In(D, L) = false
  effect forall R: region. In(O, R) = false
  prim pick(O, L)
  cost 1
}
operator Release achieves Holding() = nothing { prim none }
)";

TEST(Parser, DomainStructure) {
  auto p = run(kDomain);
  ASSERT_FALSE(p->diags.has_errors()) << p->messages();
  const ast::Domain& d = p->file.domain;
  EXPECT_EQ(d.name, "wash");
  ASSERT_EQ(d.types.size(), 2u);
  EXPECT_EQ(d.types[1].parent, "Object");
  ASSERT_EQ(d.fluents.size(), 2u);
  EXPECT_EQ(d.fluents[1].test, "in_region");
  EXPECT_EQ(d.fluents[0].value.kind, ast::TypeExpr::kOptional);
  ASSERT_EQ(d.conflicts.size(), 1u);
  ASSERT_EQ(d.operators.size(), 2u);
  const auto& pick = d.operators[0];
  ASSERT_EQ(pick.clauses.size(), 7u);
  EXPECT_EQ(pick.clauses[0].expr->kind, ast::ExprKind::kCompr);
  EXPECT_EQ(pick.clauses[1].expr->kind, ast::ExprKind::kCandidates);
  EXPECT_EQ(pick.clauses[3].level, 1);
  EXPECT_TRUE(pick.clauses[3].forall);
  EXPECT_TRUE(pick.clauses[4].forall);
  EXPECT_EQ(pick.clauses[5].prim, "pick");
  EXPECT_TRUE(d.operators[1].params.empty());
  EXPECT_TRUE(d.operators[1].clauses[0].prim.empty());  // prim none
}

TEST(Parser, Precedence) {
  auto p = run("domain t\noperator A achieves F() { define X = not a or b and c in S + T * 2 }");
  ASSERT_FALSE(p->diags.has_errors()) << p->messages();
  const ast::Expr& e = *p->file.domain.operators[0].clauses[0].expr;
  // or(not a, and(b, in(c, +(S, *(T, 2)))))
  ASSERT_EQ(e.kind, ast::ExprKind::kBinary);
  EXPECT_EQ(e.bin, ast::BinOp::kOr);
  EXPECT_EQ(e.kids[0]->kind, ast::ExprKind::kUnary);
  const ast::Expr& a = *e.kids[1];
  EXPECT_EQ(a.bin, ast::BinOp::kAnd);
  EXPECT_EQ(a.kids[1]->bin, ast::BinOp::kIn);
  EXPECT_EQ(a.kids[1]->kids[1]->bin, ast::BinOp::kAdd);
  EXPECT_EQ(a.kids[1]->kids[1]->kids[1]->bin, ast::BinOp::kMul);
}

TEST(Parser, NotIn) {
  auto p = run("domain t\noperator A achieves F() { define X = a not in S }");
  ASSERT_FALSE(p->diags.has_errors());
  EXPECT_EQ(p->file.domain.operators[0].clauses[0].expr->bin, ast::BinOp::kNotIn);
}

TEST(Parser, Problem) {
  auto p = run(R"(problem one for wash
object a, b: Object
world {
  workspace rect(0, 0, 10, 6)
  robot box(0.5, 0.5) at (1, 1)
  home (1, 1, 0.5)
  region storage = polygon((8, 4), (9.5, 4), (9.5, 5.5))
  obstacle rect(5, 0, 5.2, 2)
  body a box(0.4, 0.4) at (-2, 3)
}
init Holding() = nothing, Clean(b) and Clean(a) = false
goal In(a, storage) and Clean(a)
)");
  ASSERT_FALSE(p->diags.has_errors()) << p->messages();
  const ast::Problem& pr = p->file.problem;
  EXPECT_EQ(pr.domain, "wash");
  ASSERT_EQ(pr.objects.size(), 1u);
  EXPECT_EQ(pr.objects[0].names.size(), 2u);
  ASSERT_EQ(pr.world.size(), 6u);
  EXPECT_EQ(pr.world[3].shape.points.size(), 3u);
  EXPECT_DOUBLE_EQ(pr.world[5].pose.x.value, -2);
  EXPECT_DOUBLE_EQ(pr.world[2].pose.theta.value, 0.5);
  EXPECT_EQ(pr.init.size(), 3u);
  EXPECT_EQ(pr.goal.size(), 2u);
}

// A reserved word among object names is reported once, at the word; the other
// names of the statement are kept (no cascade of unknown names after it).
TEST(Parser, ReservedObjectNameKeepsTheOthers) {
  auto p = run("problem one for wash\nobject in, a: Room\nobject pre: Room\nobject b: Room\ngoal F(a)\n");
  EXPECT_EQ(p->messages(),
            "'in' is a reserved word and cannot be used as a name\n"
            "'pre' is a reserved word and cannot be used as a name\n");
  ASSERT_EQ(p->diags.diagnostics().size(), 2u);
  EXPECT_EQ(p->diags.diagnostics()[0].loc.offset, 28u);  // the word 'in'
  const ast::Problem& pr = p->file.problem;
  ASSERT_EQ(pr.objects.size(), 3u);
  ASSERT_EQ(pr.objects[0].names.size(), 1u);
  EXPECT_EQ(pr.objects[0].names[0].first, "a");
  EXPECT_EQ(pr.objects[0].type.name, "Room");
  EXPECT_TRUE(pr.objects[1].names.empty());
  EXPECT_EQ(pr.objects[2].names[0].first, "b");
  EXPECT_EQ(pr.goal.size(), 1u);
}

TEST(Parser, NestingLimitIsADiagnostic) {
  std::string deep = "domain t\noperator A achieves F() { define X = " + std::string(200000, '(') + "1" +
                     std::string(200000, ')') + " }";
  auto p = run(deep);
  EXPECT_EQ(p->messages(), "nesting is deeper than 256 levels\n");
  auto ok = run("domain t\noperator A achieves F() { define X = " + std::string(200, '(') + "1" +
                std::string(200, ')') + " }");
  EXPECT_FALSE(ok->diags.has_errors());
  auto nots = run("domain t\noperator A achieves F() { define X = " + std::string(4000, '-') + "1 }");
  EXPECT_EQ(nots->messages(), "nesting is deeper than 256 levels\n");
}

TEST(Parser, RecoversAndReportsEachError) {
  auto p = run(R"(domain t
type
fluent F(): bool
operator A achieves F() {
  pre 0 F()
  prim a(
  cost 1
}
operator B achieves F() { pre: F() }
)");
  EXPECT_EQ(p->diags.error_count(), 3) << p->messages();
  EXPECT_EQ(p->file.domain.operators.size(), 2u);
  EXPECT_EQ(p->file.domain.fluents.size(), 1u);
}

TEST(Parser, UnclosedAndEmpty) {
  EXPECT_EQ(run("domain t\noperator A achieves F() {\n pre: F()\n")->messages(), "'{' is never closed\n");
  EXPECT_EQ(run("")->messages(), "empty file: expected 'domain NAME' or 'problem NAME for DOMAIN'\n");
  EXPECT_EQ(run("domain goal")->messages(), "'goal' is a reserved word and cannot be used as a name\n");
}

}  // namespace
}  // namespace hpn::frontend
