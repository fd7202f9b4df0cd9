// Unit tests of PDDL out: reading IPC plans, simulating them as PDDL says,
// and writing an .hpn module as PDDL (read back and simulated).
#include "frontend/pddl.h"

#include <gtest/gtest.h>

#include "frontend/compile.h"
#include "frontend/pddl_testing.h"

namespace hpn::frontend::pddl {
namespace {

const char* kDomain = R"((define (domain move)
  (:requirements :strips :typing :negative-preconditions)
  (:types place)
  (:predicates (at ?p - place) (link ?a - place ?b - place))
  (:action go
    :parameters (?a - place ?b - place)
    :precondition (and (at ?a) (link ?a ?b) (not (at ?b)))
    :effect (and (not (at ?a)) (at ?b))))
)";
const char* kProblem = R"((define (problem two) (:domain move)
  (:objects x y z - place)
  (:init (at x) (link x y) (link y z))
  (:goal (at z)))
)";

struct Plan {
  SourceManager sm;
  DiagEngine diags;
  std::vector<PlanStep> steps;
  bool ok;
  explicit Plan(const std::string& text) {
    uint32_t f = sm.add("plan.txt", text);
    ok = parse_plan(sm, f, diags, &steps);
  }
  std::string errors() const { return diags.render_text(sm); }
};

TEST(PddlPlan, ReadsStepsCommentsAndBlankLines) {
  Plan p("; a plan\n\n(GO X y) ; first\n  (go y z)\n");
  ASSERT_TRUE(p.ok) << p.errors();
  ASSERT_EQ(p.steps.size(), 2u);
  EXPECT_EQ(p.steps[0].name, "go");
  EXPECT_EQ(p.steps[0].args, (std::vector<std::string>{"x", "y"}));
  EXPECT_EQ(p.steps[1].text, "(go y z)");
  EXPECT_EQ(p.steps[1].loc.offset, std::string("; a plan\n\n(GO X y) ; first\n  ").size());
}

TEST(PddlPlan, RejectsALineThatIsNotAStep) {
  Plan p("(go x y)\ngo y z\n");
  EXPECT_FALSE(p.ok);
  EXPECT_NE(p.errors().find("plan.txt:2:1: error: expected '(action arg ...)'"), std::string::npos)
      << p.errors();
  Plan empty("()\n");
  EXPECT_FALSE(empty.ok);
  EXPECT_NE(empty.errors().find("a step without an action"), std::string::npos);
}

struct Sim {
  Compilation c{""};
  explicit Sim(const char* domain = kDomain, const char* problem = kProblem) {
    EXPECT_TRUE(c.compile_text(domain, problem)) << c.diags().render_text(c.sources());
  }
  // "" when the plan is valid, else the first diagnostic's text.
  std::string run(const std::string& plan_text, double* cost = nullptr) {
    return simulate(c, plan_text, cost);
  }
};

TEST(PddlPlan, SimulatesAValidPlan) {
  Sim s;
  double cost = 0;
  EXPECT_EQ(s.run("(go x y)\n(go y z)\n", &cost), "");
  EXPECT_EQ(cost, 2);
}

TEST(PddlPlan, NamesTheFirstIllegalStepAndWhy) {
  Sim s;
  EXPECT_EQ(s.run("(go x z)\n"), "step 1 (go x z): precondition (link x z) does not hold");
  EXPECT_EQ(s.run("(go x y)\n(go x y)\n"), "step 2 (go x y): precondition (at x) does not hold");
  EXPECT_EQ(s.run("(fly x y)\n"), "step 1 (fly x y): no action 'fly' in domain move");
  EXPECT_EQ(s.run("(go x)\n"), "step 1 (go x): 'go' takes 2 arguments, not 1");
  EXPECT_EQ(s.run("(go x w)\n"), "step 1 (go x w): unknown object 'w'");
  EXPECT_EQ(s.run("(go x y)\n"), "the goal (at z) does not hold after 1 step");
}

std::string compile_errors(const std::string& domain, const std::string& problem);

const char* kRoads = R"((define (domain roads)
  (:requirements :strips :action-costs)
  (:predicates (at ?p) (road ?a ?b))
  (:functions (total-cost) - number (len ?a ?b) - number (toll) - number)
  (:action go :parameters (?a ?b) :precondition (and (at ?a) (road ?a ?b))
   :effect (and (not (at ?a)) (at ?b) (increase (total-cost) (len ?a ?b)) (increase (total-cost) 1)))
  (:action fly :parameters (?a ?b) :precondition (at ?a)
   :effect (and (not (at ?a)) (at ?b) (increase (total-cost) (toll)))))
)";
const char* kRoadsProblem = R"((define (problem r) (:domain roads) (:objects x y z)
  (:init (at x) (road x y) (road y z) (= (len x y) 2.5) (= (toll) 7) (= (total-cost) 0)) (:goal (at z)))
)";

