// Unit tests of the informed search: heuristic values, optimality of A* on
// h_max, every search and heuristic finding valid plans, static literals,
// h^2 mutexes and PDDL invariants, and the memory limit.
#include "planner/search.h"

#include <gtest/gtest.h>

#include "planner/action_elimination.h"
#include "planner/heuristic.h"
#include "planner/mutex.h"
#include "planner/names.h"
#include "planner/testing.h"

namespace hpn::planner {
namespace {

const std::string kBlocks = read(HPN_SOURCE_DIR "/examples/blocks/domain.hpn");
const std::string kSussman = read(HPN_SOURCE_DIR "/examples/blocks/problem.hpn");

// A tower of four to be reversed: d on c on b on a, goal a on b on c on d.
const std::string kReverse =
    "problem rev for blocks\nobject a, b, c, d: Block\n"
    "init Holding() = nothing, OnTable(a), On(b, a), On(c, b), On(d, c), Clear(d)\n"
    "goal On(a, b) and On(b, c) and On(c, d)\n";

const std::string kGripperProblem = R"((define (problem g2) (:domain gripper-strips)
   (:objects rooma roomb b1 b2 b3 left right)
   (:init (room rooma) (room roomb) (ball b1) (ball b2) (ball b3) (gripper left) (gripper right)
          (at-robby rooma) (free left) (free right) (at b1 rooma) (at b2 rooma) (at b3 rooma))
   (:goal (and (at b1 roomb) (at b2 roomb) (at b3 roomb))))
)";

Lit lit(Fixture& f, const std::string& fluent, const std::vector<std::string>& args, bool value = true) {
  const ir::Module& m = f.c.module();
  ir::FluentId fid;
  for (size_t i = 0; i < m.fluents.size(); ++i) {
    if (m.name(m.fluents[i].name) == fluent) fid = ir::FluentId(static_cast<uint32_t>(i));
  }
  std::vector<ValueId> vals;
  for (const auto& a : args) {
    for (size_t i = 0; i < f.task->object_names.size(); ++i) {
      if (f.task->object_names[i] == a) vals.push_back(f.task->object_values[i]);
    }
  }
  return Lit{f.task->atoms.intern(fid, vals), f.task->values.boolean(value)};
}

size_t plan_length_of(const std::string& domain, const std::string& problem) {
  Fixture f(domain, problem);
  SearchLimits lim;
  lim.search = SearchKind::kGbfs;
  lim.heuristic = HeuristicKind::kHff;
  PlanResult p = plan(*f.task, f.world, f.top(), f.levels(), lim);
  EXPECT_EQ(p.status, PlanStatus::kFound);
  return p.steps.size();
}

double estimate(HeuristicKind kind, Fixture& f, const Goal& g) {
  Levels levels = f.levels();
  Instantiator inst(*f.task, f.world, nullptr);
  InstanceCache cache(*f.task, inst);
  return make_heuristic(kind, *f.task, f.world, levels, g, cache)->estimate(g);
}

TEST(Heuristic, ValuesOnSussman) {
  Fixture f(kBlocks, kSussman);
  Goal g = f.top();  // On(a, b), On(b, c): both false
  double gc = estimate(HeuristicKind::kGoalCount, f, g);
  double hmax = estimate(HeuristicKind::kHmax, f, g);
  double hadd = estimate(HeuristicKind::kHadd, f, g);
  double hff = estimate(HeuristicKind::kHff, f, g);
  EXPECT_EQ(gc, 2);
  // On(a, b) needs c off a first: unstack c, put it down, pick a up, stack it (h_max counts the longest
  // chain).
  EXPECT_GE(hmax, 2);
  EXPECT_LE(hmax, 6);  // admissible: the optimum is 6
  EXPECT_GE(hadd, hmax);
  EXPECT_GE(hff, hmax);
  EXPECT_LE(hff, hadd);  // shared instances are counted once
  // A goal that holds now costs nothing under every heuristic.
  Goal now({lit(f, "OnTable", {"a"}).packed(), lit(f, "Clear", {"b"}).packed()});
  for (auto k : values_of(kHeuristicNames)) {
    EXPECT_EQ(estimate(k, f, now), 0) << heuristic_name(k);
  }
}

