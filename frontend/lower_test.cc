// Unit tests of lowering: name resolution, type checking, IR shape, problems.
#include "frontend/lower.h"

#include <gtest/gtest.h>

#include "frontend/compile.h"
#include "frontend/lint.h"
#include "ir/dump.h"
#include "ir/verify.h"

namespace hpn::frontend {
namespace {

struct Result {
  std::unique_ptr<Compilation> c = std::make_unique<Compilation>("");
  bool ok = false;
  std::string messages() const {
    std::string s;
    for (const auto& d : c->diags().diagnostics()) s += d.message + "\n";
    return s;
  }
};

Result compile(const std::string& domain, const std::string& problem = "", bool lint = false) {
  Result r;
  r.ok = r.c->compile_text(domain, problem);
  if (r.ok && lint) lint_module(r.c->module(), r.c->diags());
  r.c->diags().sort();
  return r;
}

const std::string kHeader =
    "domain d\ntype Object\ntype Dish < Object\nfluent Holding(): Object?\n"
    "fluent Clean(o: Object): bool\nfluent In(o: Object, r: region): bool = test in_region\n";

TEST(Lower, WellFormedDomainVerifies) {
  auto r = compile(kHeader + R"(
operator Pick(O: Object) achieves Holding() = O {
  exists L in { location(O, start), suggest_parking(O, {}, start) }
  pre 0: Holding() = nothing
  pre 1: In(O, L)
  effect forall R: region. In(O, R) = false
  prim pick(O, L, nothing)
}
)",
                   "problem p for d\nobject a: Object\nworld {\n workspace rect(0, 0, 2, 2)\n robot box(0.2, "
                   "0.2) at (1, 1)\n}\ninit Holding() = nothing\ngoal Clean(a)\n");
  // `nothing` is not a path: that is the one error (a world executes registered primitives).
  EXPECT_EQ(r.messages(), "argument 3 ('p') of 'pick': expected path, found nothing\n");
}

TEST(Lower, AUnionOfSiblingTypesHoldsTheirParent) {
  auto r = compile(kHeader + R"(
type Cup < Object
type Pot < Dish
operator Wash(O: Dish) achieves Clean(O) {
  define Mixed = objects(Pot) + objects(Cup)
  define Dishes = objects(Pot) + objects(Dish)
  prim scrub(O)
}
)");
  ASSERT_TRUE(r.ok) << r.messages();
  const ir::Operator& o = r.c->module().operators[0];
  EXPECT_EQ(r.c->module().type_name(o.slots[1].type), "set<Object>");
  EXPECT_EQ(r.c->module().type_name(o.slots[2].type), "set<Dish>");
}

TEST(Lower, SlotsAndLevels) {
  auto r = compile(kHeader + R"(
operator Wash(O: Dish) achieves Clean(O) {
  define Others = objects(Object) - {O}
  exists X in Others
  pre 2: Clean(X)
  pre 0: Holding() = nothing
  prim scrub(O, X)
}
)");
  ASSERT_TRUE(r.ok) << r.messages();
  const ir::Module& m = r.c->module();
  const ir::Operator& o = m.operators[0];
  EXPECT_EQ(o.num_params, 1u);
  ASSERT_EQ(o.slots.size(), 3u);
  EXPECT_EQ(m.type_name(o.slots[1].type), "set<Object>");
  EXPECT_EQ(m.type_name(o.slots[2].type), "Object");
  EXPECT_EQ(o.levels, (std::vector<uint32_t>{0, 2}));
  EXPECT_TRUE(ir::verify_module(m).empty());
}

TEST(Lower, NamesAndSuggestions) {
  auto r = compile(
      kHeader + "operator A(O: Object) achieves Clean(O) {\n pre: Holdng() = nothing\n pre: Clean(Q)\n}\n");
  EXPECT_EQ(r.messages(),
            "unknown fluent 'Holdng'; did you mean 'Holding'?\n"
            "unbound variable 'Q'\n");
}

TEST(Lower, DeferredNamesNeedTheProblem) {
  std::string dom =
      kHeader + "operator W(O: Object) achieves Clean(O) {\n pre: In(O, washer)\n prim wash(O)\n}\n";
  EXPECT_TRUE(compile(dom).ok);  // `washer` will come from a problem
  auto bad = compile(dom,
                     "problem p for d\nobject a: Object\nworld {\n workspace rect(0,0,1,1)\n region washers "
                     "= rect(0,0,1,1)\n}\ninit Holding() = nothing\ngoal Clean(a)\n");
  EXPECT_EQ(bad.messages(),
            "unknown name 'washer': not a variable, object or region; did you mean 'washers'?\n");
  auto clash = compile(dom,
                       "problem p for d\nobject a: Object\nworld {\n workspace rect(0,0,1,1)\n region wash = "
                       "rect(0,0,1,1)\n}\ninit Holding() = nothing\ngoal Clean(a)\n");
  EXPECT_NE(clash.messages().find("'wash' is already declared as a built-in of the stdlib\n"),
            std::string::npos);
  auto good = compile(dom,
                      "problem p for d\nobject a: Object\nworld {\n workspace rect(0,0,1,1)\n region washer "
                      "= rect(0,0,1,1)\n}\ninit Holding() = nothing\ngoal Clean(a)\n");
  EXPECT_TRUE(good.ok) << good.messages();
}

TEST(Lower, Subtypes) {
  auto r = compile(
      kHeader +
      "fluent DishClean(d: Dish): bool\noperator A(O: Object) achieves Clean(O) {\n pre: DishClean(O)\n}\n"
      "operator B(D: Dish) achieves DishClean(D) {\n pre: Clean(D)\n}\n");
  EXPECT_EQ(r.messages(), "argument 1 ('d') of 'DishClean': expected Dish, found Object\n");
}

TEST(Lower, TargetMustHoldEveryParameter) {
  auto r = compile(kHeader + "operator A(O: Object, P: Object) achieves Clean(O) {\n}\n");
  EXPECT_EQ(r.messages(), "parameter 'P' does not occur in the target of operator 'A'\n");
}

TEST(Lower, ProblemChecks) {
  std::string dom =
      "domain d\ntype Object\nfluent Holding(): Object?\nfluent Clean(o: Object): bool\n"
      "conflict Holding() = O, Clean(O)\n";
  auto un = compile(dom, "problem p for d\nobject a: Object\ngoal Clean(a)\n");
  EXPECT_EQ(un.messages(), "stored fluent 'Holding' of type Object? is never set in init\n");
  auto inc = compile(
      dom, "problem p for d\nobject a: Object\ninit Holding() = nothing\ngoal Clean(a) and Holding() = a\n");
  EXPECT_EQ(
      inc.messages(),
      "the goal is inconsistent: Holding() = a and Clean(a) = true match the conflict declared at line 5\n");
  auto mismatch = compile(dom, "problem p for e\ninit Holding() = nothing\n");
  EXPECT_EQ(mismatch.messages(), "problem 'p' is for domain 'e', but the domain file declares 'd'\n");
  auto twice = compile(dom, "problem p for d\nobject a: Object\ninit Holding() = nothing, Holding() = a\n");
  EXPECT_EQ(twice.messages(), "init sets Holding() twice, to nothing and to a\n");
}

// Blocks declared first: an object of an unknown type must not take it.
const std::string kRooms =
    "domain d\ntype Block\ntype Room\nfluent On(a: Block, b: Block): bool\nfluent In(b: Block, r: Room): "
    "bool\n"
    "fluent Holding(): Block?\nfluent Light(r: Room): int\n";

TEST(Lower, UnknownObjectTypeDoesNotCascade) {
  auto r = compile(kRooms,
                   "problem p for d\nobject a: Block\nobject k: Rom\ninit Holding() = nothing, Light(k) = 1\n"
                   "goal In(a, k)\n");
  EXPECT_EQ(r.messages(), "unknown type 'Rom'; did you mean 'Room'?\n");
}

TEST(Lower, UnknownNamesInTheDomainDoNotCascade) {
  // A type below an unknown parent fits anywhere; an unknown fluent's
  // arguments still use (target) or bind (conflict) their variables.
  auto r = compile(
      "domain d\ntype Object\ntype Dish < Objec\ntype Plate < Dish\nfluent Clean(o: Object): bool\n"
      "fluent Holding(r: Robt): Object?\nconflict Holdin() = O, Clean(O)\n"
      "operator W(P: Plate) achieves Clean(P) {\n pre: Clean(P) = false\n}\n"
      "operator D(O: Object) achieves Dryy(O) {\n pre: Clean(O)\n}\n",
      "problem p for d\nobject a: Object\ngoal Clean(a)\n");
  EXPECT_EQ(r.messages(),
            "unknown type 'Objec'; did you mean 'Object'?\n"
            "unknown type 'Robt'\n"
            "unknown fluent 'Holdin'; did you mean 'Holding'?\n"
            "unknown fluent 'Dryy'\n");
}

TEST(Lower, UnknownNamesInTheProblemDoNotCascade) {
  std::string obj = "problem p for d\nobject a, b: Block\nobject r: Room\n";
  auto names = compile(
      kRooms, obj + "init Holding() = c, Holding() = a, Light(r) = 1\ngoal On(c, a) and not On(x, a)\n");
  EXPECT_EQ(names.messages(),
            "init and goal must be made of constants; 'c' is not an object, region or value\n"
            "init and goal must be made of constants; 'c' is not an object, region or value\n"
            "init and goal must be made of constants; 'x' is not an object, region or value\n");
  // Init names Light wrongly, so what it sets is not known: no E0501.
  auto fluent = compile(kRooms, obj + "init Holding() = nothing, Lght(r) = 1\n");
  EXPECT_EQ(fluent.messages(), "unknown fluent 'Lght'; did you mean 'Light'?\n");
  auto arity = compile(kRooms, obj + "init Holding(a) = nothing, Light(r) = 1\n");
  EXPECT_EQ(arity.messages(), "fluent 'Holding' takes 0 arguments, but 1 was given\n");
}

TEST(Lower, NothingToInitialiseWithoutObjects) {
  std::string dom = kRooms + "type Dish < Block\nfluent Dirt(r: region): int\n";
  // No Room and no region: Light and Dirt have no atoms.
  auto none = compile(dom, "problem p for d\nobject a: Block\ninit Holding() = nothing\n");
  EXPECT_TRUE(none.ok) << none.messages();
  // Objects of a subtype are objects of the type; a region gives Dirt atoms.
  auto some =
      compile(dom,
              "problem p for d\nobject a: Dish\nobject r: Room\nworld {\n workspace rect(0, 0, 1, 1)\n "
              "region w = rect(0, 0, 1, 1)\n}\n");
  EXPECT_EQ(some.messages(),
            "stored fluent 'Holding' of type Block? is never set in init\n"
            "stored fluent 'Light' of type int is never set in init\n"
            "stored fluent 'Dirt' of type int is never set in init\n");
}

TEST(Lower, LintWarnings) {
  auto r = compile(kHeader + R"(
fluent Ready(o: Object): bool
operator A(O: Object) achieves Clean(O) {
  define Unused = 1
  pre 0: Ready(O)
  pre 3: Holding() = nothing
  pre 3: Holding() = O
  prim a(O)
}
)",
                   "", true);
  EXPECT_EQ(r.messages(),
            "variable 'Unused' is never used\n"
            "fluent 'Ready' is needed by a precondition of operator 'A', but no operator achieves it; it "
            "must hold in init\n"
            "precondition level 3 follows level 0 with no level between\n"
            "fluent 'Holding' is needed by a precondition of operator 'A', but no operator achieves it; it "
            "must hold in init\n"
            "preconditions of operator 'A' contradict each other: Holding() = nothing and Holding() = O\n");
}

