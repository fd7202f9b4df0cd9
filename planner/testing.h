// The planner tests' fixture, on the shared one (tests/testing.h): a domain
// and a problem compiled from text into a Task with a symbolic world, plus
// the top goal, flat levels and a run's primitives as text. Included by
// *_test.cc only.
#pragma once
#include <string>
#include <vector>

#include "planner/hpn.h"
#include "planner/instantiate.h"
#include "planner/run_text.h"
#include "planner/symbolic_world.h"
#include "planner/task.h"
#include "tests/testing.h"

namespace hpn::planner {

using testing::read;

struct Fixture {
  testing::Loaded loaded;
  frontend::Compilation& c;
  Task* task;
  // The pipeline's world: symbolic for these problems (no world block).
  World& world;

  Fixture(const std::string& domain, const std::string& problem)
      : loaded(domain, problem), c(loaded.p.compilation()), task(loaded.task()), world(loaded.world()) {}
  Goal top() const {
    std::vector<uint64_t> lits;
    for (Lit l : task->goal) lits.push_back(l.packed());
    return Goal(lits);
  }
  Levels levels(bool flat = true) const {
    Levels a;
    a.of.assign(c.module().operators.size(), 0);
    a.flat = flat;
    return a;
  }
  // The fluent named `name` (a test failure, and fluent 0, when none is).
  ir::FluentId fluent(const std::string& name) const {
    const ir::Module& m = c.module();
    for (size_t i = 0; i < m.fluents.size(); ++i) {
      if (m.name(m.fluents[i].name) == name) return ir::FluentId(static_cast<uint32_t>(i));
    }
    ADD_FAILURE() << "no fluent " << name;
    return ir::FluentId(0);
  }
  // The literal FL(args) = value, its arguments the problem's objects by name.
  Lit lit(const std::string& fl, const std::vector<std::string>& args, ValueId value = kTrue) {
    std::vector<ValueId> vals;
    vals.reserve(args.size());
    for (const auto& a : args) vals.push_back(loaded.obj(a));
    return Lit{task->atoms.intern(fluent(fl), vals), value};
  }
  std::vector<std::string> prims(const RunResult& r) const {
    std::vector<std::string> out;
    for (const auto& s : r.steps) out.push_back(step_call(*task, s) + (s.ok ? "" : " [failed]"));
    return out;
  }
  // A run with the default options but the search's direction.
  RunResult run(Direction d) {
    HpnOptions o;
    o.direction = d;
    return run_hpn(*task, world, o);
  }
};

// The blocks example's domain, and the Sussman anomaly in it (c on a, b on
// the table; a on b on c wanted), for the tests of replays and random walks.
inline const std::string kBlocksDomain = read(HPN_SOURCE_DIR "/examples/blocks/domain.hpn");
inline const char* const kSussmanProblem =
    "problem s for blocks\nobject a, b, c: Block\ninit Holding() = nothing\n"
    "init On(c, a), OnTable(a), OnTable(b), Clear(c), Clear(b)\ngoal On(a, b) and On(b, c)\n";

// STRIPS gripper (IPC 1998), for the tests on ground PDDL tasks.
inline const std::string kGripperDomain = R"((define (domain gripper-strips)
   (:predicates (room ?r) (ball ?b) (gripper ?g) (at-robby ?r) (at ?b ?r) (free ?g) (carry ?o ?g))
   (:action move :parameters (?from ?to)
       :precondition (and (room ?from) (room ?to) (at-robby ?from))
       :effect (and (at-robby ?to) (not (at-robby ?from))))
   (:action pick :parameters (?obj ?room ?gripper)
       :precondition (and (ball ?obj) (room ?room) (gripper ?gripper) (at ?obj ?room) (at-robby ?room) (free ?gripper))
       :effect (and (carry ?obj ?gripper) (not (at ?obj ?room)) (not (free ?gripper))))
   (:action drop :parameters (?obj ?room ?gripper)
       :precondition (and (ball ?obj) (room ?room) (gripper ?gripper) (carry ?obj ?gripper) (at-robby ?room))
       :effect (and (at ?obj ?room) (free ?gripper) (not (carry ?obj ?gripper)))))
)";

}  // namespace hpn::planner