// Each of P and Q needs the other first: h_add prices P infinite, and the
// explanation follows the chain of needs until P comes back.
TEST(Heuristic, AnUnreachableGoalNamesTheCycleOfNeeds) {
  const std::string domain =
      "domain cyc\nfluent P(): bool\nfluent Q(): bool\nfluent R(): bool\n"
      "operator MakeP achieves P() = true { pre 0: Q() = true\n cost 1 }\n"
      "operator MakeQ achieves Q() = true { pre 0: P() = true\n cost 1 }\n"
      "operator MakeR achieves R() = true { pre 0: Q() = true\n cost 1 }\n";
  Fixture f(domain, "problem c for cyc\ninit P() = false, Q() = false, R() = false\ngoal R() = true\n");
  Levels levels = f.levels();
  Instantiator inst(*f.task, f.world, nullptr);
  InstanceCache cache(*f.task, inst);
  Goal g = f.top();
  auto h = make_heuristic(HeuristicKind::kHadd, *f.task, f.world, levels, g, cache);
  EXPECT_EQ(h->estimate(g), kInfiniteCost);
  const std::vector<std::string> why = h->why_unreached(g);
  ASSERT_EQ(why.size(), 1u);
  EXPECT_EQ(
      why[0],
      "with the candidates the suggesters offered, no order of steps reaches R() = true even ignoring what "
      "steps undo: it needs Q() = true, which needs P() = true, which needs Q() = true again");
}

TEST(Heuristic, SideEffectsAchieve) {
  // Sealed is set only as a side effect of Pack: the relaxed plan must find it.
  const std::string dom = R"(domain d
type Object
fluent Packed(o: Object): bool
fluent Sealed(o: Object): bool
fluent Taped(o: Object): bool
operator Pack(O: Object) achieves Packed(O) {
  pre 0: Taped(O)
  effect Sealed(O)
  prim pack(O)
}
operator Tape(O: Object) achieves Taped(O) { prim tape(O) }
)";
  Fixture f(dom, "problem p for d\nobject box: Object\ngoal Packed(box) and Sealed(box)\n");
  Goal g = f.top();
  EXPECT_EQ(estimate(HeuristicKind::kHadd, f, g), 4);  // Packed: tape + pack; Sealed: the same two
  EXPECT_EQ(estimate(HeuristicKind::kHmax, f, g), 2);
  EXPECT_EQ(estimate(HeuristicKind::kHff, f, g), 2);  // one relaxed plan serves both
  EXPECT_EQ(plan_length_of(dom, "problem p for d\nobject box: Object\ngoal Packed(box) and Sealed(box)\n"),
            2u);
}

TEST(Heuristic, NamesRoundTrip) {
  for (auto k : values_of(kHeuristicNames)) {
    HeuristicKind back;
    ASSERT_TRUE(parse_heuristic(heuristic_name(k), &back));
    EXPECT_EQ(back, k);
  }
  for (auto k : {SearchKind::kAstar, SearchKind::kWastar, SearchKind::kGbfs}) {
    SearchKind back;
    ASSERT_TRUE(parse_search(search_name(k), &back));
    EXPECT_EQ(back, k);
  }
  HeuristicKind h;
  EXPECT_FALSE(parse_heuristic("lmcut", &h));
}

size_t plan_length(const std::string& domain, const std::string& problem, SearchKind s, HeuristicKind h,
                   bool partial = false) {
  Fixture f(domain, problem);
  SearchLimits lim;
  lim.search = s;
  lim.heuristic = h;
  lim.partial_expansion = partial;
  lim.weight = s == SearchKind::kWastar ? 3 : 1;
  PlanResult p = plan(*f.task, f.world, f.top(), f.levels(), lim);
  EXPECT_EQ(p.status, PlanStatus::kFound) << search_name(s) << " " << heuristic_name(h);
  return p.steps.size();
}

TEST(Search, AstarOnHmaxIsOptimal) {
  // Goal count is admissible on unit costs too: both must find the optimum.
  EXPECT_EQ(plan_length(kBlocks, kSussman, SearchKind::kAstar, HeuristicKind::kHmax), 6u);
  EXPECT_EQ(plan_length(kBlocks, kReverse, SearchKind::kAstar, HeuristicKind::kHmax),
            plan_length(kBlocks, kReverse, SearchKind::kAstar, HeuristicKind::kGoalCount));
}

