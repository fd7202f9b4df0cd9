// Unit tests of the conflict checker (conflicts.h): the built-in rule (one
// atom, two values), declared conflicts of two literals and of more, with
// and without `when` (the X != Y shortcut and the evaluator), constants and
// computed arguments, both orders of a pair, matching anchored on the fresh
// literals only, the explanation, and the memo past its dense range.
#include "planner/conflicts.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "planner/testing.h"

namespace hpn::planner {
namespace {

const std::string kDomain = R"(domain d
type Object
type Dish < Object
fluent On(o: Object, p: Object): bool
fluent OnTable(o: Object): bool
fluent Holding(): Object?
fluent Count(o: Object): int
fluent Limit(o: Object): int
fluent Clean(o: Object): bool
fluent P(o: Object): bool
fluent Q(o: Object): bool
fluent R(o: Object): bool

conflict On(B, X), OnTable(B)
conflict On(B, X), On(B, Y) when X != Y
conflict Count(X) = N, Clean(X) when N > 5 and X != cup
conflict Count(X) = N, Limit(X) = N + 1
conflict Holding() = cup, OnTable(cup)
conflict P(X), Q(X), R(X)
)";

const std::string kProblem = R"(problem p for d
object a, b: Object
object cup: Dish
init Holding() = nothing, Count(a) = 0, Limit(a) = 0
goal Clean(a)
)";

class Conflicts : public ::testing::Test {
 protected:
  uint64_t lit(const std::string& fl, const std::vector<std::string>& args, ValueId value = kTrue) {
    return f.lit(fl, args, value).packed();
  }
  uint64_t num(const std::string& fl, const std::string& arg, int64_t n) {
    return lit(fl, {arg}, f.task->values.integer(n));
  }
  // "consistent", or the explanation of the conflict found. With fresh
  // literals, as the search asks (without an explanation): "conflict".
  std::string check(const std::vector<uint64_t>& lits, const std::vector<uint64_t>* fresh = nullptr) {
    if (fresh) {
      std::vector<uint64_t> sorted = *fresh;
      std::sort(sorted.begin(), sorted.end());
      return checker.inconsistent(Goal(lits), &sorted, nullptr) ? "conflict" : "consistent";
    }
    std::string why;
    bool bad = checker.inconsistent(Goal(lits), nullptr, &why);
    // The answer does not depend on whether an explanation is asked for.
    EXPECT_EQ(checker.inconsistent(Goal(lits), nullptr, nullptr), bad);
    if (!bad) {
      EXPECT_EQ(why, "");
      return "consistent";
    }
    return why;
  }

  Fixture f{kDomain, kProblem};
  ConflictChecker checker{*f.task, f.world};
};

TEST_F(Conflicts, OneAtomTwoValues) {
  uint64_t ha = lit("Holding", {}, f.loaded.obj("a")), hb = lit("Holding", {}, f.loaded.obj("b"));
  EXPECT_EQ(check({ha, hb}), "Holding() = a and Holding() = b cannot both hold");
  // Whatever is fresh: the built-in rule looks at the whole goal.
  std::vector<uint64_t> none;
  std::string why;
  EXPECT_TRUE(checker.inconsistent(Goal({ha, hb, lit("Clean", {"a"})}), &none, &why));
  EXPECT_EQ(why, "Holding() = a and Holding() = b cannot both hold");
  EXPECT_EQ(check({lit("Clean", {"a"}, kTrue), lit("Clean", {"a"}, kFalse)}),
            "Clean(a) = false and Clean(a) = true cannot both hold");
}

TEST_F(Conflicts, NoConflictsDeclared) {
  Fixture g("domain e\ntype T\nfluent F(t: T): bool\nfluent H(): T?\n",
            "problem p for e\nobject x, y: T\ninit H() = nothing\ngoal F(x)\n");
  ConflictChecker c(*g.task, g.world);
  ir::FluentId f0(0), h(1);
  uint64_t fx = Lit{g.task->atoms.intern(f0, {g.loaded.obj("x")}), kTrue}.packed();
  uint64_t fy = Lit{g.task->atoms.intern(f0, {g.loaded.obj("y")}), kFalse}.packed();
  EXPECT_FALSE(c.inconsistent(Goal({fx, fy}), nullptr, nullptr));
  // The built-in rule still holds.
  uint64_t hx = Lit{g.task->atoms.intern(h, {}), g.loaded.obj("x")}.packed();
  uint64_t hnone = Lit{g.task->atoms.intern(h, {}), kNothing}.packed();
  std::string why;
  EXPECT_TRUE(c.inconsistent(Goal({fx, hx, hnone}), nullptr, &why));
  EXPECT_EQ(why, "H() = nothing and H() = x cannot both hold");
}

