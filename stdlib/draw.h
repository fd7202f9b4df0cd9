// The SVG drawing of geometric worlds and runs (draw.cc, over geometry/svg.h).
#pragma once
#include <string>

#include "ir/module.h"
#include "planner/hpn.h"

namespace hpn::stdlib {

class GeometricWorld;

enum class DrawResult { kOk, kNoWorld, kCannotWrite };

// Draws the geometric world (and, when `run` is given, its executed paths and
// final state) into the SVG file `path`; kNoWorld when `world` is null. Pass
// Pipeline::geometric(): the world the planner runs in may wrap it (plugins'
// built-ins, driver/extensions.h), so it is not found by its type.
DrawResult draw_svg(const ir::Module& m, const GeometricWorld* world, const planner::RunResult* run,
                    const std::string& path);

}  // namespace hpn::stdlib