// Partial expansion regresses the literals that hold now only when the
// search comes back to a goal: where one of them must be undone and done
// again (On(a, b) in undo.hpn), the plan is still found, and A* on h_max
// stays optimal.
TEST(Search, PartialExpansionKeepsPlansAndOptimality) {
  const std::string undo = read(HPN_SOURCE_DIR "/examples/blocks/undo.hpn");
  for (const std::string* problem : {&kSussman, &kReverse, &undo}) {
    size_t optimum = plan_length(kBlocks, *problem, SearchKind::kAstar, HeuristicKind::kHmax);
    EXPECT_EQ(plan_length(kBlocks, *problem, SearchKind::kAstar, HeuristicKind::kHmax, true), optimum);
    for (auto s : {SearchKind::kAstar, SearchKind::kWastar, SearchKind::kGbfs}) {
      for (auto h : {HeuristicKind::kGoalCount, HeuristicKind::kHadd, HeuristicKind::kHff}) {
        EXPECT_GE(plan_length(kBlocks, *problem, s, h, true), optimum);
      }
    }
  }
  EXPECT_EQ(plan_length(kBlocks, read(HPN_SOURCE_DIR "/examples/blocks/undo.hpn"), SearchKind::kAstar,
                        HeuristicKind::kGoalCount, true),
            6u);
}

// A first-step penalty (SearchLimits::first_penalties) charges an instance
// only where it would be the plan's first step: in gripper, where either
// ball may be picked first, the penalised pick gives way to another of the
// same length, and the penalised one may still come later.
TEST(Search, FirstStepPenaltyTriesAnotherOrder) {
  Fixture f(kGripperDomain, kGripperProblem);
  SearchLimits lim;
  lim.search = SearchKind::kAstar;
  lim.heuristic = HeuristicKind::kHmax;
  PlanResult first = plan(*f.task, f.world, f.top(), f.levels(), lim);
  ASSERT_EQ(first.status, PlanStatus::kFound);
  Penalties penalties;
  for (const auto& o : f.c.module().operators) penalties.params_of.push_back(o.num_params);
  penalties.add(first.steps.front().inst);
  lim.first_penalties = &penalties;
  PlanResult second = plan(*f.task, f.world, f.top(), f.levels(), lim);
  ASSERT_EQ(second.status, PlanStatus::kFound);
  EXPECT_EQ(second.steps.size(), first.steps.size());
  EXPECT_EQ(penalties.of(second.steps.front().inst), 0.0);
  EXPECT_EQ(second.cost, first.cost);
}

TEST(Search, EveryAlgorithmAndHeuristicSolvesAndExecutes) {
  for (auto s : {SearchKind::kAstar, SearchKind::kWastar, SearchKind::kGbfs}) {
    for (auto h : values_of(kHeuristicNames)) {
      for (bool preferred : {false, true}) {
        Fixture f(kBlocks, kReverse);
        HpnOptions o;
        o.flat = true;
        o.search = s;
        o.heuristic = h;
        o.preferred = preferred;
        o.weight = s == SearchKind::kWastar ? 3 : 1;
        RunResult r = run_hpn(*f.task, f.world, o);
        // The symbolic world checks every precondition of every step: a solved run is a valid plan.
        EXPECT_EQ(r.status, Outcome::kSolved)
            << search_name(s) << " " << heuristic_name(h) << " " << preferred;
        EXPECT_TRUE(r.final_holds);
        EXPECT_GE(r.stats.steps, 6u);
      }
    }
  }
}

TEST(Search, MemoryLimitEndsTheCall) {
  Fixture f(kBlocks, kSussman);
  SearchLimits lim;
  lim.memory_limit_mb = 1;  // any process is larger
  PlanResult p = plan(*f.task, f.world, f.top(), f.levels(), lim);
  EXPECT_EQ(p.status, PlanStatus::kMemoryLimit);
  ASSERT_FALSE(p.explanation.empty());
  EXPECT_NE(p.explanation[0].find("the memory limit of 1 MB was reached"), std::string::npos);
  HpnOptions o;
  o.memory_limit_mb = 1;
  Fixture g(kBlocks, kSussman);
  EXPECT_EQ(run_hpn(*g.task, g.world, o).status, Outcome::kLimit);
}

// A light to switch and a wall to paint by its light: the elimination tests' domain.
const char* const kLightAndPaint = R"(domain d
type Object
fluent Light(): bool
fluent Painted(): bool
operator SwitchOn achieves Light() { prim on() }
operator SwitchOff achieves Light() = false { prim off() }
operator Paint achieves Painted() {
  pre 0: Light()
  prim paint()
}
)";

