// Landmarks (landmarks.h) on hand-built ground tasks: which facts are
// found, how they are ordered, and the count along a path.
#include "planner/landmarks.h"

#include <gtest/gtest.h>

namespace hpn::planner {
namespace {

// A task over `n` facts (their literals are never read here), with the
// start facts, the goal and actions given as (preconditions, adds).
using Actions = std::vector<std::pair<std::vector<uint32_t>, std::vector<uint32_t>>>;

GroundTask task_of(uint32_t n, const std::vector<uint32_t>& start, std::vector<uint32_t> goal,
                   const Actions& actions) {
  GroundTask t;
  t.facts.resize(n);
  t.initial.assign(n, false);
  for (uint32_t f : start) t.initial[f] = true;
  t.goal = std::move(goal);
  for (const auto& [pre, add] : actions) {
    GroundAction a;
    a.pre = pre;
    a.add = add;
    a.changed = add;
    t.actions.push_back(std::move(a));
  }
  return t;
}

std::vector<uint64_t> bits(uint32_t n, const std::vector<uint32_t>& facts) {
  std::vector<uint64_t> s(n / 64 + 1, 0);
  for (uint32_t f : facts) s[f / 64] |= uint64_t{1} << (f % 64);
  return s;
}

// 0 -> 1 -> 2 -> 3 (the goal): every fact is a landmark.
TEST(Landmarks, AChainIsAllLandmarks) {
  GroundTask t = task_of(4, {0}, {3}, {{{0}, {1}}, {{1}, {2}}, {{2}, {3}}});
  Landmarks lm(t, 1000000);
  EXPECT_EQ(lm.size(), 4u);
  std::vector<uint64_t> r(lm.words());
  auto s0 = bits(4, {0});
  lm.initial(s0.data(), r.data());
  EXPECT_EQ(lm.estimate(s0.data(), r.data()), 3);
}

// The goal 3 is reached through 1 or through 2: neither is a landmark, but
// 0 and 3 are.
TEST(Landmarks, AlternativesAreNotLandmarks) {
  GroundTask t = task_of(4, {0}, {3}, {{{0}, {1}}, {{0}, {2}}, {{1}, {3}}, {{2}, {3}}});
  Landmarks lm(t, 1000000);
  EXPECT_EQ(lm.size(), 2u);
  std::vector<uint64_t> r(lm.words());
  auto s0 = bits(4, {0});
  lm.initial(s0.data(), r.data());
  EXPECT_EQ(lm.estimate(s0.data(), r.data()), 1);
}

// A fact every achiever of the goal needs beside another is a landmark of
// the goal: 4 needs 1 and 2, which need 0 and 3 respectively.
TEST(Landmarks, EveryPreconditionOfTheOnlyAchiever) {
  GroundTask t = task_of(5, {0, 3}, {4}, {{{0}, {1}}, {{3}, {2}}, {{1, 2}, {4}}});
  Landmarks lm(t, 1000000);
  EXPECT_EQ(lm.size(), 5u);
}

// A landmark that holds before the landmarks ordered before it is not
// reached; reached later, a goal that no longer holds counts again.
TEST(Landmarks, OrderAndNeededAgain) {
  // 0 -> 1 -> 2, the goal both 1 and 2: 1 is ordered before 2.
  GroundTask t = task_of(3, {0}, {2, 1}, {{{0}, {1}}, {{1}, {2}}});
  Landmarks lm(t, 1000000);
  ASSERT_EQ(lm.size(), 3u);
  std::vector<uint64_t> r0(lm.words()), r1(lm.words()), r2(lm.words()), r3(lm.words());
  auto s0 = bits(3, {0});
  lm.initial(s0.data(), r0.data());
  EXPECT_EQ(lm.estimate(s0.data(), r0.data()), 2);  // 1 and 2
  // A state where 2 holds but 1 was never reached: 2 is not accepted.
  auto s_skip = bits(3, {0, 2});
  lm.progress(r0.data(), s_skip.data(), r1.data());
  EXPECT_EQ(lm.estimate(s_skip.data(), r1.data()), 2);
  // The path 0, {0,1}, {0,1,2}: all reached, count 0.
  auto s1 = bits(3, {0, 1});
  auto s2 = bits(3, {0, 1, 2});
  lm.progress(r0.data(), s1.data(), r1.data());
  EXPECT_EQ(lm.estimate(s1.data(), r1.data()), 1);
  lm.progress(r1.data(), s2.data(), r2.data());
  EXPECT_EQ(lm.estimate(s2.data(), r2.data()), 0);
  // Then goal 1 lost: needed again.
  auto s3 = bits(3, {0, 2});
  lm.progress(r2.data(), s3.data(), r3.data());
  EXPECT_EQ(lm.estimate(s3.data(), r3.data()), 1);
}

// Conditional effects are relaxed units with the condition among the
// preconditions: the goal 2 comes only from action 0's effect when 1.
TEST(Landmarks, ConditionalEffectsNeedTheirCondition) {
  GroundTask t = task_of(3, {0}, {2}, {{{0}, {1}}, {{0}, {}}});
  ConditionalEffect c;
  c.when = {1};
  c.add = 2;
  c.changed = {2};
  t.actions[1].cond.push_back(c);
  Landmarks lm(t, 1000000);
  EXPECT_EQ(lm.size(), 3u);
}

// An unreachable goal, or a budget too small, gives no landmarks (and a
// count of 0).
TEST(Landmarks, NoneWhenUnreachableOrOverBudget) {
  GroundTask unreachable = task_of(3, {0}, {2}, {{{0}, {1}}});
  EXPECT_EQ(Landmarks(unreachable, 1000000).size(), 0u);
  GroundTask chain = task_of(4, {0}, {3}, {{{0}, {1}}, {{1}, {2}}, {{2}, {3}}});
  EXPECT_EQ(Landmarks(chain, 2).size(), 0u);
  // Past the deadline (--timeout): none either.
  EXPECT_EQ(Landmarks(chain, 1000000, std::chrono::steady_clock::now() - std::chrono::seconds(1)).size(), 0u);
  EXPECT_EQ(Landmarks(chain, 1000000).size(), 4u);
}

}  // namespace
}  // namespace hpn::planner
