// The world interface: all the planner knows of geometry. A world is made
// for one task (whose values it reads and interns its answers in); it
// evaluates the tests behind computed fluents, answers built-in functions
// and suggesters, and executes primitives, which it may refuse. The symbolic
// world and the geometric world (stdlib/) implement it; planner_test.cc
// derives worlds that refuse or misreport steps.
// Shaped after OMPL's narrow interfaces: outcomes are values, not exceptions.
#pragma once
#include <string>
#include <utility>
#include <vector>

#include "ir/ids.h"
#include "ir/types.h"
#include "planner/state.h"

namespace hpn::planner {

class Task;

// A side effect: ground, or a pattern over every atom it matches (`effect
// forall X: T. F(..., X, ..., X) = V`): the quantified variable stands in
// each wildcard position (args[i] == kNoValue), one value in all of them,
// and may be the value too.
struct EffectPattern {
  ir::FluentId fluent;
  std::vector<ValueId> args;
  std::vector<ir::TypeRef> wild_types;  // per argument; meaningful where args[i] == kNoValue
  ValueId value = kNoValue;             // kNoValue where value_is_var
  bool value_is_var = false;            // the value is the quantified variable's
  std::vector<Lit> when;                // a conditional effect: it happens where these hold before the step
};

// One ground operator instance: what regression chose and execution runs.
struct StepInstance {
  ir::OperatorId op;
  std::vector<ValueId> env;  // every slot's value (kNoValue: unbound)
  Lit target;
  std::vector<std::pair<uint32_t, Lit>> pres;  // (level, literal), every level
  // The last `target_when` of `pres` are the conditions of a conditional
  // target (ir::Clause::when_target): regression needs them, but the step
  // is applicable without them (it then leaves the target alone).
  uint32_t target_when = 0;
  std::vector<EffectPattern> effects;
  bool has_prim = false;
  ir::SymbolId prim;
  ir::BuiltinId prim_builtin;  // valid for registered primitives
  std::vector<ValueId> prim_args;
  double cost = 1;

  // The preconditions of the step itself: all but the target's conditions.
  size_t step_pres() const { return pres.size() - target_when; }
  bool conditional() const {  // some effect, or the target, is conditional
    if (target_when) return true;
    for (const auto& e : effects) {
      if (!e.when.empty()) return true;
    }
    return false;
  }
};

struct CallResult {
  CallResult() = default;
  CallResult(bool answered, ValueId v, std::string why) : ok(answered), value(v), error(std::move(why)) {}
  bool ok = false;
  ValueId value = kNothing;
  std::string error;  // why it could not be answered
  std::string note;   // for a suggester that answered nothing: why (may be empty)
  // An empty answer that says the question does not arise (a look for a
  // body whose pose is known): an operator left without candidates by it is
  // not a rejection the explanation of a failed search lists.
  bool not_applicable = false;
};

// A body a primitive saw (a look): its name and where it was reported.
struct Sighting {
  std::string body;
  double x = 0, y = 0;
};

struct ExecResult {
  bool ok = false;
  std::string reason;  // why the world refused
};

class World {
 public:
  virtual ~World() = default;
  virtual bool geometric() const = 0;
  // Changes whenever the world's state changes; memoised answers are keyed by it.
  virtual uint64_t version() const = 0;
  // The value of a computed fluent's test on the current state.
  virtual ValueId test(ir::BuiltinId test, const std::vector<ValueId>& args) = 0;
  // A function or suggester.
  virtual CallResult call(ir::BuiltinId fn, const std::vector<ValueId>& args) = 0;
  // Executes a concrete step's primitive on the world's own state; on
  // refusal nothing changes. The operator's target and side effects on the
  // stored fluents are applied by the caller (Instantiator::apply_effects),
  // never by the world.
  virtual ExecResult execute(const StepInstance& step) = 0;
  // The robot's home pose, as a value.
  virtual ValueId home() = 0;
  // A hash of the world's own state beyond the task's store (the bodies'
  // poses, what the robot holds), equal for equal states: HPN notices by it
  // when a run returns to a state it has left (planner/hpn.cc). 0: none.
  virtual uint64_t fingerprint() const { return 0; }
  // Messages of the failures the world's own code raised so far (built-ins
  // and worlds from outside hpn, driver/extensions.h): the run's
  // explanation lists them.
  virtual std::vector<std::string> errors() const { return {}; }
  // A world that does not know its own state exactly (BELIEF.md): test()
  // answers what it believes with the run's confidence; test_true() what
  // holds in the true world, believed() the probability it gives the test.
  virtual bool partially_observed() const { return false; }
  // What the last primitive executed saw (a look's detections; none for others).
  virtual std::vector<Sighting> sightings() const { return {}; }
  virtual ValueId test_true(ir::BuiltinId t, const std::vector<ValueId>& args) { return test(t, args); }
  virtual double believed(ir::BuiltinId, const std::vector<ValueId>&) { return 1; }
  // A body's place in the world's order of moving bodies (a path to one
  // crosses only bodies earlier in it, where it can), from 0; -1 for a
  // value that is no body, and in a world without such an order.
  virtual int move_order(ValueId) const { return -1; }
  // The candidates the suggesters gave admit no plan even relaxed (a cycle
  // of bodies each in another's way): give others, where the world can,
  // for the calls made from now on (version() changes with them, so the
  // memo forgets the old answers). False when it has none to give.
  virtual bool offer_alternatives() { return false; }
};

}  // namespace hpn::planner
