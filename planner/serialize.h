// Serializing an abstract plan before it is refined (docs/planner.md,
// "Serialization"): an order of the same steps that finishes what it starts.
// An abstract plan's order is free where its levels do not see the steps'
// interactions, and the search breaks such ties blindly: it may wash every
// object before putting any away, filling a small washer so that the first
// one out is blocked by the last one in, or clean the rooms with boxes in
// them first, with only rooms still to be cleaned to park the boxes in.
#pragma once
#include <vector>

#include "planner/search.h"

namespace hpn::planner {

// Reorders `steps`, a plan for `goal` at `levels` from the current state,
// greedily: first, where the plan's own first step cannot be done now, the
// earliest step all of whose preconditions, at every level, hold now (a
// room with nothing on its floor); after each step, the next one on the
// same first argument (the object just washed is put away next); else the
// next step that can be done now; else the earliest step left. A candidate
// is taken only when the whole order is still a plan at `levels` (every g_i
// regressed anew, the first step's preimage holding now); a step `charged`
// (may be null) is not moved to the front. Plans with a definitional step
// keep their order. Returns whether the order changed.
bool serialize_steps(Task& task, World& world, const Goal& goal, const Levels& levels,
                     const Penalties* charged, std::vector<PlanStep>* steps);

}  // namespace hpn::planner
