// Unit tests of the answers "no plan" rests on, each of a class the
// differential harness (tests/differential/) or a user found wrong: an
// action that adds and deletes one atom, a literal only a side effect sets
// (the dead-end test and h_max), a no-plan's account of its search.
#include <gtest/gtest.h>

#include "planner/hpn.h"
#include "planner/search.h"
#include "planner/testing.h"

namespace hpn::planner {
namespace {

// `move ?f ?t` adds (at ?t) and deletes (at ?f): moving from a place to
// itself leaves (at ?f) true, as PDDL says (deletes before adds). The goal
// needs the robot away from `a` once, then back.
const char* kLoop = R"((define (domain loop)
  (:predicates (at ?p) (done))
  (:action move :parameters (?f ?t) :precondition (at ?f) :effect (and (at ?t) (not (at ?f))))
  (:action finish :parameters () :precondition (not (at a)) :effect (done)))
)";
const char* kLoopProblem = R"((define (problem p) (:domain loop) (:objects a b)
  (:init (at a)) (:goal (and (at a) (done))))
)";

TEST(NoPlan, AnActionThatAddsAndDeletesOneAtomLeavesItTrue) {
  for (Direction d : {Direction::kProgression, Direction::kRegression}) {
    for (auto h : {HeuristicKind::kHff, HeuristicKind::kHmax}) {
      Fixture f(kLoop, kLoopProblem);
      HpnOptions o;
      o.direction = d;
      o.heuristic = h;
      o.search = h == HeuristicKind::kHmax ? SearchKind::kAstar : SearchKind::kGbfs;
      RunResult r = run_hpn(*f.task, f.world, o);
      ASSERT_EQ(r.status, Outcome::kSolved) << r.explanation;
      // move(a, a) changes nothing: the shortest plan leaves and comes back.
      EXPECT_EQ(f.prims(r), (std::vector<std::string>{"move(a, b)", "finish()", "move(b, a)"}));
    }
  }
}

// No expansions at all (--max-expansions 0) is a limit, in either direction,
// unless the goal holds at the start: never "no plan" (a new user's trial).
TEST(NoPlan, NoExpansionBudgetIsALimit) {
  for (Direction d : {Direction::kProgression, Direction::kRegression}) {
    Fixture f(kLoop, kLoopProblem);
    HpnOptions o;
    o.direction = d;
    o.max_expansions = 0;
    RunResult r = run_hpn(*f.task, f.world, o);
    EXPECT_EQ(r.status, Outcome::kLimit) << r.explanation;
  }
}

TEST(NoPlan, ADeleteTargetUndoneByItsOwnAddIsNoAchiever) {
  Fixture f(kLoop, kLoopProblem);
  Rejections rej;
  Instantiator inst(*f.task, f.world, &rej);
  // move/2 achieves (at ?f) = false; for ?f = ?t = a its add keeps it true.
  ir::OperatorId del;
  for (size_t o = 0; o < f.c.module().operators.size(); ++o) {
    if (f.c.module().name(f.c.module().operators[o].name) == "move/2") del = ir::OperatorId(uint32_t(o));
  }
  ASSERT_TRUE(del.valid());
  ValueId a = f.task->object_values[0];
  AtomId at_a = f.task->atoms.intern(f.c.module().operators[del.index()].target.fluent, {a});
  std::vector<std::string> tos;
  inst.instances(del, Lit{at_a, kFalse}, f.top(), [&](StepInstance& s) {
    tos.push_back(f.task->print(s.prim_args[1]));
    for (const auto& e : s.effects)
      EXPECT_NE(e.args, std::vector<ValueId>{a}) << "an effect on at(a) left in";
  });
  EXPECT_EQ(tos, std::vector<std::string>{"b"});
  EXPECT_EQ(rej.total(Rejections::kOther), 1u);
}

