// Unit tests of conditional effects in PDDL input: their translation
// (pddl_translate.cc) and their simulation by `hpn validate` (pddl_plan.cc).
#include <gtest/gtest.h>

#include "frontend/compile.h"
#include "frontend/pddl.h"
#include "frontend/pddl_testing.h"

namespace hpn::frontend::pddl {
namespace {

struct When {
  mutable Compilation c{""};
  bool ok;
  // A domain whose action `a` has `effect`, over `objects` objects of type
  // t; `mk` makes p, so that p is not static.
  explicit When(const std::string& effect, int objects = 2, const std::string& init = "",
                const std::string& goal = "(done)") {
    std::string d =
        "(define (domain w) (:requirements :adl) (:types t)"
        " (:predicates (p ?x - t) (q ?x - t) (s ?x - t) (done) (stat))"
        " (:action mk :parameters (?x - t) :effect (p ?x))"
        " (:action a :parameters (?y - t) :effect " +
        effect + "))";
    std::string objs;
    for (int i = 0; i < objects; ++i) objs += " o" + std::to_string(i);
    std::string p = "(define (problem q) (:domain w) (:objects" + objs + " - t) (:init (stat) (s o0) " +
                    init + ") (:goal " + goal + "))";
    ok = c.compile_text(d, p);
  }
  std::vector<std::string> operators() const {
    std::vector<std::string> out;
    for (const auto& o : c.module().operators) out.push_back(c.module().name(o.name));
    return out;
  }
  const ir::Operator& op(size_t i) const { return c.module().operators[i]; }
  std::string errors() const { return c.diags().render_text(c.sources()); }
  // "" when the plan is valid, else the first diagnostic's text.
  std::string run(const std::string& plan_text) { return simulate(c, plan_text); }
};

size_t count(const ir::Operator& o, bool (*pred)(const ir::Clause&)) {
  size_t n = 0;
  for (const auto& c : o.clauses) n += pred(c);
  return n;
}

TEST(PddlWhen, AForallEffectIsGroundedOverTheObjects) {
  When w("(and (done) (forall (?x - t) (when (p ?x) (q ?x))))", 3);
  ASSERT_TRUE(w.ok) << w.errors();
  EXPECT_EQ(w.operators(), (std::vector<std::string>{"mk", "a/1", "a/2", "a/3", "a/4"}));
  // a/1 targets (done); its side effects are the three conditional ones.
  EXPECT_EQ(count(w.op(1), [](const ir::Clause& c) { return !c.when.empty(); }), 3u);
  // a/2 targets (q o0) when (p o0): a condition of the target, after the preconditions.
  EXPECT_EQ(count(w.op(2), [](const ir::Clause& c) { return c.when_target; }), 1u);
  // A condition on a static predicate, ground, is decided: (s o0) holds, (s o1) not.
  When s("(forall (?x - t) (when (s ?x) (q ?x)))", 2);
  ASSERT_TRUE(s.ok) << s.errors();
  EXPECT_EQ(s.operators(), (std::vector<std::string>{"mk", "a"}));
  EXPECT_FALSE(s.c.module().conditional);
  EXPECT_TRUE(w.c.module().conditional);
}

TEST(PddlWhen, ConditionsAreDecidedWhereTheyAreStatic) {
  // (stat) holds: the effect is unconditional; (not (stat)) never: no effect.
  When always("(and (done) (when (stat) (q ?y)) (when (not (stat)) (p ?y)))");
  ASSERT_TRUE(always.ok) << always.errors();
  EXPECT_EQ(always.operators(), (std::vector<std::string>{"mk", "a/1", "a/2"}));
  EXPECT_FALSE(always.c.module().conditional);
  // A disjunction is one conditional effect per disjunct.
  When either("(when (or (p ?y) (q ?y)) (done))");
  ASSERT_TRUE(either.ok) << either.errors();
  EXPECT_EQ(either.operators(), (std::vector<std::string>{"mk", "a/1", "a/2"}));
}

TEST(PddlWhen, AnEqualityInAConditionIsAStaticAtom) {
  When w("(forall (?x - t) (when (not (= ?x ?y)) (p ?x)))", 2);
  ASSERT_TRUE(w.ok) << w.errors();
  bool declared = false;
  for (const auto& f : w.c.module().fluents) declared = declared || w.c.module().name(f.name) == "_eq";
  EXPECT_TRUE(declared);
}

TEST(PddlWhen, LimitsAreLocatedDiagnostics) {
  When cost("(when (p ?y) (increase (total-cost) 1))");
  EXPECT_FALSE(cost.ok);
  EXPECT_NE(cost.errors().find("a cost under 'forall' or 'when' is not supported"), std::string::npos)
      << cost.errors();
  // 3 nested foralls over 30 objects: 27,000 instances.
  When many("(forall (?a ?b ?c - t) (when (p ?a) (q ?b)))", 30);
  EXPECT_FALSE(many.ok);
  EXPECT_NE(many.errors().find("effects with more than 20000 instances"), std::string::npos) << many.errors();
}

TEST(PddlWhen, AnUnknownPredicateIsReportedWhereNoInstanceIsLeft) {
  // Under a condition that never holds, and under a forall with no objects.
  When never("(and (done) (when (not (stat)) (r ?y)))");
  EXPECT_FALSE(never.ok);
  EXPECT_NE(never.errors().find("unknown predicate 'r'"), std::string::npos) << never.errors();
  When none("(and (done) (forall (?x - t) (r ?x)))", 0);
  EXPECT_FALSE(none.ok);
  EXPECT_NE(none.errors().find("unknown predicate 'r'"), std::string::npos) << none.errors();
}

TEST(PddlWhen, ValidationReadsConditionsBeforeTheStep) {
  // A toggle: both conditions are read in the state before the step, so
  // (p o0) flips once (applied one after the other, it would flip back).
  const char* toggle = "(and (when (p ?y) (not (p ?y))) (when (not (p ?y)) (p ?y)) (done))";
  When off(toggle, 2, "(p o0)", "(not (p o0))");
  ASSERT_TRUE(off.ok) << off.errors();
  EXPECT_EQ(off.run("(a o0)\n"), "");
  When on(toggle, 2, "(p o0)", "(p o0)");
  ASSERT_TRUE(on.ok) << on.errors();
  EXPECT_EQ(on.run("(a o0)\n"), "the goal (p o0) does not hold after 1 step");
  // Deletes before adds: an unconditional add beside a conditional delete holds.
  When adds("(and (q ?y) (when (s ?y) (not (q ?y))) (done))", 2, "", "(q o0)");
  ASSERT_TRUE(adds.ok) << adds.errors();
  EXPECT_EQ(adds.run("(a o0)\n"), "");
}

}  // namespace
}  // namespace hpn::frontend::pddl
