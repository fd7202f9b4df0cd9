// Unit tests of the planner: unification, regression and clobbering,
// conflicts, search limits, abstraction levels, replanning and determinism.
#include <gtest/gtest.h>

#include <fstream>
#include <functional>
#include <sstream>

#include "frontend/compile.h"
#include "planner/hpn.h"
#include "planner/instantiate.h"
#include "planner/search.h"
#include "planner/symbolic_world.h"
#include "planner/task.h"
#include "planner/testing.h"

namespace hpn::planner {
namespace {

const std::string kBlocks = read(HPN_SOURCE_DIR "/examples/blocks/domain.hpn");
const std::string kBlocksHier = read(HPN_SOURCE_DIR "/examples/blocks/blocks_hier.hpn");
const std::string kSussman = read(HPN_SOURCE_DIR "/examples/blocks/problem.hpn");

TEST(Goal, CanonicalAndHashed) {
  uint64_t x = Lit{1, 2}.packed(), y = Lit{3, 1}.packed(), z = Lit{5, 2}.packed();
  Goal a({z, y, z, x}), b({x, y, z});
  EXPECT_EQ(a.lits(), (std::vector<uint64_t>{x, y, z}));
  EXPECT_EQ(a, b);
  EXPECT_EQ(a.hash(), b.hash());
  EXPECT_FALSE(a.has_builtin_conflict());
  EXPECT_TRUE(Goal({Lit{7, 1}.packed(), Lit{7, 2}.packed()}).has_builtin_conflict());
}

TEST(Unify, VariablesUnifyOnlyWithTheirType) {
  const std::string dom = R"(domain d
type Object
type Dish < Object
fluent Clean(o: Object): bool
operator WashDish(D: Dish) achieves Clean(D) { prim wash(D) }
)";
  Fixture f(dom, "problem p for d\nobject cup: Dish\nobject rock: Object\ngoal Clean(cup) and Clean(rock)\n");
  Instantiator inst(*f.task, f.world, nullptr);
  Goal g = f.top();
  int unified = 0;
  for (size_t i = 0; i < g.size(); ++i) {
    unified += inst.instances(ir::OperatorId(0), g.at(i), g, [](StepInstance&) {}) ? 1 : 0;
  }
  EXPECT_EQ(unified, 1);  // only the dish
  PlanResult p = plan(*f.task, f.world, g, f.levels(), SearchLimits{});
  EXPECT_EQ(p.status, PlanStatus::kNoPlan);
  ASSERT_FALSE(p.explanation.empty());
  EXPECT_EQ(p.explanation[0], "no operator achieves Clean(rock) = true");
}

TEST(Regress, SideEffectsClobberAndAchieve) {
  // Paint clobbers Dry; Dry must therefore be achieved after Paint.
  const std::string dom = R"(domain d
type Object
fluent Painted(o: Object): bool
fluent Dry(o: Object): bool
operator Paint(O: Object) achieves Painted(O) {
  effect Dry(O) = false
  prim paint(O)
}
operator Wait(O: Object) achieves Dry(O) { prim wait(O) }
)";
  Fixture f(dom, "problem p for d\nobject a: Object\ninit Dry(a)\ngoal Dry(a) and Painted(a)\n");
  RunResult r = run_hpn(*f.task, f.world, HpnOptions{});
  EXPECT_EQ(r.status, Outcome::kSolved);
  EXPECT_EQ(f.prims(r), (std::vector<std::string>{"paint(a)", "wait(a)"}));
}

TEST(Regress, QuantifiedSideEffectIsAPattern) {
  const std::string dom = R"(domain d
type Object
fluent Marked(o: Object): bool
fluent Reset(): bool
operator Clear achieves Reset() {
  effect forall X: Object. Marked(X) = false
  prim clear()
}
operator Mark(O: Object) achieves Marked(O) { prim mark(O) }
)";
  Fixture f(dom, "problem p for d\nobject a, b: Object\ngoal Marked(a) and Reset()\n");
  RunResult r = run_hpn(*f.task, f.world, HpnOptions{});
  ASSERT_EQ(r.status, Outcome::kSolved) << r.explanation;
  EXPECT_EQ(f.prims(r), (std::vector<std::string>{"clear()", "mark(a)"}));
}

