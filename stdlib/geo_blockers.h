// Which bodies stand on every way to another (geo_blockers.cc): for the
// order of moving bodies (rank_bodies), so that a box in the only doorway to
// a room is moved before the boxes in that room.
#pragma once
#include <cstddef>
#include <vector>

#include "stdlib/geo_scene.h"

namespace hpn::stdlib {

// blockers[a]: the bodies b such that the robot's inscribed disc can get
// from home to where the robot stands to grasp a past the fixed obstacles,
// but not once b stands where it is now (every other body gone). A
// relaxation, so a body named blocks a in the world too: whatever the robot
// carries, it covers that disc. Empty where the robot has no disc worth
// testing.
std::vector<std::vector<size_t>> path_blockers(const Scene& s);

}  // namespace hpn::stdlib
