// Unit tests of grounding (grounding.h): which tasks ground and which ground
// completely, the relevance closure of a PLAN call's goal (facts in the
// order found, the start state's, preconditions at the call's levels only,
// side effects as facts, literals only side effects set left out), actions
// and the facts they change, one action per primitive call, a quantified
// side effect and the size limits making the closure incomplete.
#include "planner/grounding.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "planner/testing.h"

namespace hpn::planner {
namespace {

const std::string kDomain = R"(domain d
type Object
fluent Holding(): Object?
fluent Clean(o: Object): bool
fluent Dry(o: Object): bool
fluent Wet(o: Object): bool
fluent Ready(): bool
fluent Known(o: Object): bool
fluent Seen(o: Object): bool
fluent Marked(o: Object): bool
fluent Reset(): bool
fluent Covered(o: Object): bool
fluent Lit(): bool

operator Wash(O: Object) achieves Clean(O) {
  pre 0: Holding() = O
  pre 1: Ready()
  effect Dry(O) = false
  effect Wet(O)
  prim wash(O)
}
operator Pick(O: Object) achieves Holding() = O {
  pre 0: Holding() = nothing
  prim pick(O)
}
operator Drop achieves Holding() = nothing {
  exists O in objects(Object)
  pre 0: Holding() = O
  prim drop(O)
}
operator Prepare achieves Ready() { prim prepare() }
operator Know(O: Object) achieves Known(O) {
  exists P in objects(Object)
  pre 0: Seen(P)
  prim none
}
operator Look(O: Object) achieves Seen(O) { prim look(O) }
operator Clear achieves Reset() {
  effect forall X: Object. Marked(X) = false
  prim clear()
}
operator Cover(O: Object) achieves Covered(O) {
  effect Lit() = false
  prim cover(O)
}
operator Uncover achieves Lit() {
  exists O in objects(Object)
  effect Covered(O) = false
  prim cover(O)
}
)";

const std::string kProblem = R"(problem p for d
object a, b: Object
init Holding() = nothing, Dry(a)
goal Clean(a)
)";

// A world that says it is geometric and is symbolic otherwise.
class GeometricLooking : public SymbolicWorld {
 public:
  explicit GeometricLooking(Task& task) : SymbolicWorld(task) {}
  bool geometric() const override { return true; }
};

struct Grounded {
  bool ok = false;
  GroundTask t;
};

class Grounding : public ::testing::Test {
 protected:
  Grounded ground_of(Fixture& fx, const std::vector<uint64_t>& root, const Levels& levels) {
    Instantiator inst(*fx.task, fx.world, nullptr, levels.flat);
    InstanceCache cache(*fx.task, inst);
    Grounded g;
    g.ok = ground(*fx.task, fx.world, levels, Goal(root), cache, &g.t);
    return g;
  }
  // Flat levels: every precondition active.
  Grounded ground_of(const std::vector<uint64_t>& root) { return ground_of(f, root, f.levels()); }
  uint64_t lit(const std::string& fl, const std::vector<std::string>& args, ValueId value = kTrue) {
    return f.lit(fl, args, value).packed();
  }
  // "Clean(a) = true", with " (start)" for a fact that holds in the start state.
  static std::vector<std::string> facts(const Task& task, const GroundTask& t) {
    std::vector<std::string> out;
    for (size_t i = 0; i < t.facts.size(); ++i)
      out.push_back(task.print_lit(Lit::unpack(t.facts[i])) + (t.initial[i] ? " (start)" : ""));
    return out;
  }
  static std::string list(const std::vector<uint32_t>& fs) {
    std::string s;
    for (uint32_t x : fs) s += (s.empty() ? "" : " ") + std::to_string(x);
    return s;
  }
  // "wash(a) pre 1 add 0 2 3 changed 0 2 3": the operator's primitive call (or name, for prim none), by fact.
  static std::vector<std::string> actions(const Task& task, const GroundTask& t) {
    std::vector<std::string> out;
    for (const auto& a : t.actions) {
      const StepInstance& s = a.inst;
      std::string call;
      if (s.has_prim) {
        call = task.module.name(s.prim) + "(";
        for (size_t i = 0; i < s.prim_args.size(); ++i) call += (i ? ", " : "") + task.print(s.prim_args[i]);
        call += ")";
      } else {
        call = task.module.name(task.module.op(s.op).name) + "/none";
      }
      out.push_back(call + " pre " + list(a.pre) + " add " + list(a.add) + " changed " + list(a.changed));
    }
    return out;
  }

