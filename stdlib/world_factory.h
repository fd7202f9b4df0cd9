// The world's options (seed, slip) and its start-state issues, and the SVG
// drawing of worlds and runs.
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

class GeometricWorld;

enum class DrawResult { kOk, kNoWorld, kCannotWrite };

// Draws the geometric world (and, when `run` is given, its executed paths and
// final state) into the SVG file `path`; kNoWorld when `world` is null. Pass
// Pipeline::geometric(): the world the planner runs in may wrap it (plugins'
// built-ins, driver/extensions.h), so it is not found by its type.
DrawResult draw_svg(const ir::Module& m, const GeometricWorld* world, const planner::RunResult* run,
                    const std::string& path);

}  // namespace hpn::stdlib