TEST(PddlPlan, CostsAreFunctionsOfTheObjects) {
  Sim s(kRoads, kRoadsProblem);
  double cost = 0;
  EXPECT_EQ(s.run("(go x y)\n(fly y z)\n", &cost), "");
  EXPECT_EQ(cost, 2.5 + 1 + 7);
  EXPECT_EQ(s.run("(go x y)\n(go y z)\n"), "step 2 (go y z): its cost (len y z) has no value in :init");
}

TEST(PddlTranslate, AFunctionWithoutValuesIsNoError) {
  // Declared, never given a value (nor used): `nothing` everywhere.
  std::string d = kRoads;
  d.replace(d.find("(toll) - number)"), 16, "(toll) - number (fuel ?a) - number)");
  std::string p = kRoadsProblem;
  p.replace(p.find(" (= (toll) 7)"), 13, "");
  EXPECT_EQ(compile_errors(d, p), "");
}

TEST(PddlTranslate, CostFunctionsAreChecked) {
  std::string d = kRoads;
  d.replace(d.find("(len ?a ?b))"), 11, "(lenn ?a ?b)");
  EXPECT_NE(compile_errors(d, kRoadsProblem).find("unknown function 'lenn'; did you mean 'len'?"),
            std::string::npos)
      << compile_errors(d, kRoadsProblem);
  d = kRoads;
  d.replace(d.find("(len ?a ?b))"), 11, "(len ?a)");
  EXPECT_NE(compile_errors(d, kRoadsProblem).find("error"), std::string::npos);
}

TEST(PddlWrite, AnHpnDomainRoundTripsThroughPddl) {
  Compilation c{""};
  ASSERT_TRUE(c.compile_text(R"(domain lamps
type Lamp
fluent On(l: Lamp): bool
fluent Holding(): Lamp?
operator SwitchOn(l: Lamp) achieves On(l) {
  pre 0: Holding() = nothing
  prim switch_on(l)
}
)",
                             "problem two for lamps\nobject a, b: Lamp\ninit Holding() = nothing\n"
                             "goal On(a) and On(b)\n"))
      << c.diags().render_text(c.sources());
  Export ex = write_pddl(c.module());
  ASSERT_TRUE(ex.error.empty()) << ex.error;
  EXPECT_NE(ex.domain.find("(:action switch-on"), std::string::npos) << ex.domain;
  EXPECT_NE(ex.domain.find("(holding-nothing)"), std::string::npos) << ex.domain;
  Compilation back{""};
  ASSERT_TRUE(back.compile_text(ex.domain, ex.problem)) << back.diags().render_text(back.sources());
  uint32_t f = back.sources().add("plan.txt", "(switch-on a)\n(switch-on b)\n");
  std::vector<PlanStep> plan;
  ASSERT_TRUE(parse_plan(back.sources(), f, back.diags(), &plan));
  double cost = 0;
  EXPECT_TRUE(simulate_plan(*back.pddl_domain(), *back.pddl_problem(), plan, back.diags(), &cost))
      << back.diags().render_text(back.sources());
  uint32_t g = back.sources().add("short.txt", "(switch-on a)\n");
  plan.clear();
  ASSERT_TRUE(parse_plan(back.sources(), g, back.diags(), &plan));
  EXPECT_FALSE(simulate_plan(*back.pddl_domain(), *back.pddl_problem(), plan, back.diags(), &cost));
}

TEST(PddlWrite, RefusesWhatPddlCannotSayAtTheOperator) {
  Compilation c{""};
  ASSERT_TRUE(c.compile_text(R"(domain costly
type Thing
fluent Done(t: Thing): bool
operator Do(t: Thing) achieves Done(t) {
  cost 2
  prim do(t)
}
)",
                             "problem one for costly\nobject x: Thing\ngoal Done(x)\n"));
  Export ex = write_pddl(c.module());
  EXPECT_EQ(ex.error, "operator Do: only unit costs are exported");
  EXPECT_TRUE(ex.domain.empty());
  EXPECT_EQ(ex.loc.offset, c.module().operators[0].loc.offset);
}

// ---- The translation: cases the differential harness found refused.

std::string compile_errors(const std::string& domain, const std::string& problem) {
  Compilation c{""};
  c.compile_text(domain, problem);
  return c.diags().render_text(c.sources());
}