// The step of operator `op` that achieves `l`, instantiated against `g`.
PlanStep step_for(Fixture& f, const Goal& g, uint32_t op, Lit l) {
  Instantiator inst(*f.task, f.world, nullptr);
  PlanStep st;
  inst.instances(ir::OperatorId(op), l, g, [&](StepInstance& s) { st.inst = s; });
  return st;
}

TEST(ActionElimination, DropsADetourAndRegressesTheGoals) {
  Fixture f(kLightAndPaint, "problem p for d\ngoal Painted()\n");
  Goal g = f.top();
  auto step = [&](uint32_t op, Lit l) { return step_for(f, g, op, l); };
  Lit on = lit(f, "Light", {}), off = lit(f, "Light", {}, false), painted = lit(f, "Painted", {});
  std::vector<PlanStep> plan{step(0, on), step(1, off), step(0, on), step(2, painted)};
  std::vector<bool> concrete(3, true);
  // Past the deadline (--timeout) nothing is tried.
  EXPECT_EQ(eliminate_redundant_steps(*f.task, f.world, g, f.levels(), concrete, &plan,
                                      std::chrono::steady_clock::now() - std::chrono::seconds(1)),
            0u);
  EXPECT_EQ(plan.size(), 4u);
  EXPECT_EQ(eliminate_redundant_steps(*f.task, f.world, g, f.levels(), concrete, &plan), 2u);
  ASSERT_EQ(plan.size(), 2u);
  EXPECT_EQ(plan[0].inst.op, ir::OperatorId(0));
  EXPECT_EQ(plan[1].inst.op, ir::OperatorId(2));
  EXPECT_EQ(plan[1].goal, g);
  EXPECT_EQ(plan[0].goal, Goal({on.packed()}));
  // A plan with nothing to drop is left alone; so is one with an abstract step.
  EXPECT_EQ(eliminate_redundant_steps(*f.task, f.world, g, f.levels(), concrete, &plan), 0u);
  std::vector<PlanStep> detour{step(0, on), step(1, off), step(0, on), step(2, painted)};
  concrete[1] = false;
  EXPECT_EQ(eliminate_redundant_steps(*f.task, f.world, g, f.levels(), concrete, &detour), 0u);
  EXPECT_EQ(detour.size(), 4u);
}

// Regression's judge drops what the rest does not need, from the last step
// back, and never a step whose removal leaves one whose target undoes a
// later need: [on, paint, off, on] for "Painted and Light" loses off and an
// on, not the last on (then off would leave the light off at the end).
TEST(ActionElimination, DropsUnneededStepsByRegression) {
  Fixture f(kLightAndPaint, "problem p for d\ngoal Painted() and Light()\n");
  Goal g = f.top();
  auto step = [&](uint32_t op, Lit l) { return step_for(f, g, op, l); };
  Lit on = lit(f, "Light", {}), off = lit(f, "Light", {}, false), painted = lit(f, "Painted", {});
  std::vector<PlanStep> plan{step(0, on), step(2, painted), step(1, off), step(0, on)};
  EXPECT_EQ(drop_unneeded_steps(*f.task, f.world, g, f.levels(), &plan,
                                std::chrono::steady_clock::now() - std::chrono::seconds(1)),
            0u);
  EXPECT_EQ(plan.size(), 4u);
  EXPECT_EQ(drop_unneeded_steps(*f.task, f.world, g, f.levels(), &plan), 2u);
  ASSERT_EQ(plan.size(), 2u);
  EXPECT_EQ(plan[0].inst.op, ir::OperatorId(0));
  EXPECT_EQ(plan[1].inst.op, ir::OperatorId(2));
  EXPECT_EQ(plan[1].goal, g);
  EXPECT_EQ(plan[0].goal, Goal({on.packed()}));
  // Not a plan from here (nothing switches the light on): left alone.
  std::vector<PlanStep> broken{step(2, painted), step(0, on)};
  EXPECT_EQ(drop_unneeded_steps(*f.task, f.world, g, f.levels(), &broken), 0u);
  EXPECT_EQ(broken.size(), 2u);
}