TEST_F(Conflicts, PairWithoutWhen) {
  EXPECT_EQ(check({lit("On", {"a", "b"}), lit("OnTable", {"a"})}),
            "On(a, b) = true and OnTable(a) = true conflict");
  EXPECT_EQ(check({lit("On", {"a", "b"}), lit("OnTable", {"b"})}), "consistent");
  // Only the values the conflict names: OnTable(a) = false is no conflict.
  EXPECT_EQ(check({lit("On", {"a", "b"}), lit("OnTable", {"a"}, kFalse)}), "consistent");
}

TEST_F(Conflicts, PairInEitherOrder) {
  // OnTable(b) interned before On(b, a): the goal's literals come in the other order.
  uint64_t table = lit("OnTable", {"b"});
  uint64_t on = lit("On", {"b", "a"});
  ASSERT_LT(table, on);
  EXPECT_EQ(check({table, on}), "On(b, a) = true and OnTable(b) = true conflict");
  std::vector<uint64_t> fresh{table};
  EXPECT_EQ(check({table, on}, &fresh), "conflict");
  fresh = {on};
  EXPECT_EQ(check({table, on}, &fresh), "conflict");
}

TEST_F(Conflicts, WhenVariablesDiffer) {
  EXPECT_EQ(check({lit("On", {"a", "b"}), lit("On", {"a", "cup"})}),
            "On(a, b) = true and On(a, cup) = true conflict");
  // One literal does not match both of the conflict's literals.
  EXPECT_EQ(check({lit("On", {"a", "b"})}), "consistent");
  EXPECT_EQ(check({lit("On", {"a", "b"}), lit("On", {"b", "b"})}), "consistent");
}

TEST_F(Conflicts, WhenEvaluated) {
  // Count(X) = N, Clean(X) when N > 5 and X != cup.
  EXPECT_EQ(check({num("Count", "a", 6), lit("Clean", {"a"})}), "Count(a) = 6 and Clean(a) = true conflict");
  EXPECT_EQ(check({num("Count", "a", 5), lit("Clean", {"a"})}), "consistent");
  EXPECT_EQ(check({num("Count", "cup", 9), lit("Clean", {"cup"})}), "consistent");
  EXPECT_EQ(check({num("Count", "a", 9), lit("Clean", {"b"})}), "consistent");
}

TEST_F(Conflicts, ComputedArgument) {
  // Count(X) = N, Limit(X) = N + 1: the value is evaluated once N is bound.
  EXPECT_EQ(check({num("Count", "a", 3), num("Limit", "a", 4)}), "Count(a) = 3 and Limit(a) = 4 conflict");
  EXPECT_EQ(check({num("Count", "a", 3), num("Limit", "a", 3)}), "consistent");
  EXPECT_EQ(check({num("Count", "a", 3), num("Limit", "b", 4)}), "consistent");
  // Limit's literal first in the goal.
  uint64_t limit = num("Limit", "b", 8), count = num("Count", "b", 7);
  ASSERT_LT(limit, count);
  EXPECT_EQ(check({limit, count}), "Count(b) = 7 and Limit(b) = 8 conflict");
}

TEST_F(Conflicts, Constants) {
  uint64_t holds_cup = lit("Holding", {}, f.loaded.obj("cup"));
  EXPECT_EQ(check({holds_cup, lit("OnTable", {"cup"})}), "Holding() = cup and OnTable(cup) = true conflict");
  EXPECT_EQ(check({lit("Holding", {}, f.loaded.obj("a")), lit("OnTable", {"a"})}), "consistent");
  EXPECT_EQ(check({holds_cup, lit("OnTable", {"a"})}), "consistent");
}

TEST_F(Conflicts, ThreeLiterals) {
  uint64_t pa = lit("P", {"a"}), qa = lit("Q", {"a"}), ra = lit("R", {"a"}), rb = lit("R", {"b"});
  EXPECT_EQ(check({pa, qa, ra}), "P(a) = true and Q(a) = true and R(a) = true conflict");
  EXPECT_EQ(check({pa, qa, rb}), "consistent");
  EXPECT_EQ(check({pa, qa}), "consistent");
  // Anchored on any fresh literal, each of the three.
  for (uint64_t fresh_lit : {pa, qa, ra}) {
    std::vector<uint64_t> fresh{fresh_lit};
    EXPECT_EQ(check({pa, qa, ra, rb}, &fresh), "conflict");
  }
  // Found from a fresh literal by the general matcher, with its explanation.
  std::vector<uint64_t> fresh{ra};
  std::string why;
  EXPECT_TRUE(checker.inconsistent(Goal({pa, qa, ra, rb}), &fresh, &why));
  EXPECT_EQ(why, "P(a) = true and Q(a) = true and R(a) = true conflict");
}

