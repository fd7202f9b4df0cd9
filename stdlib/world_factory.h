// The bridge from the CLI to the geometric world: builds the planner World
// for a problem with a `world { }` block, and draws worlds and runs as SVG.
// The implementation lives over geometry/ and is the only place that knows
// both the planner's values and the geometric types.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "ir/module.h"
#include "planner/hpn.h"
#include "planner/task.h"
#include "planner/world.h"

namespace hpn::stdlib {

struct WorldOptions {
  uint64_t seed = 0;
  double slip = 0;
};

// A problem with the world's start state, located in the problem file.
struct WorldIssue {
  ir::SourceLoc loc;
  std::string message;
};

// Null (with `issues` filled) when the world's geometry is unusable.
std::unique_ptr<planner::World> make_geometric_world(const ir::Module& m, planner::Task& task,
                                                     const WorldOptions& options,
                                                     std::vector<WorldIssue>* issues);

// Draws the world (and, when `run` is given, its executed paths and final state).
bool draw_svg(const ir::Module& m, planner::Task& task, planner::World& world, const planner::RunResult* run,
              const std::string& path, std::string* error);

}  // namespace hpn::stdlib
