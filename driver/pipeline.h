// The one pipeline every command, test and benchmark runs: compile a domain
// and a problem (frontend::Compilation), build the run-time task
// (planner::Task), build its world (the geometric world for a problem with a
// `world { }` block, else the symbolic one), then run HPN. Each failure on
// the way is a diagnostic in diags(), located in the input where it has a
// place there, so every caller reports it the same way.
#pragma once
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "frontend/compile.h"
#include "planner/hpn.h"
#include "planner/task.h"
#include "planner/world.h"
#include "stdlib/world_options.h"

namespace hpn::stdlib {
class GeometricWorld;
}

namespace hpn::driver {

class Extensions;

// A world from outside hpn (Python's world=): made for the compiled problem
// and its task; null with *error set when it cannot be.
using WorldFactory =
    std::function<std::unique_ptr<planner::World>(const ir::Module&, planner::Task&, std::string* error)>;

// Reports each non-empty path of `paths` that cannot be read (missing, a
// folder, no permission) as an error with no place in any input, printed as
// `hpn: error: cannot read 'x.hpn': no such file` (docs/cli.md); true when
// every one can be read. The front end, reading a file it was given, would
// locate the error at line 1 of an empty file. Commands call it, through
// load() or directly, before they compile.
bool inputs_readable(const std::vector<std::string>& paths, frontend::DiagEngine& diags);

class Pipeline {
 public:
  explicit Pipeline(std::string stdlib_dir);
  ~Pipeline();
  Pipeline(const Pipeline&) = delete;
  Pipeline& operator=(const Pipeline&) = delete;

  // Built-ins from outside (plugins, Python): their signatures are visible to
  // the compiler, declared built-ins they implement run there. Set before
  // load(); `ext` must outlive the pipeline.
  void set_extensions(const Extensions* ext) { ext_ = ext; }
  // A world from outside, used instead of the geometric world for a problem
  // with a `world { }` block (whose description it may read from the module).
  void set_world_factory(WorldFactory f) { world_factory_ = std::move(f); }
  // Called once the task is made, before its world.
  void set_on_task(std::function<void(const ir::Module&, planner::Task&)> f) { on_task_ = std::move(f); }

  // Compiles the files (the problem may be empty: a domain alone) and, for a
  // problem, builds its task and world. False when anything failed; errors()
  // then says what (a file that cannot be read: inputs_readable()). The
  // compiled module stays available after a build error.
  bool load(const std::string& domain_path, const std::string& problem_path,
            const stdlib::WorldOptions& wo = {});
  // The same from source text (files named domain.hpn and problem.hpn).
  bool load_text(const std::string& domain_text, const std::string& problem_text,
                 const stdlib::WorldOptions& wo = {});

  // After a compilation made through compilation() directly (lint): builds
  // the task and world as load() does, so the start state's problems (a body
  // outside the workspace, the robot on a body) are diagnostics there too.
  // A module with a declared built-in that nothing loaded implements (a
  // plugin's, linted without it) is left unbuilt: true, nothing reported.
  bool check_start_state(const stdlib::WorldOptions& wo = {});

  // Runs HPN on the task and world that load() built.
  planner::RunResult run(const planner::HpnOptions& options);

  const ir::Module& module() const { return compilation_.module(); }
  bool has_world_block() const { return module().problem.world.present; }
  bool has_task() const { return task_ != nullptr; }
  planner::Task& task() { return *task_; }
  planner::World& world() { return *world_; }
  // The geometric world, or null for a symbolic problem.
  stdlib::GeometricWorld* geometric() { return geometric_; }
  frontend::Compilation& compilation() { return compilation_; }
  frontend::DiagEngine& diags() { return compilation_.diags(); }
  // Every diagnostic so far, sorted, as `file:line:col: error: ...` text.
  std::string errors();

 private:
  bool build(const stdlib::WorldOptions& wo);
  void register_declarations();
  bool check_implemented(bool external_world);

  frontend::Compilation compilation_;
  std::unique_ptr<planner::Task> task_;
  std::unique_ptr<planner::World> world_;
  stdlib::GeometricWorld* geometric_ = nullptr;
  const Extensions* ext_ = nullptr;
  WorldFactory world_factory_;
  std::function<void(const ir::Module&, planner::Task&)> on_task_;
};

}  // namespace hpn::driver