const char* kTyped = R"((define (domain typed)
  (:requirements :strips :typing :equality)
  (:types ta - object tb - ta)
  (:predicates (f0 ?p0 - ta ?p1 - ta) (f1 ?p0 - tb) (f2 ?p0 - tb) (link ?a - ta ?b - tb))
  (:action a0 :parameters (?x0 - tb ?x1 - tb)
   :precondition (and (f0 ?x1 ?x0) (f1 ?x1) (link ?x1 ?x1) (not (= ?x1 ?x0)))
   :effect (and (f2 ?x1) (not (f2 ?x0)))))
)";
const char* kTypedProblem = R"((define (problem p) (:domain typed) (:objects u v - tb w - ta)
  (:init (f0 u v) (f0 v u) (f1 u) (link u u) (f2 v)) (:goal (and (f2 u))))
)";

TEST(PddlTranslate, AStaticFilterKeepsTheParameterType) {
  // ?x1 - tb is bound for a0/2 by (f0 ?x1 ?x0), whose position is ta: its
  // candidates stay of type tb, so (f1 ?x1) type-checks.
  EXPECT_EQ(compile_errors(kTyped, kTypedProblem), "");
}

TEST(PddlTranslate, AParameterTwiceInAnAtomIsNoFilterPattern) {
  // (link ?x1 ?x1) would bind ?x1 twice in one pattern.
  std::string d = kTyped;
  d.replace(d.find("(f0 ?x1 ?x0) (f1 ?x1) (link ?x1 ?x1)"), 36, "(link ?x1 ?x1) (f1 ?x1)");
  EXPECT_EQ(compile_errors(d, kTypedProblem), "");
}

TEST(PddlTranslate, AQuestionMarkStartsAVariableAnywhere) {
  std::string d = kTyped;
  d.replace(d.find("(f1 ?x1)"), 8, "(f1?x1)");
  EXPECT_EQ(compile_errors(d, kTypedProblem), "");
}

TEST(PddlTranslate, AGoalAgainstAnInvariantIsNoInputError) {
  // Holding (at b x) and (at b y) at once breaks "b is at one place": no
  // plan, which the planner says (exit 3), not an error in the problem.
  const char* d = R"((define (domain one)
    (:requirements :strips)
    (:predicates (at ?o ?p) (link ?a ?b))
    (:action go :parameters (?o ?a ?b) :precondition (and (at ?o ?a) (link ?a ?b))
     :effect (and (at ?o ?b) (not (at ?o ?a)))))
  )";
  const char* p = R"((define (problem t) (:domain one) (:objects b x y)
    (:init (at b x) (link x y)) (:goal (and (at b x) (at b y))))
  )";
  EXPECT_EQ(compile_errors(d, p), "");
}

// ---- ADL conditions (pddl_formula.h).

struct Adl {
  mutable Compilation c{""};
  bool ok;
  Adl(const std::string& pre, const std::string& goal = "(done)", int objects = 2) {
    std::string d =
        "(define (domain adl) (:requirements :adl) (:types t)"
        " (:predicates (p ?x - t) (q ?x - t) (s ?x - t) (done) (stat))"
        " (:action make :parameters (?x - t) :effect (p ?x))"
        " (:action make2 :parameters (?x - t) :effect (q ?x))"
        " (:action a :parameters () :precondition " +
        pre + " :effect (done)))";
    std::string objs;
    for (int i = 0; i < objects; ++i) objs += " o" + std::to_string(i);
    std::string p = "(define (problem q) (:domain adl) (:objects" + objs +
                    " - t) (:init (stat) (s o0)) (:goal " + goal + "))";
    ok = c.compile_text(d, p);
  }
  std::vector<std::string> operators() const {
    std::vector<std::string> out;
    for (const auto& o : c.module().operators) out.push_back(c.module().name(o.name));
    return out;
  }
  std::string errors() const { return c.diags().render_text(c.sources()); }
};

TEST(PddlAdl, DisjunctsBecomeOperatorsAndNegationIsPushedIn) {
  Adl a("(or (p o0) (q o1))");
  ASSERT_TRUE(a.ok) << a.errors();
  EXPECT_EQ(a.operators(), (std::vector<std::string>{"make", "make2", "a/or1", "a/or2"}));
  Adl b("(not (and (p o0) (imply (q o0) (p o1))))");  // (not p0) or (q0 and not p1)
  ASSERT_TRUE(b.ok) << b.errors();
  EXPECT_EQ(b.operators(), (std::vector<std::string>{"make", "make2", "a/or1", "a/or2"}));
}

