// The routes the bare robot takes from home, and how many of the likely
// future routes (to each named region, to each other body along the path
// planned for it) a parked body would stand in: the cost parking minimises.
#include <algorithm>
#include <cmath>

#include "geometry/motion.h"
#include "stdlib/geo_cache.h"

namespace hpn::stdlib {

namespace {
double radius(const Polygon2& p) {
  double r = 0;
  for (const auto& v : p.pts) r = std::max(r, v.norm());
  return r;
}
}  // namespace

const std::vector<Vec2>& GeoCache::route_to(const Vec2& target) {
  auto key = std::make_pair(std::llround(target.x() * 1e6), std::llround(target.y() * 1e6));
  auto it = routes_.find(key);
  if (it != routes_.end()) return it->second;
  std::vector<Vec2> line{s_.layout.home.position()};
  geometry::MotionRequest req = s_.from_home(s_.robot_footprint(-1, kPlanningMargin),
                                             Pose2{target.x(), target.y(), s_.layout.home.theta});
  req.avoid = {{&s_.layout.fixed, {}}};
  req.time_limit = 0.5;
  if (!s_.layout.fixed.collides(req.footprint, req.to)) {
    if (auto path = geometry::plan_motion(req)) {
      line.clear();
      for (const auto& q : path->poses) line.push_back(q.position());
    }
  }
  if (line.size() < 2) line.push_back(target);  // no route: the straight line stands in
  return routes_.emplace(key, std::move(line)).first->second;
}

int GeoCache::corridors_blocked(int o, const Vec2& p) {
  if (corridors_version_ != s_.version || corridors_paths_ != s_.paths.size()) {
    corridors_.clear();
    corridor_lines_.clear();
    corridors_version_ = s_.version;
    corridors_paths_ = s_.paths.size();
  }
  PointKey key{o, std::llround(p.x() * 1e6), std::llround(p.y() * 1e6)};
  auto known = corridors_.find(key);
  if (known != corridors_.end()) return known->second;
  auto lines = corridor_lines_.find(o);
  if (lines == corridor_lines_.end()) lines = corridor_lines_.emplace(o, corridor_lines(o)).first;
  int n = 0;
  for (const Corridor& c : lines->second) {
    if (p.x() < c.box.lo.x() || p.x() > c.box.hi.x() || p.y() < c.box.lo.y() || p.y() > c.box.hi.y())
      continue;
    for (size_t i = 0; i + 1 < c.line.size(); ++i) {
      if (geometry::segment_distance(p, c.line[i], c.line[i + 1]) < c.width) {
        ++n;
        break;
      }
    }
  }
  // Standing in a named region (a washer, a storage shelf, a room) takes
  // room that a goal is likely to want.
  double grow = radius(s_.bodies[static_cast<size_t>(o)].shape);
  for (const auto& r : s_.regions) {
    if (r.name.empty()) break;  // named regions come first
    geometry::Box2 b = r.area.bounds();
    bool inside = p.x() > b.lo.x() - grow && p.x() < b.hi.x() + grow && p.y() > b.lo.y() - grow &&
                  p.y() < b.hi.y() + grow;
    n += inside ? 1 : 0;
  }
  corridors_.emplace(key, n);
  return n;
}

std::vector<GeoCache::Corridor> GeoCache::corridor_lines(int o) {
  std::vector<Corridor> out;
  double parked = radius(s_.bodies[static_cast<size_t>(o)].shape);
  double width = radius(s_.layout.robot_shape) + 2 * parked + 0.05;
  auto add = [&](std::vector<Vec2> line, double w) {
    Corridor c{std::move(line), w, {}};
    c.box.lo = c.box.hi = c.line.front();
    for (const Vec2& v : c.line) c.box.extend(v);
    c.box.lo -= Vec2(w, w);
    c.box.hi += Vec2(w, w);
    out.push_back(std::move(c));
  };
  for (const auto& r : s_.regions) {
    if (r.name.empty()) break;  // named regions come first
    geometry::Box2 b = r.area.bounds();
    add(route_to((b.lo + b.hi) / 2), width);
  }
  // The way to another body is the path planned for it where there is one
  // (taken back carrying it: as wide as the robot or as the reach of the
  // body at its grip, whichever is wider), else the route to it.
  for (size_t q = 0; q < s_.bodies.size(); ++q) {
    if (static_cast<int>(q) == o || !s_.bodies[q].present || s_.bodies[q].held) continue;
    const Path2* planned = s_.known_path_to(q);
    if (planned == nullptr) {
      add(route_to(s_.bodies[q].pose.position()), width);
      continue;
    }
    std::vector<Vec2> along;
    for (const Pose2& at : planned->poses) along.push_back(at.position());
    double reach = std::max(radius(s_.layout.robot_shape),
                            s_.bodies[q].grip.position().norm() + radius(s_.bodies[q].shape));
    add(std::move(along), reach + parked + 0.05);
  }
  return out;
}

}  // namespace hpn::stdlib
