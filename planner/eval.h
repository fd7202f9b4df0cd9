// The expression evaluator: computes the value of an IR expression for one
// binding of an operator's slots, against the start state (the store and the
// world) and the goal being regressed. A failure (an unbound variable, a
// built-in that cannot answer, division by zero) is a value, not an
// exception: eval returns kNoValue and error() says why.
#pragma once
#include <string>
#include <vector>

#include "ir/module.h"
#include "planner/state.h"
#include "planner/task.h"
#include "planner/world.h"

namespace hpn::planner {

class Evaluator {
 public:
  // `flat_start`: `start` is the state a flat plan starts from, a state value
  // of its own (Value::i = 1) that suggesters can tell apart; see
  // Instantiator.
  Evaluator(Task& task, World& world, const Goal* goal, bool flat_start = false)
      : task_(task), world_(world), goal_(goal), flat_start_(flat_start) {}

  ValueId eval(const ir::Expr& e, std::vector<ValueId>& env);
  const std::string& error() const { return error_; }
  // The last built-in call that answered an empty sequence with a reason:
  // "suggest_placements(a, bin, start) returned nothing: ...", else "".
  const std::string& empty_note() const { return empty_note_; }
  // The last empty answer was CallResult::not_applicable.
  bool not_applicable() const { return not_applicable_; }

 private:
  ValueId fail(std::string why);
  ValueId compr(const ir::Expr& e, std::vector<ValueId>& env);
  // A built-in's call (a test asks the world; a function or suggester goes
  // through the task's memo); a set literal or a candidate list (which
  // flattens sequences and drops `nothing`); a binary operator on values.
  ValueId call(const ir::Expr& e, std::vector<ValueId>& env);
  ValueId elements(const ir::Expr& e, std::vector<ValueId>& env, bool candidates);
  ValueId binary(const ir::Expr& e, ValueId a, ValueId b);
  ValueId known_arg(const ir::Expr& e, size_t i, const std::vector<ValueId>& env) const;
  ValueId arith(const ir::Expr& e, ValueId a, ValueId b);
  bool match(const ir::Expr& pat, ValueId v, std::vector<ValueId>& env, std::vector<uint32_t>* bound);

  Task& task_;
  World& world_;
  const Goal* goal_;
  bool flat_start_;
  std::string error_;
  std::string empty_note_;
  bool not_applicable_ = false;
};

// The value of a constant expression of init or goal (objects, regions,
// numbers, strings, booleans, nothing, sets of those); kNoValue otherwise.
ValueId constant_value(Task& task, const ir::Expr& e);

}  // namespace hpn::planner