TEST(Search, ConflictsPruneAndInconsistentGoalsFail) {
  Fixture f(kBlocks,
            "problem p for blocks\nobject a, b: Block\ninit Holding() = nothing, OnTable(a), OnTable(b), "
            "Clear(a), Clear(b)\ngoal On(a, b) and OnTable(b)\n");
  PlanResult p = plan(*f.task, f.world, f.top(), f.levels(), SearchLimits{});
  ASSERT_EQ(p.status, PlanStatus::kFound);
  EXPECT_EQ(p.steps.size(), 2u);
  // On(a, b) and On(b, a): no operator order can make both true; conflicts prune every preimage.
  Fixture g(kBlocks,
            "problem p for blocks\nobject a, b, c: Block\ninit Holding() = nothing, OnTable(a), OnTable(b), "
            "OnTable(c), Clear(a), Clear(b), Clear(c)\ngoal On(a, c) and On(b, c)\n");
  PlanResult q = plan(*g.task, g.world, g.top(), g.levels(), SearchLimits{});
  EXPECT_EQ(q.status, PlanStatus::kNoPlan);
  ASSERT_FALSE(q.explanation.empty());
  EXPECT_NE(q.explanation[0].find("the goal is inconsistent"), std::string::npos);
}

TEST(Search, ExpansionLimit) {
  Fixture f(kBlocks, kSussman);
  SearchLimits lim;
  lim.max_expansions = 2;
  PlanResult p = plan(*f.task, f.world, f.top(), f.levels(), lim);
  EXPECT_EQ(p.status, PlanStatus::kExpansionLimit);
  HpnOptions o;
  o.max_expansions = 2;
  Fixture g(kBlocks, kSussman);
  RunResult r = run_hpn(*g.task, g.world, o);
  EXPECT_EQ(r.status, Outcome::kLimit);
}

TEST(Search, SussmanOptimalFlat) {
  Fixture f(kBlocks, kSussman);
  RunResult r = run_hpn(*f.task, f.world, HpnOptions{});
  ASSERT_EQ(r.status, Outcome::kSolved);
  EXPECT_EQ(f.prims(r), (std::vector<std::string>{"unstack(c, a)", "putdown(c)", "pickup(b)", "stack(b, c)",
                                                  "pickup(a)", "stack(a, b)"}));
  EXPECT_EQ(r.stats.problems, 1u);
}

// The Sussman anomaly for the domain with levels.
std::string sussman_hier() {
  std::string prob = kSussman;
  prob.replace(prob.find("for blocks"), 10, "for blocks_hier");
  return prob;
}

TEST(Hpn, LevelsRefineRecursively) {
  const std::string prob = sussman_hier();
  Fixture f(kBlocksHier, prob);
  HpnOptions hier;
  hier.peephole = false;  // the recursion itself, not the flat plan that replaces it
  RunResult r = run_hpn(*f.task, f.world, hier);
  ASSERT_EQ(r.status, Outcome::kSolved) << r.explanation;
  EXPECT_GT(r.stats.problems, 1u);
  EXPECT_FALSE(r.tree.children.empty());
  bool deeper = false;
  for (const auto& s : r.steps) deeper = deeper || s.depth > 0;
  EXPECT_TRUE(deeper);
  // --flat on the same domain: one PLAN call, the optimal plan.
  Fixture g(kBlocksHier, prob);
  HpnOptions flat;
  flat.flat = true;
  RunResult q = run_hpn(*g.task, g.world, flat);
  EXPECT_EQ(q.stats.problems, 1u);
  EXPECT_EQ(q.steps.size(), 6u);
}

