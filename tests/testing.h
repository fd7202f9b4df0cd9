// The tests' one shared fixture: a domain and a problem compiled from text
// through the pipeline every command runs (driver/pipeline.h), failures
// reported to GoogleTest, and the helpers every suite needs (reading a file,
// finding a built-in, an object or a region by name). planner/testing.h and
// stdlib/testing.h add what their suites need on top. Included by tests only.
#pragma once
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "driver/pipeline.h"
#include "planner/symbolic_world.h"

namespace hpn::testing {

inline std::string read(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

struct Loaded {
  driver::Pipeline p{""};
  bool ok = false;

  // `expect_ok`: a compile or build error is a test failure (else the test
  // reads the diagnostics itself).
  Loaded(const std::string& domain, const std::string& problem, const stdlib::WorldOptions& wo = {},
         bool expect_ok = true) {
    ok = p.load_text(domain, problem, wo);
    if (!ok && expect_ok) ADD_FAILURE() << p.errors();
  }
  const ir::Module& module() const { return p.module(); }
  // The task, or null when the problem did not compile.
  planner::Task* task() { return p.has_task() ? &p.task() : nullptr; }
  // The world; when the problem did not load, a symbolic stand-in for a
  // test that has already failed.
  planner::World& world() {
    if (ok) return p.world();
    static const ir::Module empty;
    static planner::Task none(empty);
    static planner::SymbolicWorld stand_in(none);
    return stand_in;
  }
  // The messages of the diagnostics of one kind, in the order reported.
  std::vector<std::string> messages(frontend::DiagKind kind) {
    std::vector<std::string> out;
    for (const auto& d : p.diags().diagnostics()) {
      if (d.kind == kind) out.push_back(d.message);
    }
    return out;
  }
  ir::BuiltinId builtin(const std::string& name) const {
    const auto& b = module().builtins;
    for (size_t i = 0; i < b.size(); ++i) {
      if (b[i].name == name) return ir::BuiltinId(static_cast<uint32_t>(i));
    }
    return ir::BuiltinId();
  }
  planner::ValueId obj(const std::string& name) {
    for (size_t i = 0; i < module().problem.objects.size(); ++i) {
      if (module().name(module().problem.objects[i].name) == name) return p.task().object_values[i];
    }
    return planner::kNoValue;
  }
  planner::ValueId region(const std::string& name) {
    for (size_t i = 0; i < module().problem.world.regions.size(); ++i) {
      if (module().name(module().problem.world.regions[i].name) == name) return p.task().region_values[i];
    }
    return planner::kNoValue;
  }
};

}  // namespace hpn::testing