  Fixture f{kDomain, kProblem};
};

TEST_F(Grounding, WhichTasksGround) {
  EXPECT_TRUE(groundable(*f.task, f.world));
  EXPECT_FALSE(grounds_completely(*f.task, f.world));  // .hpn: side effects need not be targets
  GeometricLooking geo(*f.task);
  EXPECT_FALSE(groundable(*f.task, geo));
  EXPECT_FALSE(grounds_completely(*f.task, geo));
  const std::string problem = R"((define (problem g1) (:domain gripper-strips)
   (:objects rooma roomb b1 left)
   (:init (room rooma) (room roomb) (ball b1) (gripper left) (at-robby rooma) (free left) (at b1 rooma))
   (:goal (at b1 roomb))))";
  Fixture pddl(kGripperDomain, problem);
  EXPECT_TRUE(grounds_completely(*pddl.task, pddl.world));
  GeometricLooking geo_pddl(*pddl.task);
  EXPECT_FALSE(grounds_completely(*pddl.task, geo_pddl));
}

TEST_F(Grounding, ClosureOfTheGoal) {
  Grounded g = ground_of({lit("Clean", {"a"})});
  ASSERT_TRUE(g.ok);
  EXPECT_EQ(facts(*f.task, g.t), (std::vector<std::string>{
                                     "Clean(a) = true",
                                     "Holding() = a",
                                     "Ready() = true",
                                     "Dry(a) = false",  // a side effect: in the closure, and expanded in turn
                                     "Wet(a) = true",
                                     "Holding() = nothing (start)",
                                     "Holding() = b",
                                 }));
  EXPECT_EQ(g.t.goal, (std::vector<uint32_t>{0}));
  // Pick(a) and Drop's instances change every value of Holding the closure has.
  EXPECT_EQ(actions(*f.task, g.t), (std::vector<std::string>{
                                       "wash(a) pre 1 2 add 0 3 4 changed 0 3 4",
                                       "pick(a) pre 5 add 1 changed 1 5 6",
                                       "prepare() pre  add 2 changed 2",
                                       "drop(a) pre 1 add 5 changed 1 5 6",
                                       "drop(b) pre 6 add 5 changed 1 5 6",
                                       "pick(b) pre 5 add 6 changed 1 5 6",
                                   }));
  // Each action's target is among what it adds.
  for (const auto& a : g.t.actions) {
    int32_t target = g.t.id(a.inst.target.packed());
    EXPECT_NE(std::find(a.add.begin(), a.add.end(), static_cast<uint32_t>(target)), a.add.end());
  }
  EXPECT_EQ(g.t.id(lit("Holding", {}, f.loaded.obj("b"))), 6);
  EXPECT_EQ(g.t.id(lit("Clean", {"b"})), -1);
}

TEST_F(Grounding, PreconditionsAtTheCallsLevels) {
  // Wash at level 0: its `pre 1: Ready()` is not active, so neither it nor Prepare is in the closure.
  Grounded g = ground_of(f, {lit("Clean", {"a"})}, f.levels(false));
  ASSERT_TRUE(g.ok);
  EXPECT_EQ(facts(*f.task, g.t),
            (std::vector<std::string>{"Clean(a) = true", "Holding() = a", "Dry(a) = false", "Wet(a) = true",
                                      "Holding() = nothing (start)", "Holding() = b"}));
  ASSERT_FALSE(g.t.actions.empty());
  EXPECT_EQ(actions(*f.task, g.t)[0], "wash(a) pre 1 add 0 2 3 changed 0 2 3");
  // Every level of the instance is still there.
  EXPECT_EQ(g.t.actions[0].inst.pres.size(), 2u);
  // Raised to level 1, Wash needs Ready() again.
  Levels one = f.levels(false);
  one.of[0] = 1;
  Grounded h = ground_of(f, {lit("Clean", {"a"})}, one);
  EXPECT_EQ(actions(*f.task, h.t)[0], "wash(a) pre 1 2 add 0 3 4 changed 0 3 4");
}

