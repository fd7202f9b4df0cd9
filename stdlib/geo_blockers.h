// Which bodies stand on every way to another (geo_blockers.cc): for the
// order of moving bodies (rank_bodies), so that a box in the only doorway to
// a room is moved before the boxes in that room. With the pieces it shares
// with GeoCache::disc_may_pass: the robot's inscribed disc, the room it has
// among the fixed obstacles, shapes grown by it, and which part of a free
// room holds a point.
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

// The largest disc about the robot's reference point inside its shape, as
// an octagon 1 mm smaller (so never larger); empty when under 1 cm across.
Polygon2 inscribed_disc(const Polygon2& robot_shape);
// Where the disc's centre may be: in the workspace, clear of the obstacles.
Region disc_room(const Layout& l, const Polygon2& disc);
// A shape grown by the disc, as its convex pieces each grown (the hull of
// their vertex sums).
std::vector<Polygon2> grown_by_disc(const Polygon2& shape, const Polygon2& disc);
// The component of `free` whose inside holds q, or -1 (on an edge, or in
// no component).
int component_of(const Region& free, const Vec2& q);

// The room of the robot's inscribed disc, shrunk by a tenth, past the fixed
// obstacles and some of the bodies (update), and whether home's part of it
// reaches where the robot would stand to grasp a body: a relaxation, false
// only when no path there can exist past those bodies. Shrunk because the
// robot standing beside a body touches it, which would put the grasp pose
// on the edge of that body grown by the whole disc.
class DiscRoom {
 public:
  explicit DiscRoom(const Scene& s);
  // The bodies standing: those marked, where they are now.
  void update(const std::vector<bool>& standing);
  // Does home's part reach `at`, the robot's reference point grasping body
  // q? Where `at` lies in no part (the robot stands over q, or touches a
  // body), whether it reaches q's edge: points 2 mm outside the corners and
  // edge midpoints of q grown by the disc. True when there is no disc.
  bool reaches(const Vec2& at, size_t q) const;

 private:
  const Scene& s_;
  Polygon2 disc_;
  Region room_, free_;
  int home_part_ = -1;
};

}  // namespace hpn::stdlib
