// --timeout in the front end: each phase that reads or compiles a large input
// (lexing and parsing .hpn, reading PDDL, translating it, lowering) stops
// past the deadline with one E0811 that names it, and compiles nothing more.
#include <gtest/gtest.h>

#include <string>

#include "frontend/compile.h"

namespace hpn::frontend {
namespace {

using Clock = std::chrono::steady_clock;

// The E0811 diagnostics of a compilation whose deadline has passed.
std::vector<std::string> time_limits(const std::string& domain, const std::string& problem) {
  Compilation c("");
  c.set_deadline(Clock::now() - std::chrono::seconds(1));
  EXPECT_FALSE(c.compile_text(domain, problem));
  std::vector<std::string> out;
  for (const auto& d : c.diags().diagnostics()) {
    if (d.kind == DiagKind::TimeLimit) out.push_back(d.message);
  }
  EXPECT_EQ(out.size(), 1u);
  return out;
}

const char* kPddlDomain =
    "(define (domain d) (:predicates (p ?x) (q))"
    " (:action a :parameters (?x) :precondition (p ?x) :effect (q)))";

// A PDDL problem of n objects, each in init.
std::string pddl_problem(int n) {
  std::string objects, init;
  for (int i = 0; i < n; ++i) {
    objects += " o" + std::to_string(i);
    init += " (p o" + std::to_string(i) + ")";
  }
  return "(define (problem p) (:domain d) (:objects" + objects + ") (:init" + init + ") (:goal (q)))";
}

const char* kHpnDomain =
    "domain d\ntype Thing\nfluent P(x: Thing): bool\nfluent Q(x: Thing): bool\n"
    "operator Make(X: Thing)\n  achieves Q(X)\n{\n  pre: P(X)\n  prim make(X)\n}\n";

std::string hpn_problem(int n) {
  std::string objects, init;
  for (int i = 0; i < n; ++i) {
    objects += std::string(i ? ", " : "") + "o" + std::to_string(i);
    init += std::string(i ? ", " : "") + "P(o" + std::to_string(i) + ")";
  }
  return "problem p for d\nobject " + objects + ": Thing\ninit " + init + "\ngoal Q(o0)\n";
}

// Which phase stops depends on the input's size: one that reads few items
// (fewer than ir::Deadline's 256 between clock readings) reads to its end.
TEST(Deadline, EachPhaseStopsWithOneDiagnosticNamingIt) {
  const std::string prefix = "the time limit (--timeout) was reached while ";
  struct Case {
    std::string domain, problem, phase;
  } cases[] = {
      {kPddlDomain, pddl_problem(400), "reading problem.hpn"},
      {kPddlDomain, pddl_problem(2), "translating the PDDL domain's actions"},
      {kHpnDomain, hpn_problem(400), "reading problem.hpn"},
      {kHpnDomain, hpn_problem(2), "compiling the domain's operators"},
  };
  for (const auto& c : cases) {
    auto limits = time_limits(c.domain, c.problem);
    ASSERT_EQ(limits.size(), 1u) << c.phase;
    EXPECT_EQ(limits[0], prefix + c.phase);
  }
}

TEST(Deadline, NoDeadlineCompilesTheLargeFiles) {
  Compilation a("");
  EXPECT_TRUE(a.compile_text(kHpnDomain, hpn_problem(400))) << a.diags().diagnostics()[0].message;
  Compilation b("");
  EXPECT_TRUE(b.compile_text(kPddlDomain, pddl_problem(400))) << b.diags().diagnostics().size();
}

// --memory-limit in the front end: past it (1 MB, which any process passes),
// reading stops with one E0812; without it the same files compile.
TEST(Deadline, TheMemoryLimitStopsReadingWithE0812) {
  ir::Deadline::set_memory_limit_mb(1);
  Compilation c("");
  EXPECT_FALSE(c.compile_text(kPddlDomain, pddl_problem(40000)));
  ir::Deadline::set_memory_limit_mb(0);
  int memory = 0;
  for (const auto& d : c.diags().diagnostics()) {
    memory += d.kind == DiagKind::MemoryLimit;
    EXPECT_NE(d.kind, DiagKind::TimeLimit);
  }
  EXPECT_EQ(memory, 1);
  EXPECT_TRUE(c.diags().limit_reached());
  Compilation again("");
  EXPECT_TRUE(again.compile_text(kPddlDomain, pddl_problem(40000)));
}

}  // namespace
}  // namespace hpn::frontend
