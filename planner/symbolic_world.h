// The symbolic world of docs/builtins.md: the state is the stored fluents
// alone. Executing a concrete step checks all of its operator's
// preconditions, at every level, in the current store; if any fails the step
// fails and nothing changes. Primitive names only label steps here.
#pragma once
#include "planner/world.h"

namespace hpn::planner {

// The symbolic world's execution check: every precondition of the step, at
// every level, holds now (computed ones asked of `world`); else why not.
ExecResult check_preconditions(Task& task, const StepInstance& step, World& world);

class SymbolicWorld : public World {
 public:
  explicit SymbolicWorld(Task& task) : task_(task) {}
  bool geometric() const override { return false; }
  uint64_t version() const override { return version_; }
  ValueId test(ir::BuiltinId, const std::vector<ValueId>&) override { return kNoValue; }
  CallResult call(ir::BuiltinId, const std::vector<ValueId>&) override {
    return CallResult{false, kNothing, "built-ins need a problem with a world"};
  }
  ExecResult execute(const StepInstance& step) override;
  ValueId home() override { return kNothing; }

 protected:
  Task& task_;

 private:
  uint64_t version_ = 0;
};

}  // namespace hpn::planner
