// The one pipeline every command, test and benchmark runs: compile a domain
// and a problem (frontend::Compilation), build the run-time task
// (planner::Task), build its world (the geometric world for a problem with a
// `world { }` block, else the symbolic one), then run HPN. Each failure on
// the way is a diagnostic in diags(), located in the input where it has a
// place there, so every caller reports it the same way.
#pragma once
#include <memory>
#include <string>

#include "frontend/compile.h"
#include "planner/hpn.h"
#include "planner/task.h"
#include "planner/world.h"
#include "stdlib/world_factory.h"

namespace hpn::stdlib {

class GeometricWorld;

class Pipeline {
 public:
  explicit Pipeline(std::string stdlib_dir);
  ~Pipeline();
  Pipeline(const Pipeline&) = delete;
  Pipeline& operator=(const Pipeline&) = delete;

  // Compiles the files (the problem may be empty: a domain alone) and, for a
  // problem, builds its task and world. False when anything failed; errors()
  // then says what. The compiled module stays available after a build error.
  bool load(const std::string& domain_path, const std::string& problem_path, const WorldOptions& wo = {});
  // The same from source text (files named domain.hpn and problem.hpn).
  bool load_text(const std::string& domain_text, const std::string& problem_text,
                 const WorldOptions& wo = {});

  // Runs HPN on the task and world that load() built.
  planner::RunResult run(const planner::HpnOptions& options);

  const ir::Module& module() const { return compilation_.module(); }
  bool has_world_block() const { return module().problem.world.present; }
  bool has_task() const { return task_ != nullptr; }
  planner::Task& task() { return *task_; }
  planner::World& world() { return *world_; }
  // The geometric world, or null for a symbolic problem.
  GeometricWorld* geometric() { return geometric_; }
  frontend::Compilation& compilation() { return compilation_; }
  frontend::DiagEngine& diags() { return compilation_.diags(); }
  // Every diagnostic so far, sorted, as `file:line:col: error: ...` text.
  std::string errors();

 private:
  bool build(const WorldOptions& wo);

  frontend::Compilation compilation_;
  std::unique_ptr<planner::Task> task_;
  std::unique_ptr<planner::World> world_;
  GeometricWorld* geometric_ = nullptr;
};

}  // namespace hpn::stdlib
