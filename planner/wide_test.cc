// Unit tests of wide operators (ir::Operator::wide): a PDDL action of more
// effects than one operator per effect allows is one operator, and grounding
// finds it for any of its effects (Instantiator::instances_by_effect), with
// the parameters that effect leaves free ranging over their types; the
// regression search, which finds it for its target only, has its "no plan"
// decided forward.
#include <gtest/gtest.h>

#include <string>

#include "planner/hpn.h"
#include "planner/search.h"
#include "planner/testing.h"

namespace hpn::planner {
namespace {

// `empty ?b` marks the box used (its target: an unconditional add that binds
// ?b) and finishes each item in it: 2 effects per item, 261 in all.
const char* kBoxes = R"((define (domain boxes) (:requirements :adl) (:types box item)
  (:predicates (open ?b - box) (used ?b - box) (in ?x - item ?b - box) (raw ?x - item) (done ?x - item)
               (shipped))
  (:action empty :parameters (?b - box) :precondition (open ?b)
    :effect (and (used ?b) (forall (?x - item) (when (in ?x ?b) (and (done ?x) (not (raw ?x)))))))
  (:action ship :parameters () :precondition (and (done i77) (not (raw i130))) :effect (shipped))))";

std::string problem() {
  std::string objects, init;
  for (int i = 1; i <= 130; ++i) {
    objects += " i" + std::to_string(i);
    init += " (raw i" + std::to_string(i) + ") (in i" + std::to_string(i) + " b2)";
  }
  return "(define (problem p) (:domain boxes) (:objects b1 b2 - box" + objects + " - item) (:init (open b2)" +
         init + ") (:goal (shipped)))";
}

TEST(Wide, AnActionOfManyEffectsIsOneOperator) {
  Fixture f(kBoxes, problem());
  const ir::Module& m = f.c.module();
  size_t empties = 0;
  for (const auto& o : m.operators) {
    const std::string name = m.name(o.name);
    if (name.rfind("empty", 0) != 0) continue;
    ++empties;
    EXPECT_TRUE(o.wide);
    EXPECT_EQ(name, "empty");
    EXPECT_EQ(m.name(m.fluents[o.target.fluent.index()].name), "used");
  }
  EXPECT_EQ(empties, 1u);
  EXPECT_TRUE(m.wide);
  EXPECT_TRUE(m.regression_incomplete());
}

TEST(Wide, ForwardFindsItForASideEffect) {
  // ship needs done(i77) and not raw(i130): side effects of `empty b2` only.
  for (auto h : {HeuristicKind::kGoalCount, HeuristicKind::kHff}) {
    Fixture f(kBoxes, problem());
    HpnOptions o;
    o.direction = Direction::kProgression;
    o.heuristic = h;
    RunResult r = run_hpn(*f.task, f.world, o);
    ASSERT_EQ(r.status, Outcome::kSolved) << heuristic_name(h) << ": " << r.explanation;
    EXPECT_EQ(f.prims(r), (std::vector<std::string>{"empty(b2)", "ship()"}));
    EXPECT_EQ(r.stats.replans, 0u);
  }
}

TEST(Wide, RegressionsNoPlanIsDecidedForward) {
  Fixture f(kBoxes, problem());
  HpnOptions o;
  o.direction = Direction::kRegression;
  RunResult r = run_hpn(*f.task, f.world, o);
  EXPECT_EQ(r.status, Outcome::kSolved) << r.explanation;
  EXPECT_TRUE(r.final_holds);
}

TEST(Wide, AClosedBoxGivesNoPlan) {
  std::string p = problem();
  p.replace(p.find("(open b2)"), 9, "(open b1)");
  Fixture f(kBoxes, p);
  HpnOptions o;
  o.direction = Direction::kProgression;
  RunResult r = run_hpn(*f.task, f.world, o);
  EXPECT_EQ(r.status, Outcome::kNoPlan) << r.explanation;
}

// `visit ?d` finishes the planes scheduled that day: 70 adds under a static
// condition and a delete, 71 effects. Its target, done(p1), happens on d1
// only; visit(d2) stands for its other effects (without that, the instance
// was rejected and the goal had no plan).
const char* kVisits = R"((define (domain visits) (:requirements :adl) (:types day plane)
  (:predicates (today ?d - day) (sched ?p - plane ?d - day) (done ?p - plane))
  (:action visit :parameters (?d - day) :precondition (today ?d)
    :effect (and (not (today ?d)) (forall (?p - plane) (when (sched ?p ?d) (done ?p)))))))";

TEST(Wide, AnInstanceWhoseTargetNeverHappensStandsForTheOthers) {
  std::string objects, init;
  for (int i = 1; i <= 70; ++i) objects += " p" + std::to_string(i);
  const std::string p =
      "(define (problem v) (:domain visits) (:objects d1 d2 - day" + objects +
      " - plane) (:init (today d1) (today d2) (sched p1 d1) (sched p2 d2)) (:goal (done p2)))";
  for (auto d : {Direction::kProgression, Direction::kRegression}) {
    Fixture f(kVisits, p);
    RunResult r = f.run(d);
    ASSERT_EQ(r.status, Outcome::kSolved) << r.explanation;
    EXPECT_EQ(f.prims(r), (std::vector<std::string>{"visit(d2)"}));
  }
}

}  // namespace
}  // namespace hpn::planner