TEST_F(Grounding, LiteralsOnlySideEffectsSetAreLeftOut) {
  // Lit() = false is set only by Cover's side effect, and no relevant literal needs Cover: no action.
  Grounded g = ground_of({lit("Lit", {}, kFalse)});
  ASSERT_TRUE(g.ok);
  EXPECT_EQ(facts(*f.task, g.t), (std::vector<std::string>{"Lit() = false (start)"}));
  EXPECT_TRUE(g.t.actions.empty());
  // Through a target, the side effect's literal is a fact.
  Grounded h = ground_of({lit("Covered", {"b"})});
  ASSERT_TRUE(h.ok);
  EXPECT_EQ(facts(*f.task, h.t), (std::vector<std::string>{"Covered(b) = true", "Lit() = false (start)"}));
  EXPECT_EQ(actions(*f.task, h.t), (std::vector<std::string>{"cover(b) pre  add 0 1 changed 0 1"}));
}

TEST_F(Grounding, OneActionPerPrimitiveCall) {
  // Cover(b) and Uncover's instance O = b are both cover(b): the first instance found gives the
  // action (the sibling operators of a PDDL action), so Covered(b) = false is not in the closure.
  uint64_t covered = lit("Covered", {"b"});
  uint64_t on = lit("Lit", {});
  Grounded g = ground_of({covered, on});
  ASSERT_TRUE(g.ok);
  EXPECT_EQ(facts(*f.task, g.t),
            (std::vector<std::string>{"Covered(b) = true", "Lit() = true", "Lit() = false (start)",
                                      "Covered(a) = false (start)"}));
  EXPECT_EQ(actions(*f.task, g.t), (std::vector<std::string>{
                                       "cover(b) pre  add 0 2 changed 0 1 2",
                                       "cover(a) pre  add 1 3 changed 1 2 3",
                                   }));
  EXPECT_EQ(f.task->module.name(f.task->module.op(g.t.actions[0].inst.op).name), "Cover");
  EXPECT_EQ(f.task->module.name(f.task->module.op(g.t.actions[1].inst.op).name), "Uncover");
  EXPECT_EQ(g.t.goal, (std::vector<uint32_t>{0, 1}));
}

TEST_F(Grounding, DefinitionalInstancesDifferByBinding) {
  // Know(a) has no primitive: its instances, with P = a and P = b, are two actions.
  Grounded g = ground_of({lit("Known", {"a"})});
  ASSERT_TRUE(g.ok);
  EXPECT_EQ(facts(*f.task, g.t),
            (std::vector<std::string>{"Known(a) = true", "Seen(a) = true", "Seen(b) = true"}));
  EXPECT_EQ(actions(*f.task, g.t), (std::vector<std::string>{
                                       "Know/none pre 1 add 0 changed 0",
                                       "Know/none pre 2 add 0 changed 0",
                                       "look(a) pre  add 1 changed 1",
                                       "look(b) pre  add 2 changed 2",
                                   }));
}

TEST_F(Grounding, QuantifiedSideEffectIsIncomplete) {
  Grounded g = ground_of({lit("Reset", {})});
  EXPECT_FALSE(g.ok);
  // Elsewhere in the domain, it does not matter.
  Grounded h = ground_of({lit("Clean", {"a"})});
  EXPECT_TRUE(h.ok);
}

