// The geometric world tests' fixture, on the shared one (tests/testing.h): a
// small domain and a problem whose world block is given as text, compiled
// into a Task with a GeometricWorld, plus helpers to call built-ins by name.
// Included by *_test.cc only.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "planner/task.h"
#include "stdlib/geo_world.h"
#include "tests/testing.h"

namespace hpn::stdlib {

inline const char* kTestDomain = R"(domain t
type Object
fluent Holding(): Object?
fluent In(o: Object, r: region): bool = test in_region
operator Noop achieves Holding() = nothing { prim none }
)";

struct TestWorld {
  std::unique_ptr<testing::Loaded> loaded;
  planner::Task* task = nullptr;
  GeometricWorld* w = nullptr;     // null when the start state is unusable (see issues)
  std::vector<WorldIssue> issues;  // the start state's problems (E0503), in the order found

  explicit TestWorld(const std::string& world_block, const std::string& objects = "a, b, c") {
    std::string problem = "problem p for t\nobject " + objects + ": Object\nworld {\n" + world_block +
                          "\n}\ninit Holding() = nothing\n";
    loaded = std::make_unique<testing::Loaded>(kTestDomain, problem, WorldOptions{}, false);
    task = loaded->task();
    w = loaded->p.geometric();
    for (const auto& d : loaded->p.diags().diagnostics()) {
      if (d.kind == frontend::DiagKind::BadGeometry) issues.push_back({d.loc, d.message});
    }
    if (!task) ADD_FAILURE() << loaded->p.errors();
  }
  ir::BuiltinId builtin(const std::string& name) const { return loaded->builtin(name); }
  ValueId obj(const std::string& name) const { return loaded->obj(name); }
  ValueId region(const std::string& name) const { return loaded->region(name); }
  ValueId call(const std::string& name, const std::vector<ValueId>& args) {
    auto r = w->call(builtin(name), args);
    EXPECT_TRUE(r.ok) << name << ": " << r.error;
    return r.value;
  }
  bool test(const std::string& name, const std::vector<ValueId>& args) {
    return w->test(builtin(name), args) == planner::kTrue;
  }
  ValueId start() { return task->values.state(false); }
  std::vector<ValueId> seq(ValueId v) { return task->values.get(v).elems; }
  uint32_t handle(ValueId v) { return task->values.get(v).handle; }
  // A step that runs primitive `prim` with `args`, for execute().
  planner::StepInstance primitive(const std::string& prim, std::vector<ValueId> args) const {
    planner::StepInstance s;
    s.has_prim = true;
    s.prim_builtin = builtin(prim);
    s.prim_args = std::move(args);
    return s;
  }
};

}  // namespace hpn::stdlib