TEST(PddlAdl, AStaticallyTrueDisjunctMakesItTrue) {
  Adl a("(or (stat) (q o1))");
  ASSERT_TRUE(a.ok) << a.errors();
  EXPECT_EQ(a.operators(), (std::vector<std::string>{"make", "make2", "a"}));
  Adl never("(and (not (stat)) (or (p o0) (q o0)))");
  ASSERT_TRUE(never.ok) << never.errors();
  EXPECT_EQ(never.operators(), (std::vector<std::string>{"make", "make2"}));
}

TEST(PddlAdl, AGuardedForallStaysOneQuantifiedPrecondition) {
  Adl a("(forall (?x - t) (imply (s ?x) (p ?x)))", "(done)", 12);
  ASSERT_TRUE(a.ok) << a.errors();
  ASSERT_EQ(a.operators(), (std::vector<std::string>{"make", "make2", "a"}));
  const ir::Operator& op = a.c.module().operators[2];
  size_t pres = 0, foralls = 0;
  for (const auto& c : op.clauses) {
    pres += c.kind == ir::ClauseKind::kPre;
    foralls += c.kind == ir::ClauseKind::kPreForall;
  }
  EXPECT_EQ(pres, 0u);
  EXPECT_EQ(foralls, 1u);
}

TEST(PddlAdl, AnyOtherForallIsExpandedUpToALimitThenLifted) {
  // Over a fluent guard: 2^n conjuncts for n objects.
  Adl three("(forall (?x - t) (or (p ?x) (q ?x)))", "(done)", 3);
  ASSERT_TRUE(three.ok) << three.errors();
  EXPECT_EQ(three.operators().size(), 2u + 8u);
  // 2^9 > 256: one action whose precondition is an atom of a fresh derived
  // predicate, the conjunction of one per object, each the disjunction.
  Adl nine("(forall (?x - t) (or (p ?x) (q ?x)))", "(done)", 9);
  ASSERT_TRUE(nine.ok) << nine.errors();
  EXPECT_EQ(nine.operators(), (std::vector<std::string>{"make", "make2", "a"}));
  const auto& axioms = nine.c.module().problem.axioms;
  EXPECT_EQ(axioms.size(), 1u + 9u * 2u);  // _cond1() and, per object, _cond2(o) by p or by q
  size_t derived = 0;
  for (const auto& f : nine.c.module().fluents) derived += f.derived;
  EXPECT_EQ(derived, 2u);
}

TEST(PddlAdl, ExistsBindsVariablesThatAreNotPrinted) {
  Adl a("(exists (?y - t) (and (p ?y) (not (q ?y))))");
  ASSERT_TRUE(a.ok) << a.errors();
  const ir::Operator& op = a.c.module().operators[2];
  EXPECT_EQ(op.num_params, 0u);
  for (const auto& c : op.clauses) {
    if (c.kind == ir::ClauseKind::kPrim) {
      EXPECT_TRUE(c.args.empty());
    }
  }
}

TEST(PddlAdl, AGoalBeyondLiteralsIsReachedByADefinitionalAction) {
  Adl a("()", "(or (done) (exists (?x - t) (q ?x)))");
  ASSERT_TRUE(a.ok) << a.errors();
  EXPECT_EQ(a.operators(), (std::vector<std::string>{"make", "make2", "a", "_goal/or1", "_goal/or2"}));
  EXPECT_FALSE(a.c.module().operators[3].has_prim);
}

}  // namespace
// An action of more than 64 effects is one operator achieving one of its
// adds (planner/wide_test.cc); one with only deletes has none to achieve.
TEST(PddlTranslate, AWideActionNeedsAnAdd) {
  const std::string d =
      R"((define (domain wipe) (:types cell) (:predicates (mark ?c - cell) (dirty ?c - cell))
    (:action wipe :parameters () :effect (forall (?c - cell) (and (not (mark ?c)) (not (dirty ?c)))))))";
  std::string objects;
  for (int i = 0; i < 130; ++i) objects += " c" + std::to_string(i);
  const std::string p = "(define (problem p) (:domain wipe) (:objects" + objects +
                        " - cell) (:init (mark c1)) (:goal (not (mark c1))))";
  EXPECT_NE(compile_errors(d, p).find("action 'wipe' with its 260 effects, none of them an add"),
            std::string::npos)
      << compile_errors(d, p);
  std::string with_add = d;
  with_add.replace(with_add.find("(not (dirty ?c))"), 16, "(dirty ?c)");
  EXPECT_EQ(compile_errors(with_add, p), "");
}

}  // namespace hpn::frontend::pddl
