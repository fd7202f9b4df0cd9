// The planner tests' shared fixture: a domain and a problem compiled from
// text into a Task with a symbolic world, plus helpers to read example files
// and to print a run's primitives. Included by *_test.cc only.
#pragma once
#include <gtest/gtest.h>

#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "frontend/compile.h"
#include "planner/hpn.h"
#include "planner/instantiate.h"
#include "planner/symbolic_world.h"
#include "planner/task.h"

namespace hpn::planner {

inline std::string read(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

struct Fixture {
  frontend::Compilation c{""};
  std::unique_ptr<Task> task;
  SymbolicWorld world;

  Fixture(const std::string& domain, const std::string& problem) {
    bool ok = c.compile_text(domain, problem);
    if (!ok) {
      c.diags().sort();
      ADD_FAILURE() << c.diags().render_text(c.sources());
      return;
    }
    task = std::make_unique<Task>(c.module());
  }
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
  std::vector<std::string> prims(const RunResult& r) const {
    std::vector<std::string> out;
    for (const auto& s : r.steps) {
      std::string line = s.prim + "(";
      for (size_t i = 0; i < s.args.size(); ++i) line += (i ? ", " : "") + s.args[i];
      out.push_back(line + ")" + (s.ok ? "" : " [failed]"));
    }
    return out;
  }
};

}  // namespace hpn::planner