// Carrying() = nothing is never a target: only Unload's side effect sets it.
const char* kDelivery = R"(domain delivery
type Package
type Room
fluent At(p: Package): Room?
fluent RobotAt(): Room?
fluent Carrying(): Package?
fluent Link(a: Room, b: Room): bool
operator Move(R: Room) achieves RobotAt() = R {
  exists F in objects(Room)
  pre 0: RobotAt() = F
  pre 0: Link(F, R)
  prim move(F, R)
}
operator Load(P: Package) achieves Carrying() = P {
  exists R in objects(Room)
  pre 0: At(P) = R
  pre 1: RobotAt() = R
  pre 0: Carrying() = nothing
  effect At(P) = nothing
  prim load(P, R)
}
operator Unload(P: Package, R: Room) achieves At(P) = R {
  pre 0: Carrying() = P
  pre 1: RobotAt() = R
  effect Carrying() = nothing
  prim unload(P, R)
}
)";
const char* kDeliveryProblem = R"(problem two for delivery
object p1, p2: Package
object r1, r2, r3: Room
init RobotAt() = r1, Carrying() = p1, At(p2) = r1
init Link(r1, r2), Link(r2, r1), Link(r2, r3), Link(r3, r2)
goal At(p1) = r3 and At(p2) = r2
)";

TEST(NoPlan, ALiteralOnlyASideEffectSetsIsNoDeadEnd) {
  for (bool dead_ends : {true, false}) {
    Fixture f(kDelivery, kDeliveryProblem);
    HpnOptions o;
    o.dead_ends = dead_ends;
    o.flat = true;
    RunResult r = run_hpn(*f.task, f.world, o);
    ASSERT_EQ(r.status, Outcome::kSolved) << dead_ends << ": " << r.explanation;
    EXPECT_EQ(r.steps.size(), 8u);
  }
}

TEST(NoPlan, ADeadEndJudgementIsConfirmedBeforeItIsReported) {
  // No plan at all (nothing links r3 back), so the judgement must be
  // confirmed and the explanation says so.
  std::string p = kDeliveryProblem;
  p.replace(p.find("goal At(p1) = r3"), 16, "goal At(p1) = r1");
  p.replace(p.find("Link(r3, r2)"), 12, "Link(r2, r2)");
  p.replace(p.find("RobotAt() = r1"), 14, "RobotAt() = r3");
  Fixture f(kDelivery, p);
  Levels flat = f.levels();
  SearchLimits lim;
  lim.dead_ends = true;
  PlanResult r = plan(*f.task, f.world, f.top(), flat, lim);
  ASSERT_EQ(r.status, PlanStatus::kNoPlan);
  ASSERT_FALSE(r.explanation.empty());
  EXPECT_EQ(r.explanation.front(), "the dead-end test's verdict was confirmed by a search without it");
  EXPECT_EQ(r.explanation.back().rfind("the search was exhaustive", 0), 0u) << r.explanation.back();
}

// Op0's side effect is the only way to F3() = o4, and F2(o3), Op0's
// target, enters a goal only by regressing F0(o3), which holds now: h_max
// priced F3() = o4 infinite and A* returned a plan of cost 7 for one of 5.
const char* kSideOnly = R"(domain gen
type Tb
fluent F0(p0: Tb): bool
fluent F1(p0: Tb): bool
fluent F2(p0: Tb): bool
fluent F3(): Tb?
operator Op0(A: Tb) achieves F2(A) = true {
  pre 1: F0(A) = true
  effect F3() = o4
  prim op0(A)
  cost 1
}
operator Op1(A: Tb) achieves F1(A) = true {
  pre 1: F0(o3) = true
  effect F2(A) = true
  prim op1(A)
  cost 3
}
operator Op2(A: Tb) achieves F0(A) = true {
  pre 0: F2(A) = true
  prim op2(A)
  cost 1
}
operator Op4(A: Tb) achieves F1(A) = true {
  prim op4(A)
  cost 3
}
operator Op5(A: Tb) achieves F1(A) = false {
  pre 1: F1(o4) = true
  pre 0: F2(A) = false
  pre 1: F1(A) = true
  effect F3() = A
  prim op5(A)
  cost 1
}
)";
const char* kSideOnlyProblem = R"(problem p for gen
object o3, o4: Tb
init F0(o3) = true, F0(o4) = true, F3() = nothing
goal F1(o4) = false and F3() = o4 and F1(o3) = true
)";