// The tree records which executed steps each node made, nested in its
// parent's; on_step is told every step, once its effects are applied.
TEST(Hpn, TreeNodesKnowTheirStepsAndEachStepIsTold) {
  const std::string prob = sussman_hier();
  Fixture f(kBlocksHier, prob);
  HpnOptions o;
  o.peephole = false;
  o.fail_rate = 0.2;
  o.seed = 3;
  std::vector<bool> told;
  o.on_step = [&](const ExecutedStep& s) { told.push_back(s.ok); };
  RunResult r = run_hpn(*f.task, f.world, o);
  ASSERT_EQ(r.status, Outcome::kSolved) << r.explanation;
  ASSERT_EQ(told.size(), r.steps.size());
  for (size_t i = 0; i < told.size(); ++i) EXPECT_EQ(told[i], r.steps[i].ok);
  EXPECT_EQ(r.tree.first_step, 0u);
  EXPECT_EQ(r.tree.end_step, r.steps.size());
  std::function<void(const TreeNode&)> nested = [&](const TreeNode& n) {
    EXPECT_LE(n.first_step, n.end_step);
    size_t at = n.first_step;
    for (const auto& c : n.children) {
      EXPECT_GE(c.first_step, at);  // children in order, inside their parent
      EXPECT_LE(c.end_step, n.end_step);
      at = c.end_step;
      nested(c);
    }
  };
  nested(r.tree);
  EXPECT_FALSE(r.tree.children.empty());
}

TEST(Hpn, PeepholeReplacesAnAbstractPlanByAShorterFlatOne) {
  const std::string prob = sussman_hier();
  // Without it: the abstract order Stack(b, c), Stack(a, b) costs 10 steps.
  Fixture f(kBlocksHier, prob);
  HpnOptions off;
  off.peephole = false;
  RunResult r = run_hpn(*f.task, f.world, off);
  ASSERT_EQ(r.status, Outcome::kSolved);
  EXPECT_EQ(r.steps.size(), 10u);
  EXPECT_EQ(r.stats.peephole.plans, 0u);
  // With it (the default): the flat plan of 6 is found within its budget and adopted.
  Fixture g(kBlocksHier, prob);
  RunResult q = run_hpn(*g.task, g.world, HpnOptions{});
  ASSERT_EQ(q.status, Outcome::kSolved);
  EXPECT_EQ(q.steps.size(), 6u);
  EXPECT_EQ(q.stats.peephole.plans, 1u);
  EXPECT_EQ(q.stats.peephole.adopted, 1u);
  EXPECT_GT(q.stats.peephole.expansions, 0u);
  EXPECT_EQ(q.tree.peephole, PeepholeResult::kAdopted);
}

// A world that refuses the first `refusals` executions, then behaves.
class FlakyWorld : public SymbolicWorld {
 public:
  FlakyWorld(Task& task, int refusals) : SymbolicWorld(task), refusals_(refusals) {}
  ExecResult execute(const StepInstance& s) override {
    if (refusals_ > 0) {
      --refusals_;
      return ExecResult{false, "the gripper slipped"};
    }
    return SymbolicWorld::execute(s);
  }

 private:
  int refusals_;
};

TEST(Hpn, ReplansAfterARefusedStep) {
  Fixture f(kBlocks, kSussman);
  FlakyWorld world(*f.task, 1);
  RunResult r = run_hpn(*f.task, world, HpnOptions{});
  ASSERT_EQ(r.status, Outcome::kSolved);
  EXPECT_EQ(r.stats.replans, 1u);
  EXPECT_EQ(f.prims(r)[0], "unstack(c, a) [failed]");
  EXPECT_EQ(r.stats.steps, 7u);
}

