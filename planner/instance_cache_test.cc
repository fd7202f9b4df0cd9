// Unit tests of the per-call instance cache (instance_cache.h): which
// operators read the goal (in each place a clause can) and so are not
// cached, what caching keeps, achievers by fluent, and the side effects
// that may set a literal with the least cost of a step that does.
#include "planner/instance_cache.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "planner/heuristic.h"
#include "planner/testing.h"

namespace hpn::planner {
namespace {

// Each operator after Wash reads `goal` in one place: a define, an exists,
// a quantified precondition's range, a precondition's value, a side
// effect's value, a primitive's argument.
const std::string kDomain = R"(domain d
type Object
fluent Clean(o: Object): bool
fluent Dirty(o: Object): bool
fluent Stored(o: Object): bool
fluent Tidy(o: Object): bool
fluent Mark(o: Object): bool
fluent Swept(o: Object): bool
fluent Count(): int

operator Wash(O: Object) achieves Clean(O) {
  define Cl = { X for Clean(X) in start }
  effect Dirty(O) = false
  prim wash(O)
}
operator Scrub(O: Object) achieves Clean(O) {
  define G = { X for Tidy(X) in goal }
  prim scrub(O)
}
operator Stow(O: Object) achieves Stored(O) {
  exists X in { Y for Stored(Y) in goal if Y != O }
  prim stow(O, X)
}
operator Sweep(O: Object) achieves Swept(O) {
  pre: forall Y in { X for Tidy(X) in goal }. Mark(Y)
  prim sweep(O)
}
operator Fold(O: Object) achieves Tidy(O) {
  pre: Mark(O) = (O in { X for Tidy(X) in goal })
  prim fold(O)
}
operator Mop(O: Object) achieves Mark(O) {
  effect Dirty(O) = (O in { X for Mark(X) in goal })
  prim mop(O)
}
operator Remember(O: Object) achieves Dirty(O) {
  prim remember(O, goal)
}
)";

const std::string kProblem = R"(problem p for d
object a, b, c: Object
init Clean(a), Count() = 0
goal Clean(b)
)";

class Cache : public ::testing::Test {
 protected:
  ir::FluentId fluent(const std::string& name) const { return f.fluent(name); }
  Lit lit(const std::string& fl, const std::vector<std::string>& args, ValueId value = kTrue) {
    return f.lit(fl, args, value);
  }
  std::string op_name(ir::OperatorId op) const { return f.c.module().name(f.c.module().op(op).name); }
  // The instances of `op` regressing `l` in `g`, as the values of their slots.
  std::vector<std::string> instances(ir::OperatorId op, Lit l, const Goal& g, bool* unified = nullptr) {
    std::vector<std::string> out;
    bool u = cache.instances(op, l, g, [&](StepInstance& s) {
      std::string env;
      for (ValueId v : s.env) env += (env.empty() ? "" : " ") + f.task->print(v);
      out.push_back(env);
    });
    if (unified) *unified = u;
    return out;
  }

  Fixture f{kDomain, kProblem};
  Instantiator inst{*f.task, f.world, nullptr};
  InstanceCache cache{*f.task, inst};
};

TEST_F(Cache, GoalReadersAreNotCached) {
  std::vector<std::string> cached, not_cached;
  for (size_t o = 0; o < f.c.module().operators.size(); ++o) {
    ir::OperatorId op(static_cast<uint32_t>(o));
    (cache.cacheable(op) ? cached : not_cached).push_back(op_name(op));
  }
  EXPECT_EQ(cached, (std::vector<std::string>{"Wash"}));  // `start` is fixed during a call
  EXPECT_EQ(not_cached, (std::vector<std::string>{"Scrub", "Stow", "Sweep", "Fold", "Mop", "Remember"}));
}

TEST_F(Cache, AchieversByTargetFluent) {
  auto names = [&](const std::string& fl) {
    std::vector<std::string> out;
    for (ir::OperatorId op : cache.achievers(fluent(fl))) out.push_back(op_name(op));
    return out;
  };
  EXPECT_EQ(names("Clean"), (std::vector<std::string>{"Wash", "Scrub"}));
  EXPECT_EQ(names("Dirty"), (std::vector<std::string>{"Remember"}));  // not Wash: a side effect
  EXPECT_EQ(names("Count"), (std::vector<std::string>{}));
}

TEST_F(Cache, CachedInstancesAreKeptForTheCall) {
  Goal g = f.top();
  const ir::OperatorId wash(0);
  // Slots: O, X (the pattern, unbound again), Cl.
  EXPECT_EQ(instances(wash, lit("Clean", {"b"}), g), (std::vector<std::string>{"b ? {a}"}));
  // The start changes (it does not within one PLAN call): the kept instance stays.
  f.task->state.store.set(lit("Clean", {"c"}).atom, kTrue);
  EXPECT_EQ(instances(wash, lit("Clean", {"b"}), g), (std::vector<std::string>{"b ? {a}"}));
  // Another literal is instantiated afresh.
  EXPECT_EQ(instances(wash, lit("Clean", {"a"}), g), (std::vector<std::string>{"a ? {a, c}"}));
  // Not unifying is kept too.
  bool unified = true;
  EXPECT_EQ(instances(wash, lit("Clean", {"b"}, kFalse), g, &unified), (std::vector<std::string>{}));
  EXPECT_FALSE(unified);
  EXPECT_EQ(instances(wash, lit("Clean", {"b"}, kFalse), g, &unified), (std::vector<std::string>{}));
  EXPECT_FALSE(unified);
  EXPECT_EQ(instances(wash, lit("Clean", {"b"}), g, &unified).size(), 1u);
  EXPECT_TRUE(unified);
}