TEST(NoPlan, HmaxStaysAdmissibleForLiteralsOnlyASideEffectSets) {
  Fixture f(kSideOnly, kSideOnlyProblem);
  Levels flat = f.levels();
  SearchLimits lim;
  lim.heuristic = HeuristicKind::kHmax;
  PlanResult r = plan(*f.task, f.world, f.top(), flat, lim);
  ASSERT_EQ(r.status, PlanStatus::kFound);
  EXPECT_EQ(r.cost, 5);  // op0(o3), op2(o3), op1(o3): the regression optimum
}

// F1(o4) = true only a side effect sets (Op0's forall, after its own
// F1(o4) = false: the later wins). The dead-end test's judgement dropped
// the goal Op1 regresses to, and A* on h_max returned op2 (cost 3) for an
// optimum of 2: under A* on h_max only proofs prune.
const char* kJudged = R"(domain gen
type Ta
type Tb < Ta
type Tc
fluent F0(p0: Ta, p1: Tb): bool
fluent F1(p0: Tc): bool
operator Op0(A: Ta, B: Tb) achieves F0(A, B) = false {
  exists C in objects(Ta) - {A}
  pre 1: F0(C, B) = true
  pre 1: F0(B, o3) = false
  effect F1(o4) = false
  effect forall Q: Tc. F1(Q) = true
  prim op0(A, B, C)
  cost 1
}
operator Op1(A: Ta, B: Tb) achieves F0(A, B) = true {
  pre 1: F1(o4) = true
  prim op1(A, B)
  cost 1
}
operator Op2(A: Tb, B: Tb) achieves F0(A, B) = true {
  effect F0(A, o2) = true
  prim op2(A, B)
  cost 3
}
)";
const char* kJudgedProblem = R"(problem p for gen
object o0, o1: Ta
object o2, o3: Tb
object o4: Tc
init F0(o1, o2) = true, F0(o1, o3) = true, F0(o2, o2) = true
goal F0(o3, o2) = true and F0(o3, o3) = false and F0(o2, o2) = true
)";

TEST(NoPlan, NoJudgementCutsTheOptimumOfAStarOnHmax) {
  Fixture f(kJudged, kJudgedProblem);
  Levels flat = f.levels();
  SearchLimits lim;
  lim.heuristic = HeuristicKind::kHmax;
  lim.dead_ends = true;
  PlanResult r = plan(*f.task, f.world, f.top(), flat, lim);
  ASSERT_EQ(r.status, PlanStatus::kFound);
  EXPECT_EQ(r.cost, 2);  // op0(o3, o3, o1), then op1(o3, o2)
}

// `effect forall X: Room. Link(X, X) = false` clears the loops only: an atom
// whose two arguments differ is no match, so Link(r1, r2) is not clobbered
// and stays true; `Owner(X) = X` gives each room its own value.
const char* kForall = R"(domain loops
type Room
fluent Link(a: Room, b: Room): bool
fluent Owner(r: Room): Room?
fluent Done(): bool
operator Reset() achieves Done() = true {
  effect forall X: Room. Link(X, X) = false
  effect forall Y: Room. Owner(Y) = Y
  prim reset()
}
)";
const char* kForallProblem = R"(problem p for loops
object r1, r2: Room
init Link(r1, r1), Link(r1, r2), Link(r2, r2), Owner(r1) = r2, Owner(r2) = r1
goal Done() = true and Link(r1, r2) = true
)";

TEST(NoPlan, AForallEffectMatchesOneValueInEveryPlaceOfItsVariable) {
  for (Direction d : {Direction::kProgression, Direction::kRegression}) {
    Fixture f(kForall, kForallProblem);
    RunResult r = f.run(d);
    ASSERT_EQ(r.status, Outcome::kSolved) << r.explanation;
    EXPECT_EQ(f.prims(r), std::vector<std::string>{"reset()"});
    ir::FluentId link = f.fluent("Link"), owner = f.fluent("Owner");
    ValueId r1 = f.task->object_values[0], r2 = f.task->object_values[1];
    auto value = [&](ir::FluentId fl, std::vector<ValueId> args) {
      return f.task->stored_value(f.task->state.store, f.task->atoms.intern(fl, std::move(args)));
    };
    EXPECT_EQ(value(link, {r1, r1}), kFalse);
    EXPECT_EQ(value(link, {r2, r2}), kFalse);
    EXPECT_EQ(value(link, {r1, r2}), kTrue);
    EXPECT_EQ(value(owner, {r1}), r1);
    EXPECT_EQ(value(owner, {r2}), r2);
  }
}

