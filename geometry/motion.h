// Motion planning in SE(2) with OMPL: RRTConnect from a start pose to a goal
// pose for a footprint among the fixed pieces of a collision scene, then
// shortcut simplification. Validity is checked with FCL at a resolution of
// about a centimetre, against a footprint inflated by a small margin, so the
// path stays clear when re-checked finer (OMPL's own discrete check missed
// grazing contacts). Seeded once per process: the same calls give the same paths.
#pragma once
#include <optional>
#include <vector>

#include "geometry/collision.h"
#include "geometry/types.h"

namespace hpn::geometry {

// A scene the motion must not hit, but for the pieces of some owners.
struct Avoid {
  const CollisionScene* scene = nullptr;
  std::vector<int> ignore;
};

struct MotionRequest {
  Box2 bounds;               // of the robot's reference point
  std::vector<Avoid> avoid;  // checked in this order
  Footprint footprint;       // inflated by the caller if wanted
  Pose2 from, to;
  double time_limit = 1.0;  // 20,000 planner iterations a second (10x as a clock limit)
};

// Seeds OMPL's generator anew (each world calls it once, when it is built).
void seed_motion_planning(uint32_t seed);

std::optional<Path2> plan_motion(const MotionRequest& request);

// Is every pose of `path`, densified to `step` metres and `turn` radians,
// free of collision? On a collision, `owner` is the owner of the piece hit.
bool path_clear(const CollisionScene& scene, const Footprint& fp, const Path2& path,
                const std::vector<int>& ignore, double step, double turn, int* owner = nullptr);

}  // namespace hpn::geometry