TEST(Hpn, ReplanBudgetEndsTheRun) {
  Fixture f(kBlocks, kSussman);
  FlakyWorld world(*f.task, 1000);
  HpnOptions o;
  o.max_replans = 3;
  RunResult r = run_hpn(*f.task, world, o);
  EXPECT_EQ(r.status, Outcome::kFailed);
  EXPECT_EQ(r.stats.replans, 3u);
  EXPECT_NE(r.explanation.find("replanning budget of 3"), std::string::npos);
  EXPECT_NE(r.explanation.find("the gripper slipped"), std::string::npos);
  EXPECT_FALSE(r.final_holds);
}

// A world in which primitive `a` works but breaks something the plan keeps:
// it sets Broken(), which the goal wants false.
class TrickWorld : public SymbolicWorld {
 public:
  using SymbolicWorld::SymbolicWorld;
  ExecResult execute(const StepInstance& s) override {
    Task& t = task_;
    ExecResult r = SymbolicWorld::execute(s);
    if (r.ok && t.module.name(s.prim) == "a") {
      for (size_t f = 0; f < t.module.fluents.size(); ++f) {
        if (t.module.name(t.module.fluents[f].name) == "Broken") {
          t.state.store.set(t.atoms.intern(ir::FluentId(static_cast<uint32_t>(f)), std::vector<ValueId>{}),
                            kTrue);
        }
      }
    }
    return r;
  }
};

TEST(Hpn, AChoiceThatRanButMissedItsGoalIsNotRepeated) {
  const std::string dom = R"(domain trick
fluent G(): bool
fluent Broken(): bool
operator A achieves G() { prim a }
operator B achieves G() {
  prim b
  cost 1.5
}
operator Fix achieves Broken() = false {
  effect G() = false
  prim fix
}
)";
  Fixture f(dom, "problem p for trick\ninit Broken() = false\ngoal G(), Broken() = false\n");
  ASSERT_TRUE(f.task);
  TrickWorld world(*f.task);
  RunResult r = run_hpn(*f.task, world, HpnOptions{});
  // A first (cheaper), which breaks things; then a fix and B, since A now
  // costs 1 + 1: without the charge, fix and A would repeat until the
  // replanning budget ran out.
  ASSERT_EQ(r.status, Outcome::kSolved) << r.explanation;
  EXPECT_EQ(f.prims(r), (std::vector<std::string>{"a()", "fix()", "b()"}));
  EXPECT_EQ(r.stats.replans, 1u);
}

TEST(Hpn, InjectedFaultsAreSeededAndDeterministic) {
  auto once = [&](uint64_t seed) {
    Fixture f(kBlocks, kSussman);
    HpnOptions o;
    o.fail_rate = 0.3;
    o.seed = seed;
    RunResult r = run_hpn(*f.task, f.world, o);
    EXPECT_EQ(r.status, Outcome::kSolved);
    return f.prims(r);
  };
  EXPECT_EQ(once(4), once(4));
  bool differs = false;
  for (uint64_t s = 0; s < 8 && !differs; ++s) differs = once(s) != once(s + 1);
  EXPECT_TRUE(differs);
}

TEST(Hpn, DefinitionalStepsAreNotPrinted) {
  const std::string dom = R"(domain d
type Object
fluent Clean(o: Object): bool
fluent Ready(o: Object): bool
fluent Done(o: Object): bool
operator Finish(O: Object) achieves Done(O) {
  pre: Clean(O)
  pre: Ready(O)
  prim none
}
operator Wash(O: Object) achieves Clean(O) { prim wash(O) }
operator Prepare(O: Object) achieves Ready(O) { prim prepare(O) }
)";
  Fixture f(dom, "problem p for d\nobject a: Object\ngoal Done(a)\n");
  RunResult r = run_hpn(*f.task, f.world, HpnOptions{});
  ASSERT_EQ(r.status, Outcome::kSolved) << r.explanation;
  EXPECT_EQ(r.stats.steps, 2u);
  EXPECT_EQ(r.steps.size(), 2u);
}

