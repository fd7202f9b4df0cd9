// Unit tests of derived fluents in the planner (axioms.h): the store holds
// what the rules derive, explanations name what makes a derived literal
// hold, and the forward search plans through them without a replan on every
// search and heuristic (a derived fact for false is free in the relaxation:
// without that, the goal below would look unreachable), and regression's
// "no plan" is decided forward.
#include <gtest/gtest.h>

#include "planner/hpn.h"
#include "planner/names.h"
#include "planner/search.h"
#include "planner/testing.h"

namespace hpn::planner {
namespace {

// A line of cells: lit when on or when the cell before is lit; dark when not lit.
const char* kLine = R"((define (domain line) (:requirements :adl :derived-predicates) (:types cell)
  (:predicates (next ?a ?b - cell) (on ?c - cell) (lit ?c - cell) (dark ?c - cell) (done))
  (:derived (lit ?c - cell) (or (on ?c) (exists (?b - cell) (and (next ?b ?c) (lit ?b)))))
  (:derived (dark ?c - cell) (not (lit ?c)))
  (:action switch-on :parameters (?c - cell) :precondition (not (on ?c)) :effect (on ?c))
  (:action switch-off :parameters (?c - cell) :precondition (on ?c) :effect (not (on ?c)))
  (:action finish :parameters () :precondition (lit c3) :effect (done))))";
const char* kProblem = R"((define (problem l) (:domain line) (:objects c1 c2 c3 - cell)
  (:init (next c1 c2) (next c2 c3) (on c1)) (:goal (and (done) (dark c1)))))";

TEST(Derived, TheStoreHoldsWhatTheRulesDerive) {
  Fixture f(kLine, kProblem);
  EXPECT_TRUE(f.task->holds(f.lit("lit", {"c3"}), f.world));
  EXPECT_TRUE(f.task->holds(f.lit("dark", {"c1"}, kFalse), f.world));
  // Explained: lit(c3) by on(c1); dark(c1) false by the same.
  std::vector<Lit> why;
  f.task->axioms.explain(f.lit("lit", {"c3"}), f.task->state.store, &why);
  EXPECT_EQ(why, (std::vector<Lit>{f.lit("on", {"c1"})}));
  why.clear();
  f.task->axioms.explain(f.lit("dark", {"c1"}, kFalse), f.task->state.store, &why);
  EXPECT_EQ(why, (std::vector<Lit>{f.lit("on", {"c1"})}));
}

TEST(Derived, ForwardPlansThroughThemOnEverySearch) {
  for (auto h : values_of(kHeuristicNames)) {
    for (auto s : {SearchKind::kAstar, SearchKind::kGbfs}) {
      Fixture f(kLine, kProblem);
      HpnOptions o;
      o.direction = Direction::kProgression;
      o.search = s;
      o.heuristic = h;
      RunResult r = run_hpn(*f.task, f.world, o);
      EXPECT_EQ(r.status, Outcome::kSolved) << heuristic_name(h) << " " << search_name(s);
      EXPECT_EQ(r.stats.replans, 0u) << heuristic_name(h);
      // Finish while c1 lights the line, then switch c1 off.
      EXPECT_EQ(r.stats.steps, 2u) << heuristic_name(h);
    }
  }
}

TEST(Derived, RegressionsNoPlanIsDecidedForward) {
  Fixture f(kLine, kProblem);
  HpnOptions o;
  o.direction = Direction::kRegression;
  RunResult r = run_hpn(*f.task, f.world, o);
  EXPECT_EQ(r.status, Outcome::kSolved);
  EXPECT_TRUE(r.final_holds);
}

}  // namespace
}  // namespace hpn::planner
