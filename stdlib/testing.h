// The geometric world tests' shared fixture: a small domain and a problem
// whose world block is given as text, compiled into a Task with a
// GeometricWorld, plus helpers to call built-ins by name. Included by
// *_test.cc only.
#pragma once
#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "frontend/compile.h"
#include "planner/task.h"
#include "stdlib/geo_world.h"

namespace hpn::stdlib {

inline const char* kTestDomain = R"(domain t
type Object
fluent Holding(): Object?
fluent In(o: Object, r: region): bool = test in_region
operator Noop achieves Holding() = nothing { prim none }
)";

struct TestWorld {
  frontend::Compilation c{""};
  std::unique_ptr<planner::Task> task;
  std::unique_ptr<GeometricWorld> w;
  std::vector<WorldIssue> issues;

  explicit TestWorld(const std::string& world_block, const std::string& objects = "a, b, c") {
    std::string problem = "problem p for t\nobject " + objects + ": Object\nworld {\n" + world_block +
                          "\n}\ninit Holding() = nothing\n";
    if (!c.compile_text(kTestDomain, problem)) {
      c.diags().sort();
      ADD_FAILURE() << c.diags().render_text(c.sources());
      return;
    }
    task = std::make_unique<planner::Task>(c.module());
    w = GeometricWorld::create(c.module(), *task, WorldOptions{}, &issues);
  }
  ir::BuiltinId builtin(const std::string& name) const {
    const auto& b = c.module().builtins;
    for (size_t i = 0; i < b.size(); ++i) {
      if (b[i].name == name) return ir::BuiltinId(static_cast<uint32_t>(i));
    }
    return ir::BuiltinId();
  }
  ValueId obj(const std::string& name) const {
    for (size_t i = 0; i < c.module().problem.objects.size(); ++i) {
      if (c.module().name(c.module().problem.objects[i].name) == name) return task->object_values[i];
    }
    return planner::kNoValue;
  }
  ValueId region(const std::string& name) const {
    for (size_t i = 0; i < c.module().problem.world.regions.size(); ++i) {
      if (c.module().name(c.module().problem.world.regions[i].name) == name) return task->region_values[i];
    }
    return planner::kNoValue;
  }
  ValueId call(const std::string& name, const std::vector<ValueId>& args) {
    auto r = w->call(builtin(name), args, *task);
    EXPECT_TRUE(r.ok) << name << ": " << r.error;
    return r.value;
  }
  bool test(const std::string& name, const std::vector<ValueId>& args) {
    return w->test(builtin(name), args, *task) == planner::kTrue;
  }
  ValueId start() { return task->values.intern(planner::Value::of(planner::VKind::kState)); }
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