TEST(Hpn, AlreadyTrueGoalNeedsNoPlan) {
  Fixture f(kBlocks,
            "problem p for blocks\nobject a: Block\ninit Holding() = nothing, OnTable(a), Clear(a)\ngoal "
            "OnTable(a)\n");
  RunResult r = run_hpn(*f.task, f.world, HpnOptions{});
  EXPECT_EQ(r.status, Outcome::kSolved);
  EXPECT_EQ(r.stats.problems, 0u);
  EXPECT_TRUE(r.steps.empty());
}

// A plan whose steps carry a quantified side effect is still shortened by
// action elimination: simulated as execution applies it, over every atom
// it matches. (Visited(c) is only a side effect of Drive: regression reaches
// TruckAt() = c through Unload's precondition, then needs Load again, and
// those last two steps change nothing; found by a new user.)
TEST(Hpn, EliminationShortensPlansWithQuantifiedEffects) {
  const char* dom = R"(domain deliv

type Place
type Parcel

fluent TruckAt(): Place
fluent At(p: Parcel, l: Place): bool
fluent Loaded(p: Parcel): bool
fluent Road(a: Place, b: Place): bool
fluent Fueled(): bool
fluent Depot(l: Place): bool
fluent Visited(l: Place): bool

conflict Loaded(P), At(P, L)

operator Drive(To: Place)
  achieves TruckAt() = To
{
  exists From in objects(Place) - {To}
  pre 0: TruckAt() = From
  pre 0: Road(From, To)
  pre 1: Fueled()
  effect Fueled() = false
  effect Visited(To)
  prim drive(From, To)
}

operator Refuel achieves Fueled() {
  exists L in { L for Depot(L) in start }
  pre 0: TruckAt() = L
  prim refuel(L)
}

operator Load(P: Parcel)
  achieves Loaded(P)
{
  exists L in objects(Place)
  pre 0: At(P, L)
  pre 1: TruckAt() = L
  effect At(P, L) = false
  prim load(P, L)
}

operator Unload(P: Parcel, L: Place)
  achieves At(P, L)
{
  pre 0: Loaded(P)
  pre 1: TruckAt() = L
  effect Loaded(P) = false
  prim unload(P, L)
}

operator Clean(L: Place)
  achieves Visited(L) = false
{
  pre 0: TruckAt() = L
  effect forall P: Parcel. Loaded(P) = false
  prim sweep(L)
}
)";
  const char* prob = R"(problem visit for deliv

object depot, a, b, c: Place
object x, y: Parcel

init TruckAt() = depot
init Road(depot, a), Road(a, depot), Road(a, b), Road(b, a), Road(b, c), Road(c, b)
init Depot(depot), Depot(a), Depot(b), Depot(c), Fueled()
init At(x, a), At(y, b), Visited(a)
goal Visited(c) and not Visited(a) and Loaded(x)
)";
  for (bool eliminate : {true, false}) {
    Fixture f(dom, prob);
    HpnOptions o;
    o.flat = true;
    o.eliminate = eliminate;
    RunResult r = run_hpn(*f.task, f.world, o);
    ASSERT_EQ(r.status, Outcome::kSolved) << r.explanation;
    std::vector<std::string> shortest{"drive(depot, a)", "refuel(a)", "sweep(a)",   "load(x, a)",
                                      "drive(a, b)",     "refuel(b)", "drive(b, c)"};
    if (eliminate) {
      EXPECT_EQ(f.prims(r), shortest);
    } else {
      EXPECT_GT(r.steps.size(), shortest.size());
    }
  }
}