TEST(Lower, LintLeavesInitToTheProblems) {
  std::string dom =
      kHeader +
      "fluent Ready(o: Object): bool\noperator A(O: Object) achieves Clean(O) {\n pre: Ready(O)\n}\n";
  auto alone = compile(dom, "", true);
  EXPECT_EQ(
      alone.messages(),
      "fluent 'Ready' is needed by a precondition of operator 'A', but no operator achieves it; it must "
      "hold in init\n");
  // `hpn lint domain.hpn problem.hpn`: the problem's lint decides, from its init.
  Result before = compile(dom);
  ASSERT_TRUE(before.ok);
  lint_module(before.c->module(), before.c->diags(), {.problems_follow = true});
  EXPECT_EQ(before.messages(), "");
  auto sets = compile(
      dom, "problem p for d\nobject a: Object\ninit Holding() = nothing, Ready(a)\ngoal Clean(a)\n", true);
  EXPECT_EQ(sets.messages().find("Ready"), std::string::npos) << sets.messages();
  auto unset =
      compile(dom, "problem p for d\nobject a: Object\ninit Holding() = nothing\ngoal Clean(a)\n", true);
  EXPECT_NE(
      unset.messages().find("fluent 'Ready' is needed by a precondition of operator 'A', but no operator "
                            "achieves it and init never sets it\n"),
      std::string::npos)
      << unset.messages();
}

TEST(Lower, DumpIsStable) {
  std::string dom = kHeader +
                    "operator A(O: Object) achieves Clean(O) {\n define S = { X for Clean(X) in start }\n "
                    "pre: Clean(O) = false\n prim a(O, S)\n}\n";
  auto a = compile(dom), b = compile(dom);
  ASSERT_TRUE(a.ok);
  EXPECT_EQ(ir::dump_module(a.c->module()), ir::dump_module(b.c->module()));
  EXPECT_NE(ir::dump_module(a.c->module()).find("define $2 = {X for Clean(?X) = true in start}"),
            std::string::npos);
}

}  // namespace
}  // namespace hpn::frontend
