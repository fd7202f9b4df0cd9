// Unit tests of replaying a plan by its primitives (replay.h), as `hpn
// validate` does for .hpn problems.
#include "planner/replay.h"

#include <gtest/gtest.h>

#include "planner/testing.h"

namespace hpn::planner {
namespace {

TEST(Replay, AValidPlanRunsAndReachesTheGoal) {
  Fixture f(kBlocksDomain, kSussmanProblem);
  ASSERT_TRUE(f.task);
  ReplayOutcome r = replay_primitives(*f.task, f.world,
                                      {{"unstack", {"c", "a"}},
                                       {"putdown", {"c"}},
                                       {"PICKUP", {"B"}},
                                       {"stack", {"b", "c"}},
                                       {"pickup", {"a"}},
                                       {"stack", {"a", "b"}}});
  EXPECT_EQ(r.failed, 6u) << r.why;
  EXPECT_TRUE(f.task->holds_all(f.top(), f.world));
}

TEST(Replay, StopsAtTheFirstStepThatCannotRun) {
  Fixture f(kBlocksDomain, kSussmanProblem);
  ASSERT_TRUE(f.task);
  ReplayOutcome r = replay_primitives(*f.task, f.world, {{"unstack", {"c", "a"}}, {"pickup", {"b"}}});
  EXPECT_EQ(r.failed, 1u);
  EXPECT_EQ(r.why, "precondition Holding() = nothing (level 0) does not hold");
  Fixture g(kBlocksDomain, kSussmanProblem);
  EXPECT_EQ(replay_primitives(*g.task, g.world, {{"pickup", {"d"}}}).why, "unknown object 'd'");
  Fixture h(kBlocksDomain, kSussmanProblem);
  EXPECT_EQ(replay_primitives(*h.task, h.world, {{"fly", {"a"}}}).why, "no operator has the primitive 'fly'");
}

}  // namespace
}  // namespace hpn::planner
