// Unit tests of derived predicates in PDDL input: their ground rules and
// strata (pddl_translate.cc), what is refused, and `hpn validate`'s own
// fixpoint (pddl_plan.cc).
#include <gtest/gtest.h>

#include "frontend/compile.h"
#include "frontend/pddl.h"
#include "frontend/pddl_testing.h"

namespace hpn::frontend::pddl {
namespace {

// A line of three cells; `rules` are the domain's :derived sections.
struct Derived {
  mutable Compilation c{""};
  bool ok;
  explicit Derived(const std::string& rules, const std::string& goal = "(done)") {
    std::string d =
        "(define (domain dp) (:requirements :adl :derived-predicates) (:types cell)"
        " (:predicates (next ?a ?b - cell) (on ?c - cell) (lit ?c - cell) (dark ?c - cell) (done))"
        " " +
        rules +
        " (:action switch :parameters (?c - cell) :precondition (not (on ?c)) :effect (on ?c))"
        " (:action finish :parameters () :precondition (lit c3) :effect (done)))";
    std::string p =
        "(define (problem q) (:domain dp) (:objects c1 c2 c3 - cell)"
        " (:init (next c1 c2) (next c2 c3)) (:goal " +
        goal + "))";
    ok = c.compile_text(d, p);
  }
  std::string errors() const { return c.diags().render_text(c.sources()); }
  std::string run(const std::string& plan_text) { return simulate(c, plan_text); }
};

// A cell is lit when it is on, or when the cell before it is lit; dark when not lit.
const char* kLit =
    "(:derived (lit ?c - cell) (or (on ?c) (exists (?b - cell) (and (next ?b ?c) (lit ?b)))))"
    " (:derived (dark ?c - cell) (not (lit ?c)))";

TEST(PddlDerived, RulesAreGroundAndStratified) {
  Derived d(kLit);
  ASSERT_TRUE(d.ok) << d.errors();
  const auto& axioms = d.c.module().problem.axioms;
  // lit: (on c) for each cell, and (lit b) for the two static (next b c): 5;
  // dark: one per cell, a stratum up.
  ASSERT_EQ(axioms.size(), 8u);
  for (size_t i = 0; i < 5; ++i) EXPECT_EQ(axioms[i].stratum, 0u) << i;
  for (size_t i = 5; i < 8; ++i) EXPECT_EQ(axioms[i].stratum, 1u) << i;
  EXPECT_TRUE(d.c.module().regression_incomplete());
}

TEST(PddlDerived, ANegationCycleIsRefusedWhereItStands) {
  Derived d("(:derived (lit ?c - cell) (not (dark ?c))) (:derived (dark ?c - cell) (not (lit ?c)))");
  EXPECT_FALSE(d.ok);
  EXPECT_NE(d.errors().find("a derived predicate that depends on its own negation is not supported"),
            std::string::npos)
      << d.errors();
  // A domain alone is checked too.
  Compilation alone{""};
  EXPECT_FALSE(
      alone.compile_text("(define (domain s) (:requirements :derived-predicates) (:predicates (p) (q))"
                         " (:derived (p) (and (q) (not (p)))))",
                         ""));
  EXPECT_NE(alone.diags().render_text(alone.sources()).find("depends on its own negation"),
            std::string::npos);
  Derived undeclared("(:derived (glow ?c - cell) (on ?c))");
  EXPECT_FALSE(undeclared.ok);
  EXPECT_NE(undeclared.errors().find("glow"), std::string::npos) << undeclared.errors();
}

TEST(PddlDerived, ValidationDerivesAfterEveryStep) {
  Derived d(kLit, "(and (done) (dark c1))");
  ASSERT_TRUE(d.ok) << d.errors();
  EXPECT_EQ(d.run("(switch c2)\n(finish)\n"), "");
  EXPECT_EQ(d.run("(finish)\n"), "step 1 (finish): precondition (lit c3) does not hold");
  EXPECT_EQ(d.run("(switch c1)\n(finish)\n"), "the goal (dark c1) does not hold after 2 steps");
}

}  // namespace
}  // namespace hpn::frontend::pddl
