// A world written in Python (hpn.solve(..., world=W)): hpn's planner asks
// W.test / W.call / W.execute by built-in name, W.home() for the robot's
// home pose, and W.version() / W.fingerprint() when W has them. A Python
// exception in W is a failed call or a refused step carrying its message,
// never a crash. docs/extending.md is the interface's reference.
#pragma once
#include <pybind11/pybind11.h>

#include <string>
#include <vector>

#include "planner/world.h"
#include "python/bridge.h"

namespace hpn::python {

class PyWorld : public planner::World {
 public:
  PyWorld(py::object world, Bridge& bridge, const ir::Module& m);
  bool geometric() const override { return true; }
  uint64_t version() const override;
  planner::ValueId test(ir::BuiltinId t, const std::vector<planner::ValueId>& args) override;
  planner::CallResult call(ir::BuiltinId fn, const std::vector<planner::ValueId>& args) override;
  planner::ExecResult execute(const planner::StepInstance& step) override;
  planner::ValueId home() override;
  uint64_t fingerprint() const override;
  std::vector<std::string> errors() const override { return errors_; }
  // A world with test_true(name, args) is partially observed (docs/belief.md):
  // its test() answers what it believes, test_true() the truth, believed()
  // (optional, else 1) the probability of a test.
  bool partially_observed() const override { return has_test_true_; }
  planner::ValueId test_true(ir::BuiltinId t, const std::vector<planner::ValueId>& args) override;
  double believed(ir::BuiltinId t, const std::vector<planner::ValueId>& args) override;
  std::vector<planner::Sighting> sightings() const override { return seen_; }

 private:
  const std::string& name(ir::BuiltinId b) const { return m_.builtins[b.index()].name; }
  bool prelude_default(ir::BuiltinId fn, const std::vector<planner::ValueId>& args, planner::CallResult* out);

  py::object world_;
  Bridge& bridge_;
  const ir::Module& m_;
  bool has_version_, has_fingerprint_, has_test_true_, has_believed_;
  std::vector<planner::Sighting> seen_;  // what the last execute reported
  uint64_t steps_ = 0;                   // executions, the version of a world without version()
  planner::ValueId home_ = planner::kNoValue;
  std::vector<std::string> errors_;
};

// The problem's `world { }` block as a dict, for W.setup(spec).
py::dict world_spec(const ir::Module& m);

}  // namespace hpn::python