// A step kept for its side effect (off cools) is no reason to drop the step
// after it that undoes its target: the light must end on.
TEST(ActionElimination, KeepsTheStepThatUndoesATarget) {
  const std::string dom = R"(domain d
type Object
fluent Light(): bool
fluent Cool(): bool
operator SwitchOn achieves Light() { prim on() }
operator SwitchOff achieves Light() = false {
  effect Cool() = true
  prim off()
}
)";
  Fixture f(dom, "problem p for d\ninit Light()\ngoal Cool() and Light()\n");
  Goal g = f.top();
  auto step = [&](uint32_t op, Lit l) { return step_for(f, g, op, l); };
  std::vector<PlanStep> plan{step(1, lit(f, "Light", {}, false)), step(0, lit(f, "Light", {}))};
  EXPECT_EQ(drop_unneeded_steps(*f.task, f.world, g, f.levels(), &plan), 0u);
  EXPECT_EQ(plan.size(), 2u);
}

TEST(Statics, TypePredicatesAndUntouchedFluents) {
  Fixture f(kGripperDomain, kGripperProblem);
  EXPECT_TRUE(f.task->is_static(lit(f, "ball", {"b1"}).atom));  // no operator touches `ball`
  EXPECT_FALSE(f.task->is_static(lit(f, "at", {"b1", "rooma"}).atom));
  // at(left, rooma): only balls are picked and dropped (ball(?obj) is a static precondition).
  EXPECT_TRUE(f.task->is_static(lit(f, "at", {"left", "rooma"}).atom));
  EXPECT_FALSE(f.task->is_static(lit(f, "at-robby", {"roomb"}).atom));
}

TEST(Mutex, PddlInvariantsAndH2) {
  Fixture f(kGripperDomain, kGripperProblem);
  ASSERT_TRUE(f.c.module().effects_mirrored);
  // The robot is in one room: an invariant the translation must keep although
  // a larger candidate group (with `at` and `carry`) fails in the initial state.
  bool robby = false;
  for (const auto& c : f.c.module().conflicts) {
    robby = robby || (c.lits.size() == 2 &&
                      f.c.module().name(f.c.module().fluent(c.lits[0].fluent).name) == "at-robby" &&
                      c.lits[0].fluent == c.lits[1].fluent);
  }
  EXPECT_TRUE(robby);
  Levels levels = f.levels();
  Instantiator inst(*f.task, f.world, nullptr);
  InstanceCache cache(*f.task, inst);
  Goal root = f.top();
  MutexPairs m(*f.task, f.world, levels, root, cache);
  ASSERT_TRUE(m.enabled());
  EXPECT_GT(m.count(), 0u);
  auto mutex = [&](Lit a, Lit b) {
    Goal g({a.packed(), b.packed()});
    return m.violated(g, {std::min(a.packed(), b.packed()), std::max(a.packed(), b.packed())});
  };
  EXPECT_TRUE(mutex(lit(f, "at-robby", {"rooma"}), lit(f, "at-robby", {"roomb"})));
  EXPECT_TRUE(mutex(lit(f, "carry", {"b1", "left"}), lit(f, "free", {"left"})));
  EXPECT_TRUE(mutex(lit(f, "carry", {"b1", "left"}), lit(f, "carry", {"b2", "left"})));
  EXPECT_TRUE(mutex(lit(f, "at", {"b1", "roomb"}), lit(f, "carry", {"b1", "right"})));
  EXPECT_FALSE(mutex(lit(f, "at", {"b1", "roomb"}), lit(f, "at-robby", {"rooma"})));
  EXPECT_FALSE(mutex(lit(f, "carry", {"b1", "left"}), lit(f, "carry", {"b2", "right"})));
  // The default PDDL search (greedy on h_FF, with these mutexes) solves it.
  HpnOptions o;
  o.flat = true;
  o.search = SearchKind::kGbfs;
  o.heuristic = HeuristicKind::kHff;
  RunResult r = run_hpn(*f.task, f.world, o);
  EXPECT_EQ(r.status, Outcome::kSolved);
}

TEST(Mutex, OffForHpnDomains) {
  Fixture f(kBlocks, kSussman);
  Levels levels = f.levels();
  Instantiator inst(*f.task, f.world, nullptr);
  InstanceCache cache(*f.task, inst);
  Goal root = f.top();
  EXPECT_FALSE(MutexPairs(*f.task, f.world, levels, root, cache).enabled());
}

}  // namespace
}  // namespace hpn::planner
