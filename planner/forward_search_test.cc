// Unit tests of the progression search (forward_search.cc) on ground PDDL
// tasks: every search, heuristic and option finds a plan the symbolic world
// executes without a deviation, A* on h_max is as short as regression's,
// the improvement never lengthens a plan, an unreachable goal is explained,
// and symbolic .hpn tasks ground too.
#include <gtest/gtest.h>

#include "planner/hpn.h"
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
    for (auto h :
         {HeuristicKind::kGoalCount, HeuristicKind::kHmax, HeuristicKind::kHadd, HeuristicKind::kHff}) {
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

}  // namespace
}  // namespace hpn::planner
