// path_blockers (geo_blockers.h): one region difference per body, the free
// room of the robot's inscribed disc less that body grown by the disc, and
// a component test of home and each grasp pose in it.
#include "stdlib/geo_blockers.h"

#include <cmath>

namespace hpn::stdlib {

namespace {

// The component of `free` whose inside holds q, or -1.
int component_of(const Region& free, const Vec2& q) {
  const auto& parts = free.components();
  for (size_t i = 0; i < parts.size(); ++i) {
    if (geometry::clearance_inside(parts[i].outer, parts[i].holes, q) >= 0) return static_cast<int>(i);
  }
  return -1;
}

}  // namespace

std::vector<std::vector<size_t>> path_blockers(const Scene& s) {
  std::vector<std::vector<size_t>> out(s.bodies.size());
  // The largest disc about the robot's reference point inside its shape, as
  // an octagon 1 mm smaller (as GeoCache::disc_may_pass).
  const double r = geometry::clearance_inside(s.layout.robot_shape, {}, Vec2(0, 0)) - 1e-3;
  if (r <= 0.01) return out;
  Polygon2 disc;
  for (int k = 0; k < 8; ++k) disc.pts.emplace_back(r * std::cos(k * M_PI / 4), r * std::sin(k * M_PI / 4));
  const Region room =
      geometry::placements_within(s.layout.workspace, disc).subtract(s.layout.obstacles.minkowski(disc));
  const Vec2 home = s.layout.home.position();
  std::vector<Vec2> grasp(s.bodies.size());
  std::vector<bool> reachable(s.bodies.size(), false);
  const int home_part = component_of(room, home);
  if (home_part < 0) return out;
  for (size_t a = 0; a < s.bodies.size(); ++a) {
    if (!s.bodies[a].present || s.bodies[a].held) continue;
    grasp[a] = s.grasp_pose(static_cast<int>(a), s.bodies[a].pose).position();
    reachable[a] = component_of(room, grasp[a]) == home_part;
  }
  for (size_t b = 0; b < s.bodies.size(); ++b) {
    if (!s.bodies[b].present || s.bodies[b].held) continue;
    std::vector<Polygon2> grown;
    for (const auto& piece : geometry::convex_pieces(s.body_shape_at(b))) {
      std::vector<Vec2> sums;
      for (const Vec2& p : piece.pts) {
        for (const Vec2& q : disc.pts) sums.push_back(p + q);
      }
      grown.push_back(geometry::convex_hull(std::move(sums)));
    }
    const Region free = room.subtract(Region::from_polygons(grown));
    const int from = component_of(free, home);
    for (size_t a = 0; a < s.bodies.size(); ++a) {
      if (a == b || !reachable[a]) continue;
      // An end on no component's inside (on an edge, or in b's grown
      // shape: b is in the way where the robot stands) blocks nothing here;
      // rank_bodies counts the bodies met where the robot stands already.
      const int to = component_of(free, grasp[a]);
      if (from >= 0 && to >= 0 && from != to) out[a].push_back(b);
    }
  }
  return out;
}

}  // namespace hpn::stdlib