TEST_F(Cache, GoalReadersFollowTheGoal) {
  const ir::OperatorId scrub(1), stow(2);
  Goal g1({lit("Clean", {"a"}).packed(), lit("Tidy", {"b"}).packed()});
  Goal g2({lit("Clean", {"a"}).packed(), lit("Tidy", {"c"}).packed(), lit("Tidy", {"b"}).packed()});
  EXPECT_EQ(instances(scrub, lit("Clean", {"a"}), g1), (std::vector<std::string>{"a ? {b}"}));
  EXPECT_EQ(instances(scrub, lit("Clean", {"a"}), g2), (std::vector<std::string>{"a ? {b, c}"}));
  // Stow's exists ranges over the goal's other Stored literals.
  Goal s({lit("Stored", {"a"}).packed(), lit("Stored", {"b"}).packed(), lit("Stored", {"c"}).packed()});
  EXPECT_EQ(instances(stow, lit("Stored", {"a"}), s), (std::vector<std::string>{"a ? b", "a ? c"}));
  Goal t({lit("Stored", {"a"}).packed()});
  EXPECT_EQ(instances(stow, lit("Stored", {"a"}), t), (std::vector<std::string>{}));
}

// Side effects, each with its operator's cost.
const std::string kSides = R"(domain s
type Object
fluent Wet(o: Object): bool
fluent Cold(o: Object): bool
fluent Shown(o: Object): int
fluent Level(): int
fluent R(o: Object): bool
fluent H(): bool
fluent D(): bool
fluent P(o: Object): bool
fluent Q(o: Object): bool

operator Rain(O: Object) achieves R(O) {
  effect Wet(O)
  prim rain(O)
  cost 3
}
operator Hose achieves H() {
  effect Wet(a)
  prim hose()
  cost 2
}
operator Sprinkle(O: Object) achieves Q(O) {
  effect Wet(O)
  prim sprinkle(O)
  cost 5
}
operator DryAll achieves D() {
  effect forall X: Object. Wet(X) = false
  prim dry()
  cost 4.5
}
operator Chill(O: Object) achieves P(O) {
  effect Cold(O)
  prim chill(O)
}
operator Show(N: int) achieves Level() = N {
  effect Shown(a) = N
  prim show(N)
  cost N
}
)";

TEST(SideEffects, LeastCostOfAStepThatMaySetALiteral) {
  Fixture f(kSides,
            "problem p for s\nobject a, b: Object\ninit Level() = 0, Shown(a) = 0, Shown(b) = 0\ngoal H()\n");
  Instantiator inst(*f.task, f.world, nullptr);
  InstanceCache cache(*f.task, inst);
  auto lit = [&](const std::string& fl, const std::vector<std::string>& args, ValueId value = kTrue) {
    return f.lit(fl, args, value);
  };

  ValueId seven = f.task->values.integer(7);
  EXPECT_EQ(cache.side_effect_cost(lit("Wet", {"b"})), 3);  // Rain, cheaper than Sprinkle; Hose's is Wet(a)
  EXPECT_EQ(cache.side_effect_cost(lit("Wet", {"a"})), 2);  // Hose, cheaper than Rain and Sprinkle
  EXPECT_EQ(cache.side_effect_cost(lit("Wet", {"b"}, kFalse)), 4.5);  // the quantified one
  EXPECT_EQ(cache.side_effect_cost(lit("Cold", {"a"})), 1);           // no cost clause: 1
  EXPECT_EQ(cache.side_effect_cost(lit("Cold", {"a"}, kFalse)), kInfiniteCost);
  EXPECT_EQ(cache.side_effect_cost(lit("Shown", {"a"}, seven)), 0);  // cost N: not a constant
  EXPECT_EQ(cache.side_effect_cost(lit("Shown", {"b"}, seven)), kInfiniteCost);
  EXPECT_EQ(cache.side_effect_cost(lit("R", {"a"})), kInfiniteCost);  // a target only
  EXPECT_EQ(cache.side_effect_cost(lit("Level", {}, seven)), kInfiniteCost);
  // Asked again, from the memo.
  EXPECT_EQ(cache.side_effect_cost(lit("Wet", {"a"})), 2);
  EXPECT_EQ(cache.side_effect_cost(lit("R", {"a"})), kInfiniteCost);

  EXPECT_TRUE(cache.side_effect_may_set(lit("Wet", {"b"})));
  EXPECT_TRUE(cache.side_effect_may_set(lit("Wet", {"a"}, kFalse)));
  EXPECT_TRUE(cache.side_effect_may_set(lit("Shown", {"a"}, seven)));
  EXPECT_FALSE(cache.side_effect_may_set(lit("Shown", {"b"}, seven)));
  EXPECT_FALSE(cache.side_effect_may_set(lit("Cold", {"b"}, kFalse)));
  EXPECT_FALSE(cache.side_effect_may_set(lit("H", {})));
}

}  // namespace
}  // namespace hpn::planner