// Unload's room needs the robot there at level 1, and nothing links r3:
// the abstract plan is found, its refinement finds none. Replanning the
// same abstract plan cannot help (nothing ran, nothing changed), so the
// frame plans flat and the run ends "no plan", not "failed" after every
// replan of the budget.
TEST(NoPlan, ARefinementThatCannotBeginEndsNoPlanNotTheReplanBudget) {
  std::string p = kDeliveryProblem;
  p.replace(p.find(", Link(r2, r3), Link(r3, r2)"), 28, "");
  Fixture f(kDelivery, p);
  HpnOptions o;
  RunResult r = run_hpn(*f.task, f.world, o);
  EXPECT_EQ(r.status, Outcome::kNoPlan) << r.explanation;
  EXPECT_LE(r.stats.replans, 2u);
  EXPECT_TRUE(r.steps.empty());
}

// Progression answers a root goal against a declared conflict as
// regression does: at once, naming it.
TEST(NoPlan, ProgressionReportsARootGoalAgainstAConflict) {
  Fixture f(read(HPN_SOURCE_DIR "/examples/blocks/domain.hpn"),
            read(HPN_SOURCE_DIR "/examples/blocks/impossible.hpn"));
  SearchLimits lim;
  lim.direction = Direction::kProgression;
  PlanResult r = plan(*f.task, f.world, f.top(), f.levels(), lim);
  ASSERT_EQ(r.status, PlanStatus::kNoPlan);
  EXPECT_EQ(r.expansions, 0u);
  std::string all;
  for (const auto& l : r.explanation) all += l + "\n";
  EXPECT_NE(all.find("the goal is inconsistent"), std::string::npos) << all;
}

// A delete that always happens beside a conditional add of its own atom:
// the delete holds afterwards where the add's condition fails (PDDL: adds
// win). Once a false no-plan: the step was rejected as one whose add keeps
// its target from holding, in grounding too.
std::string reset_domain(const std::string& condition) {
  return "(define (domain condadd) (:requirements :strips :typing :conditional-effects) (:types item)"
         " (:constants a - item) (:predicates (lit ?x - item) (ready ?x - item) (other ?x - item))"
         " (:action reset :parameters () :effect (and (not (lit a)) (when " +
         condition +
         " (lit a))))"
         " (:action prepare :parameters (?x - item) :effect (and (ready ?x) (other ?x))))";
}

TEST(NoPlan, ADeleteHappensWhereAConditionalAddOfItsAtomDoesNot) {
  const std::string p =
      "(define (problem p1) (:domain condadd) (:objects b - item) (:init (lit a))"
      " (:goal (not (lit a))))";
  for (const char* condition : {"(ready a)", "(and (ready a) (other a))"}) {
    for (Direction d : {Direction::kProgression, Direction::kRegression}) {
      Fixture f(reset_domain(condition), p);
      RunResult r = f.run(d);
      ASSERT_EQ(r.status, Outcome::kSolved) << condition << ": " << r.explanation;
      EXPECT_EQ(f.prims(r), std::vector<std::string>{"reset()"}) << condition;
    }
  }
  // Ready from the start, and nothing undoes it: the add always wins.
  const std::string ready =
      "(define (problem p2) (:domain condadd) (:objects b - item)"
      " (:init (lit a) (ready a) (other a)) (:goal (not (lit a))))";
  for (Direction d : {Direction::kProgression, Direction::kRegression}) {
    Fixture f(reset_domain("(ready a)"), ready);
    EXPECT_EQ(f.run(d).status, Outcome::kNoPlan);
  }
}

}  // namespace
}  // namespace hpn::planner
