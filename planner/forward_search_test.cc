// Unit tests of the progression search (forward_search.cc) on ground PDDL
// tasks: every search, heuristic and option finds a plan the symbolic world
// executes without a deviation, A* on h_max is as short as regression's,
// the improvement never lengthens a plan, an unreachable goal is explained,
// and symbolic .hpn tasks ground too.
#include <gtest/gtest.h>

#include "planner/forward_relaxed.h"
#include "planner/hpn.h"
#include "planner/names.h"
#include "planner/search.h"
#include "planner/testing.h"

namespace hpn::planner {
namespace {

std::string problem(int balls, const std::string& extra_goal = "") {
  std::string objects, init, goal;
  for (int i = 1; i <= balls; ++i) {
    std::string b = "b" + std::to_string(i);
    objects.append(" ").append(b);
    init.append(" (ball ").append(b).append(") (at ").append(b).append(" rooma)");
    goal.append(" (at ").append(b).append(" roomb)");
  }
  std::string out = "(define (problem g) (:domain gripper-strips)\n (:objects rooma roomb roomc left right";
  out.append(objects).append(
      ")\n (:init (room rooma) (room roomb) (gripper left) (gripper right) (at-robby rooma)");
  out.append(" (free left) (free right)")
      .append(init)
      .append(")\n (:goal (and")
      .append(goal)
      .append(extra_goal);
  return out.append(")))\n");
}

SearchLimits forward(SearchKind s, HeuristicKind h) {
  SearchLimits lim;
  lim.direction = Direction::kProgression;
  lim.search = s;
  lim.heuristic = h;
  lim.weight = s == SearchKind::kWastar ? 1.5 : 1;
  return lim;
}

TEST(Progression, EverySearchAndHeuristicExecutesWithoutDeviation) {
  for (auto s : {SearchKind::kAstar, SearchKind::kWastar, SearchKind::kGbfs}) {
    for (auto h : values_of(kHeuristicNames)) {
      for (bool lazy : {false, true}) {
        Fixture f(kGripperDomain, problem(4));
        HpnOptions o;
        o.direction = Direction::kProgression;
        o.search = s;
        o.heuristic = h;
        o.preferred = lazy;  // both lists with lazy evaluation, one without
        o.lazy_evaluation = lazy;
        o.improve_work = lazy ? 1000000 : 0;
        o.weight = s == SearchKind::kWastar ? 1.5 : 1;
        RunResult r = run_hpn(*f.task, f.world, o);
        // The world checks every precondition, HPN every g_i after its step.
        EXPECT_EQ(r.status, Outcome::kSolved) << search_name(s) << " " << heuristic_name(h) << " " << lazy;
        EXPECT_TRUE(r.final_holds);
        EXPECT_EQ(r.stats.replans, 0u);
        EXPECT_GE(r.stats.steps, 11u);  // 4 balls: two trips of pick, pick, move, drop, drop and a return
      }
    }
  }
}

TEST(Progression, AstarOnHmaxIsAsShortAsRegression) {
  for (int balls : {2, 3, 5}) {
    Fixture f(kGripperDomain, problem(balls));
    PlanResult fwd =
        plan(*f.task, f.world, f.top(), f.levels(), forward(SearchKind::kAstar, HeuristicKind::kHmax));
    SearchLimits back = forward(SearchKind::kAstar, HeuristicKind::kHmax);
    back.direction = Direction::kRegression;
    PlanResult bwd = plan(*f.task, f.world, f.top(), f.levels(), back);
    ASSERT_EQ(fwd.status, PlanStatus::kFound);
    ASSERT_EQ(bwd.status, PlanStatus::kFound);
    EXPECT_EQ(fwd.steps.size(), bwd.steps.size()) << balls << " balls";
    // The last step's g_i is the goal.
    EXPECT_EQ(fwd.steps.back().goal, f.top());
  }
}

TEST(Progression, ImprovementNeverLengthensAPlan) {
  Fixture f(kGripperDomain, problem(6));
  SearchLimits greedy = forward(SearchKind::kGbfs, HeuristicKind::kHff);
  greedy.lazy_evaluation = true;
  greedy.preferred = true;
  PlanResult first = plan(*f.task, f.world, f.top(), f.levels(), greedy);
  greedy.improve_work = 100000000;
  PlanResult better = plan(*f.task, f.world, f.top(), f.levels(), greedy);
  ASSERT_EQ(first.status, PlanStatus::kFound);
  ASSERT_EQ(better.status, PlanStatus::kFound);
  EXPECT_LT(better.steps.size(), first.steps.size());  // greedy carries one ball at a time here
  EXPECT_GT(better.expansions, first.expansions);      // the improvement's are counted
}

// Landmarks from the start (the restart at once) and after a restart:
// plans the world executes; a restart's expansions count with the first
// search's, so --max-expansions bounds both.
TEST(Progression, LandmarksRestartExecutesAndCountsBothSearches) {
  SearchLimits greedy = forward(SearchKind::kGbfs, HeuristicKind::kHff);
  greedy.lazy_evaluation = true;
  greedy.preferred = true;
  greedy.landmarks = true;
  Fixture plain_fx(kGripperDomain, problem(6));
  SearchLimits plain_limits = greedy;
  plain_limits.landmarks = false;
  PlanResult plain = plan(*plain_fx.task, plain_fx.world, plain_fx.top(), plain_fx.levels(), plain_limits);
  ASSERT_EQ(plain.status, PlanStatus::kFound);
  uint64_t from_start = 0;
  for (uint64_t after : {uint64_t{0}, uint64_t{3000}}) {  // 3000: after 10 expansions
    Fixture f(kGripperDomain, problem(6));
    greedy.landmarks_after = after;
    PlanResult p = plan(*f.task, f.world, f.top(), f.levels(), greedy);
    ASSERT_EQ(p.status, PlanStatus::kFound) << after;
    // The same search after the restart, plus the first's expansions.
    if (after == 0) {
      from_start = p.expansions;
    } else {
      EXPECT_GT(p.expansions, from_start);
    }
    HpnOptions o;
    static_cast<SearchConfig&>(o) = greedy;
    RunResult r = run_hpn(*f.task, f.world, o);
    EXPECT_EQ(r.status, Outcome::kSolved) << after;
    EXPECT_EQ(r.stats.replans, 0u);
  }
  // Restarted after some expansions (E1), the second search solves in E2
  // more: a cap of E1 + E2 - 1 ends it, counted from the first's.
  Fixture f(kGripperDomain, problem(6));
  greedy.landmarks_after = 3000;
  PlanResult whole = plan(*f.task, f.world, f.top(), f.levels(), greedy);
  ASSERT_EQ(whole.status, PlanStatus::kFound);
  greedy.max_expansions = whole.expansions - 1;
  Fixture g(kGripperDomain, problem(6));
  PlanResult capped = plan(*g.task, g.world, g.top(), g.levels(), greedy);
  EXPECT_EQ(capped.status, PlanStatus::kExpansionLimit);
  EXPECT_EQ(capped.expansions, whole.expansions - 1);
}

TEST(Progression, UnreachableGoalIsExplained) {
  Fixture f(kGripperDomain, problem(2, " (at-robby roomc)"));  // roomc is no room: no move goes there
  PlanResult p = plan(*f.task, f.world, f.top(), f.levels(), forward(SearchKind::kGbfs, HeuristicKind::kHff));
  EXPECT_EQ(p.status, PlanStatus::kNoPlan);
  std::string all;
  for (const auto& line : p.explanation) all += line + "\n";
  EXPECT_NE(all.find("at-robby(roomc)"), std::string::npos) << all;
}

TEST(Progression, SymbolicHpnTasksGroundToo) {
  // The blocks domain in the operator language: its side effects are not
  // all targets, so the ground task may be incomplete, but the plan found
  // is optimal and valid; an unsolvable one is left to regression.
  const std::string blocks = read(HPN_SOURCE_DIR "/examples/blocks/domain.hpn");
  Fixture f(blocks, read(HPN_SOURCE_DIR "/examples/blocks/problem.hpn"));
  PlanResult p =
      plan(*f.task, f.world, f.top(), f.levels(), forward(SearchKind::kAstar, HeuristicKind::kHmax));
  ASSERT_EQ(p.status, PlanStatus::kFound);
  EXPECT_EQ(p.steps.size(), 6u);
  HpnOptions o;
  o.flat = true;
  o.direction = Direction::kProgression;
  o.search = SearchKind::kAstar;
  o.heuristic = HeuristicKind::kHmax;
  RunResult r = run_hpn(*f.task, f.world, o);
  EXPECT_EQ(r.status, Outcome::kSolved);
  EXPECT_EQ(r.stats.steps, 6u);
}

// With unit costs (a greedy search's, as lama-first's), the estimate counts
// the relaxed plan's actions; without, it sums their costs.
TEST(Progression, AGreedySearchsEstimatesCountActions) {
  GroundTask t;
  t.facts = {1, 2, 3};  // start, middle, goal: only their number matters here
  t.initial = {true, false, false};
  GroundAction a, b;
  a.pre = {0};
  a.add = {1};
  a.inst.cost = 10;
  b.pre = {1};
  b.add = {2};
  b.inst.cost = 5;
  t.actions = {a, b};
  t.goal = {2};
  const uint64_t state[2] = {1, 0};  // the start fact
  for (auto h : {HeuristicKind::kHadd, HeuristicKind::kHff, HeuristicKind::kHmax}) {
    ForwardRelaxed costs(t, h), unit(t, h, /*unit_costs=*/true);
    EXPECT_EQ(costs.estimate(state, nullptr), 15) << heuristic_name(h);
    EXPECT_EQ(unit.estimate(state, nullptr), 2) << heuristic_name(h);
  }
}

// Every heuristic of the registry (heuristics.def) has a progression
// factory: goal count counts the goal's facts a state lacks and never finds
// the goal unreachable; the relaxed ones price the same task as ForwardRelaxed.
TEST(Progression, TheRegistryMakesEveryHeuristicForStates) {
  GroundTask t;
  t.facts = {1, 2, 3, 4};  // start, middle, goal, a second goal no action adds
  t.initial = {true, false, false, false};
  GroundAction a, b;
  a.pre = {0};
  a.add = {1};
  b.pre = {1};
  b.add = {2};
  t.actions = {a, b};
  t.goal = {2};
  const uint64_t start[1] = {1}, middle[1] = {3}, done[1] = {7};
  for (HeuristicKind h : values_of(kHeuristicNames)) {
    auto made = make_state_heuristic(h, t, false);
    ASSERT_TRUE(made) << heuristic_name(h);
    EXPECT_EQ(made->estimate(done, nullptr), 0) << heuristic_name(h);
    EXPECT_GT(made->estimate(start, nullptr), 0) << heuristic_name(h);
  }
  auto count = make_state_heuristic(HeuristicKind::kGoalCount, t, false);
  EXPECT_EQ(count->estimate(start, nullptr), 1);
  EXPECT_EQ(count->estimate(done, nullptr), 0);
  for (auto h : {HeuristicKind::kHadd, HeuristicKind::kHff, HeuristicKind::kHmax}) {
    auto made = make_state_heuristic(h, t, false);
    EXPECT_EQ(made->estimate(start, nullptr), 2) << heuristic_name(h);
    EXPECT_EQ(made->estimate(middle, nullptr), 1) << heuristic_name(h);
  }
  t.goal = {2, 3};
  count = make_state_heuristic(HeuristicKind::kGoalCount, t, false);
  EXPECT_EQ(count->estimate(start, nullptr), 2);
  EXPECT_TRUE(count->unreachable_goal(start).empty());
  auto add = make_state_heuristic(HeuristicKind::kHadd, t, false);
  EXPECT_EQ(add->estimate(start, nullptr), kInfiniteCost);
  EXPECT_EQ(add->unreachable_goal(start), std::vector<uint32_t>{3});
}

}  // namespace
}  // namespace hpn::planner