// Reached(N) needs Reached(N - 1), down to 0 (1 / 0 rejects Up(0)), which
// Base gives in one action for each pair of objects: a closure of K + 1 facts.
const std::string kChain = R"(domain chain
type Object
fluent Reached(n: int): bool
fluent Flag(): bool
operator Up(N: int) achieves Reached(N) {
  define D = 1 / N
  pre: Reached(N - 1)
  prim up(N)
}
operator Base achieves Reached(0) {
  exists X in objects(Object)
  exists Y in objects(Object)
  prim base(X, Y)
}
operator Raise achieves Flag() { prim raise() }
)";

std::string chain_problem(int objects) {
  std::string p = "problem p for chain\nobject o0";
  for (int i = 1; i < objects; ++i) p += ", o" + std::to_string(i);
  return p + ": Object\ngoal Reached(0)\n";
}

// The closure of Reached(k), and of Flag() after it when `flag`.
Grounded ground_chain(Fixture& fx, int64_t k, bool flag = false) {
  Instantiator inst(*fx.task, fx.world, nullptr, true);
  InstanceCache cache(*fx.task, inst);
  std::vector<uint64_t> root{
      Lit{fx.task->atoms.intern(ir::FluentId(0), {fx.task->values.integer(k)}), kTrue}.packed()};
  if (flag) root.push_back(Lit{fx.task->atoms.intern(ir::FluentId(1), {}), kTrue}.packed());
  Grounded g;
  g.ok = ground(*fx.task, fx.world, fx.levels(), Goal(root), cache, &g.t);
  return g;
}

TEST(GroundingLimits, Facts) {
  Fixture f(kChain, chain_problem(1));
  Grounded at = ground_chain(f, static_cast<int64_t>(kGroundLimits.max_facts) - 1);
  EXPECT_TRUE(at.ok);
  EXPECT_EQ(at.t.facts.size(), kGroundLimits.max_facts);
  EXPECT_EQ(at.t.actions.size(), kGroundLimits.max_facts);  // Up(1..11999) and one Base
  Grounded over = ground_chain(f, static_cast<int64_t>(kGroundLimits.max_facts));
  EXPECT_FALSE(over.ok);
}

TEST(GroundingLimits, Actions) {
  Fixture small(kChain, chain_problem(32));
  Grounded g = ground_chain(small, 2, true);
  EXPECT_TRUE(g.ok);
  EXPECT_EQ(g.t.facts.size(), 4u);                  // Reached(2), Flag(), Reached(1), Reached(0)
  EXPECT_EQ(g.t.actions.size(), 2u + 32 * 32 + 1);  // Up(2), Up(1), Base, Raise
  // 245 x 245 = 60025 Base actions, then a fact more to expand: the actions,
  // not the facts, pass the limit (a failed grounding keeps no actions).
  Fixture big(kChain, chain_problem(245));
  Grounded over = ground_chain(big, 0, true);
  EXPECT_LT(over.t.facts.size(), kGroundLimits.max_facts);
  EXPECT_TRUE(over.t.actions.empty());
  EXPECT_FALSE(over.ok);
  // 244 x 244 = 59536: within it.
  Fixture within(kChain, chain_problem(244));
  Grounded in = ground_chain(within, 0, true);
  EXPECT_TRUE(in.ok);
  EXPECT_EQ(in.t.actions.size(), 59536u + 1);  // and Raise
}

// The limits hold after the last fact is expanded too: its actions may not
// take the closure past kGroundLimits.max_actions.
TEST(GroundingLimits, ActionsPastTheLimitOnTheLastFact) {
  Fixture big(kChain, chain_problem(245));
  Grounded g = ground_chain(big, 0);
  EXPECT_LT(g.t.facts.size(), kGroundLimits.max_facts);
  EXPECT_FALSE(g.ok);
  Fixture within(kChain, chain_problem(244));
  EXPECT_TRUE(ground_chain(within, 0).ok);
}

}  // namespace
}  // namespace hpn::planner
