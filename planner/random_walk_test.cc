// Unit tests of random walks (random_walk.h), as `hpn record` takes them.
#include "planner/random_walk.h"

#include <gtest/gtest.h>

#include "planner/replay.h"
#include "planner/testing.h"

namespace hpn::planner {
namespace {

std::vector<std::string> names(Task& t, const std::vector<ValueId>& vs) {
  std::vector<std::string> out;
  out.reserve(vs.size());
  for (ValueId v : vs) out.push_back(t.print(v));
  return out;
}

TEST(RandomWalk, OptionsSplitApplicableFromRefused) {
  Fixture f(kBlocksDomain, kSussmanProblem);
  ASSERT_TRUE(f.task);
  RandomWalk w(*f.task, f.world, 0);
  std::vector<PrimitiveOption> ok, refused;
  w.options(&ok, &refused);
  std::vector<std::string> got;
  got.reserve(ok.size());
  for (const auto& o : ok) got.push_back(o.prim + "(" + names(*f.task, o.args)[0] + ")");
  // From the start: unstack c from a, or pick up b.
  ASSERT_EQ(ok.size(), 2u);
  EXPECT_EQ(std::set<std::string>(got.begin(), got.end()),
            (std::set<std::string>{"unstack(c)", "pickup(b)"}));
  EXPECT_FALSE(refused.empty());
  for (const auto& r : refused) EXPECT_FALSE(r.prim == "pickup" && names(*f.task, r.args)[0] == "b");
}

// Every recorded step replays in the domain (hpn validate's replay), each
// `after` is the next `before`, and refused steps do not run.
TEST(RandomWalk, StepsReplayAndRefusalsAreRefused) {
  Fixture f(kBlocksDomain, kSussmanProblem);
  ASSERT_TRUE(f.task);
  RandomWalk w(*f.task, f.world, 7);
  std::vector<PrimitiveStep> plan;
  std::vector<Lit> last;
  for (int i = 0; i < 30; ++i) {
    WalkStep s;
    ASSERT_TRUE(w.step(4, &s));
    if (i) {
      EXPECT_EQ(s.before, last);
    }
    EXPECT_NE(s.before, s.after);
    last = s.after;
    plan.push_back({s.prim, names(*f.task, s.args)});
    for (const auto& r : s.refused) {
      Fixture g(kBlocksDomain, kSussmanProblem);
      std::vector<PrimitiveStep> tried = plan;
      tried.back() = {r.prim, names(*f.task, r.args)};
      EXPECT_EQ(replay_primitives(*g.task, g.world, tried).failed, tried.size() - 1);
    }
  }
  Fixture g(kBlocksDomain, kSussmanProblem);
  EXPECT_EQ(replay_primitives(*g.task, g.world, plan).failed, plan.size());
}

TEST(RandomWalk, TheSameSeedWalksTheSameWay) {
  auto walk = [](uint64_t seed) {
    Fixture f(kBlocksDomain, kSussmanProblem);
    RandomWalk w(*f.task, f.world, seed);
    std::string out;
    WalkStep s;
    for (int i = 0; i < 20 && w.step(2, &s); ++i) {
      out += s.prim;
      for (const auto& a : names(*f.task, s.args)) out += " " + a;
      for (const auto& r : s.refused) out += " !" + r.prim;
      out += ";";
    }
    return out;
  };
  EXPECT_EQ(walk(3), walk(3));
  EXPECT_NE(walk(3), walk(4));
}

}  // namespace
}  // namespace hpn::planner
