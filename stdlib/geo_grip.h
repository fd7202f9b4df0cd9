// How the robot holds each body, and in what order bodies are moved
// (geo_grip.cc says how they are chosen): functions of the scene, run once
// when the world is built and again for a body whose believed pose moves;
// grip_options also when the paths suggester holds a body from another side
// (Suggesters::regrip, geo_paths.cc).
#pragma once
#include <cstddef>
#include <vector>

#include "stdlib/geo_scene.h"

namespace hpn::stdlib {

// One place the robot may stand to grasp a body (world coordinates), with
// the bodies it touches there: those must be moved before it.
struct GripOption {
  Pose2 at;
  std::vector<int> met;
};

// Changes `choice` (an index into each body's options, or any value for a
// body without options) so that the bodies that must move before others
// form no cycle where one grip at a time can undo it: while a cycle is left,
// the single change that leaves the fewest bodies on cycles (then the fewest
// touched) is made. Returns how many bodies remain on cycles.
size_t untangle_grips(const std::vector<std::vector<GripOption>>& options, std::vector<size_t>* choice);

// The places the robot may stand to grasp body o: over it, else beside it.
std::vector<GripOption> grip_options(const Scene& s, size_t o);
// Body::grip of every body, chosen once from the start state, nearest home
// first, then untangled.
void choose_grips(Scene* s);
// Sets Body::rank from the start state: bodies the robot touches where it
// stands to grasp a body, and bodies on every way there (path_blockers),
// come before it; otherwise (and to break cycles) bodies nearer home come
// first.
void rank_bodies(Scene* s);

}  // namespace hpn::stdlib