TEST_F(Conflicts, OnlyTuplesWithAFreshLiteral) {
  // On(a, b) and OnTable(a) conflict, but neither is new: the goal they came from was checked.
  uint64_t on = lit("On", {"a", "b"}), table = lit("OnTable", {"a"}), clean = lit("Clean", {"b"});
  std::vector<uint64_t> fresh{clean};
  EXPECT_EQ(check({on, table, clean}, &fresh), "consistent");
  fresh = {table};
  EXPECT_EQ(check({on, table, clean}, &fresh), "conflict");
  std::vector<uint64_t> none;
  EXPECT_EQ(check({on, table, clean}, &none), "consistent");
  // The same for conflicts of three literals.
  uint64_t pa = lit("P", {"a"}), qa = lit("Q", {"a"}), ra = lit("R", {"a"});
  EXPECT_EQ(check({pa, qa, ra, clean}, &(fresh = {clean})), "consistent");
  EXPECT_EQ(check({pa, qa, ra, clean}, &(fresh = {qa, clean})), "conflict");
  // And for a `when` through the evaluator.
  uint64_t count = num("Count", "a", 7), clean_a = lit("Clean", {"a"});
  EXPECT_EQ(check({count, clean_a, clean}, &(fresh = {clean})), "consistent");
  EXPECT_EQ(check({count, clean_a, clean}, &(fresh = {count})), "conflict");
}

// With fresh literals a conflict of two literals is found through the pair
// memo; when an explanation is asked for, the general matcher gives it
// (conflicts.h: "On true, `why` (when not null) describes the conflict").
TEST_F(Conflicts, ExplainsAConflictFoundFromFreshLiterals) {
  uint64_t on = lit("On", {"a", "b"}), table = lit("OnTable", {"a"});
  std::vector<uint64_t> fresh{table};
  std::string why;
  EXPECT_TRUE(checker.inconsistent(Goal({on, table}), &fresh, &why));
  EXPECT_EQ(why, "On(a, b) = true and OnTable(a) = true conflict");
}

TEST_F(Conflicts, AnswersStayRightPastTheDenseTable) {
  // Over 2,048 distinct literals the pair memo takes over from the dense matrix.
  uint64_t clean = lit("Clean", {"a"});
  for (int64_t n = 0; n < 2300; ++n) {
    std::vector<uint64_t> fresh{num("Count", "a", n)};
    bool want = n > 5;
    EXPECT_EQ(checker.inconsistent(Goal({fresh[0], clean}), &fresh, nullptr), want) << n;
  }
  // Asked again, from the memo: the same answers.
  for (int64_t n : {0, 5, 6, 2047, 2048, 2299}) {
    std::vector<uint64_t> fresh{num("Count", "a", n), clean};
    std::sort(fresh.begin(), fresh.end());
    EXPECT_EQ(checker.inconsistent(Goal(fresh), &fresh, nullptr), n > 5) << n;
  }
}

// Past kDensePairFluents fluents, which fluents a pair conflict joins is
// kept per fluent, not in a matrix: the same answers.
TEST(ConflictsManyFluents, PairsAreFoundWithoutTheMatrix) {
  std::string dom = "domain d\ntype T\n";
  for (int i = 0; i < 5000; ++i) dom += "fluent F" + std::to_string(i) + "(t: T): bool\n";
  dom += "conflict F10(X), F4990(X)\nconflict F4990(X), F7(X)\n";
  Fixture g(dom, "problem p for d\nobject x, y: T\ngoal F10(x)\n");
  ConflictChecker c(*g.task, g.world);
  auto fl = [&](int i, const char* o) {
    return Lit{g.task->atoms.intern(ir::FluentId(static_cast<uint32_t>(i)), {g.loaded.obj(o)}), kTrue}
        .packed();
  };
  auto conflict = [&](const std::vector<uint64_t>& lits) {
    std::vector<uint64_t> fresh = lits;
    std::sort(fresh.begin(), fresh.end());
    return c.inconsistent(Goal(lits), &fresh, nullptr);
  };
  EXPECT_TRUE(conflict({fl(10, "x"), fl(4990, "x")}));
  EXPECT_TRUE(conflict({fl(7, "x"), fl(4990, "x")}));
  EXPECT_FALSE(conflict({fl(10, "x"), fl(4990, "y")}));
  EXPECT_FALSE(conflict({fl(10, "x"), fl(7, "x")}));
}

}  // namespace
}  // namespace hpn::planner
