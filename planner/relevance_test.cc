// Unit tests of the ground task's relevance closure (grounding.cc) where a
// literal matters by its other value: a step needed only to keep a
// conditional effect off, or to make a negated derived fluent hold. Both
// were false "no plan" answers of the forward search (found by a new-user
// trial): the closure had the condition's and the rule body's facts, not
// their negations, so the step that makes them false was never grounded.
#include <gtest/gtest.h>

#include "planner/hpn.h"
#include "planner/testing.h"

namespace hpn::planner {
namespace {

RunResult solve(const char* domain, const char* problem, Direction d) {
  Fixture f(domain, problem);
  HpnOptions o;
  o.direction = d;
  return run_hpn(*f.task, f.world, o);
}

// do-a's conditional delete of g2 must be kept off: clear x first.
const char* kKeepOff = R"((define (domain keep-off) (:requirements :conditional-effects)
  (:predicates (g1) (g2) (x))
  (:action do-a :parameters () :effect (and (g1) (when (x) (not (g2)))))
  (:action do-b :parameters () :precondition (x) :effect (and (g2) (not (g1))))
  (:action clear-x :parameters () :precondition (x) :effect (not (x)))))";
const char* kKeepOffProblem = "(define (problem p) (:domain keep-off) (:init (x)) (:goal (and (g1) (g2))))";

// (not (danger)) holds once x does not: clear x first.
const char* kNegated = R"((define (domain negated) (:requirements :negative-preconditions :derived-predicates)
  (:predicates (g1) (x) (danger))
  (:derived (danger) (x))
  (:action do-a :parameters () :precondition (not (danger)) :effect (g1))
  (:action clear-x :parameters () :precondition (x) :effect (not (x)))))";
const char* kNegatedProblem = "(define (problem p) (:domain negated) (:init (x)) (:goal (g1)))";

TEST(Relevance, AStepThatKeepsAConditionalEffectOffIsGrounded) {
  for (auto d : {Direction::kProgression, Direction::kRegression}) {
    RunResult r = solve(kKeepOff, kKeepOffProblem, d);
    EXPECT_EQ(r.status, Outcome::kSolved);
    EXPECT_TRUE(r.final_holds);
    EXPECT_EQ(r.stats.steps, 3u);  // do-b, clear-x, do-a
  }
}

TEST(Relevance, AStepThatMakesANegatedDerivedFluentHoldIsGrounded) {
  for (auto d : {Direction::kProgression, Direction::kRegression}) {
    RunResult r = solve(kNegated, kNegatedProblem, d);
    EXPECT_EQ(r.status, Outcome::kSolved);
    EXPECT_TRUE(r.final_holds);
    EXPECT_EQ(r.stats.steps, 2u);  // clear-x, do-a
  }
}

}  // namespace
}  // namespace hpn::planner