// A PDDL action's operators (one per effect) are one line of a no-plan's
// account, under the action's name, and its equalities are named as such.
TEST(Search, APddlNoPlanNamesActionsAsWritten) {
  const char* dom = R"((define (domain ferry) (:requirements :strips :equality)
  (:predicates (at ?c ?p) (ferry-at ?p))
  (:action sail :parameters (?from ?to) :precondition (and (ferry-at ?from) (not (= ?from ?to)))
     :effect (and (ferry-at ?to) (not (ferry-at ?from))))
  (:action carry :parameters (?c ?from ?to) :precondition (and (at ?c ?from) (ferry-at ?from) (= ?from ?to))
     :effect (and (at ?c ?to) (not (at ?c ?from)))))
)";
  const char* prob = R"((define (problem p) (:domain ferry) (:objects car north south)
  (:init (at car north) (ferry-at north)) (:goal (at car south))))";
  Fixture f(dom, prob);
  SearchLimits lim;
  lim.direction = Direction::kRegression;
  PlanResult r = plan(*f.task, f.world, f.top(), f.levels(), lim);
  ASSERT_EQ(r.status, PlanStatus::kNoPlan);
  std::string all;
  for (const auto& l : r.explanation) all += l + "\n";
  EXPECT_NE(
      all.find("action sail rejected: its equality preconditions do not hold (6x)\naction carry rejected: "),
      std::string::npos)
      << all;
  EXPECT_EQ(all.find("/1"), std::string::npos) << all;
  EXPECT_EQ(all.find("_eq"), std::string::npos) << all;
}

// --timeout counts from HpnOptions::started (`hpn solve` sets when the
// command began): time spent before the run, reading and translating, is
// spent from it.
TEST(Hpn, TheTimeoutCountsFromWhenTheCommandBegan) {
  Fixture f(kBlocks, kSussman);
  HpnOptions o;
  o.timeout_seconds = 5;
  o.started = Clock::now() - std::chrono::seconds(6);
  RunResult r = run_hpn(*f.task, f.world, o);
  EXPECT_EQ(r.status, Outcome::kLimit) << r.explanation;
  EXPECT_NE(r.explanation.find("time limit"), std::string::npos) << r.explanation;
  Fixture g(kBlocks, kSussman);
  o.started = Clock::now() - std::chrono::seconds(1);
  EXPECT_EQ(run_hpn(*g.task, g.world, o).status, Outcome::kSolved);
}

// An explanation names a goal by its first 16 literals and counts the rest.
TEST(Hpn, ALongGoalIsNamedByItsFirstLiterals) {
  std::string objects, goal;
  for (int i = 0; i < 20; ++i) {
    objects += std::string(i ? ", " : "") + "o" + std::to_string(i);
    goal += std::string(i ? " and " : "") + "Lit(o" + std::to_string(i) + ")";
  }
  Fixture f(
      "domain d\ntype Lamp\nfluent Lit(l: Lamp): bool\nfluent Wired(l: Lamp): bool\n"
      "operator Switch(L: Lamp)\n  achieves Lit(L)\n{\n  pre: Wired(L)\n  prim switch(L)\n}\n",
      "problem p for d\nobject " + objects + ": Lamp\ngoal " + goal + "\n");
  HpnOptions o;
  RunResult r = run_hpn(*f.task, f.world, o);
  EXPECT_EQ(r.status, Outcome::kNoPlan) << r.explanation;
  EXPECT_NE(r.explanation.find("Lit(o15) = true, ... (4 more)}"), std::string::npos) << r.explanation;
  EXPECT_EQ(r.explanation.find("Lit(o16)"), std::string::npos) << r.explanation;
}

// Past its deadline a task stops reading the problem's init and says so:
// the pipeline reports E0811 rather than planning from part of a state.
TEST(Hpn, ATaskBuiltPastItsDeadlineIsIncomplete) {
  Fixture f(kBlocks, kSussman);
  Task late(f.c.module(), Clock::now() - std::chrono::seconds(1));
  EXPECT_TRUE(late.incomplete());
  Task in_time(f.c.module(), Clock::now() + std::chrono::seconds(60));
  EXPECT_FALSE(in_time.incomplete());
  EXPECT_FALSE(f.task->incomplete());
}

}  // namespace
}  // namespace hpn::planner
