// path_blockers (geo_blockers.h): one region difference per body, the free
// room of the robot's inscribed disc less that body grown by the disc, and
// a component test of home and each grasp pose in it; and the disc's pieces.
#include "stdlib/geo_blockers.h"

#include <cmath>

namespace hpn::stdlib {

Polygon2 inscribed_disc(const Polygon2& robot_shape) {
  const double r = geometry::clearance_inside(robot_shape, {}, Vec2(0, 0)) - 1e-3;
  Polygon2 disc;
  if (r <= 0.01) return disc;
  for (int k = 0; k < 8; ++k) disc.pts.emplace_back(r * std::cos(k * M_PI / 4), r * std::sin(k * M_PI / 4));
  return disc;
}

Region disc_room(const Layout& l, const Polygon2& disc) {
  return geometry::placements_within(l.workspace, disc).subtract(l.obstacles.minkowski(disc));
}

std::vector<Polygon2> grown_by_disc(const Polygon2& shape, const Polygon2& disc) {
  std::vector<Polygon2> grown;
  for (const auto& piece : geometry::convex_pieces(shape)) {
    std::vector<Vec2> sums;
    for (const Vec2& p : piece.pts) {
      for (const Vec2& q : disc.pts) sums.push_back(p + q);
    }
    grown.push_back(geometry::convex_hull(std::move(sums)));
  }
  return grown;
}

int component_of(const Region& free, const Vec2& q) {
  const auto& parts = free.components();
  for (size_t i = 0; i < parts.size(); ++i) {
    if (geometry::clearance_inside(parts[i].outer, parts[i].holes, q) >= 0) return static_cast<int>(i);
  }
  return -1;
}

std::vector<std::vector<size_t>> path_blockers(const Scene& s) {
  std::vector<std::vector<size_t>> out(s.bodies.size());
  const Polygon2 disc = inscribed_disc(s.layout.robot_shape);
  if (disc.pts.empty()) return out;
  const Region room = disc_room(s.layout, disc);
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
    const Region free = room.subtract(Region::from_polygons(grown_by_disc(s.body_shape_at(b), disc)));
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

DiscRoom::DiscRoom(const Scene& s) : s_(s), disc_(inscribed_disc(s.layout.robot_shape)) {
  for (Vec2& v : disc_.pts) v *= 0.9;
  if (!disc_.pts.empty()) room_ = disc_room(s.layout, disc_);
}

void DiscRoom::update(const std::vector<bool>& standing) {
  if (disc_.pts.empty()) return;
  std::vector<Polygon2> grown;
  for (size_t p = 0; p < s_.bodies.size(); ++p) {
    if (!standing[p]) continue;
    for (Polygon2& g : grown_by_disc(s_.body_shape_at(p), disc_)) grown.push_back(std::move(g));
  }
  free_ = grown.empty() ? room_ : room_.subtract(Region::from_polygons(grown));
  home_part_ = component_of(free_, s_.layout.home.position());
}

bool DiscRoom::reaches(const Vec2& at, size_t q) const {
  if (disc_.pts.empty() || home_part_ < 0) return true;
  const int part = component_of(free_, at);
  if (part >= 0) return part == home_part_;
  for (const Polygon2& g : grown_by_disc(s_.body_shape_at(q), disc_)) {
    Vec2 c(0, 0);
    for (const Vec2& v : g.pts) c += v / static_cast<double>(g.pts.size());
    for (size_t i = 0; i < g.pts.size(); ++i) {
      const Vec2& a = g.pts[i];
      const Vec2& b = g.pts[(i + 1) % g.pts.size()];
      for (const Vec2& v : {a, Vec2((a + b) / 2)}) {
        if ((v - c).norm() > 0 && component_of(free_, v + (v - c).normalized() * 2e-3) == home_part_)
          return true;
      }
    }
  }
  return false;
}

}  // namespace hpn::stdlib
