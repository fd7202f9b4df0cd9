// Where the robot carrying a body can take it from home without turning
// and without touching anything (GeoCache::carry_reaches): the body's
// centres, with the robot standing at its grip, clear of the workspace's
// edges and the fixed obstacles (kept for good) and of the other bodies'
// clearance (per scene version), on a grid flooded from home's point.
// Grid points, not the free space's parts: the union and difference of
// every body's clearance cost more than the parking they rank.
#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>

#include "geometry/grid.h"
#include "geometry/region.h"
#include "stdlib/geo_cache.h"

namespace hpn::stdlib {

const Region& GeoCache::carry_room(int o, double theta) {
  auto key = std::make_pair(o, theta_key(theta));
  auto it = carry_room_.find(key);
  if (it != carry_room_.end()) return it->second;
  const Pose2 robot_at = s_.grasp_pose(o, Pose2{0, 0, theta});
  const Polygon2 body = s_.oriented_shape(o, theta);
  const Polygon2 robot = geometry::transformed(s_.layout.robot_shape, robot_at);
  const Region& ws = s_.layout.workspace;
  const Region& obstacles = s_.layout.obstacles;
  Region room = geometry::placements_within(ws, body).intersect(geometry::placements_within(ws, robot));
  if (!obstacles.empty()) {
    room = room.subtract(obstacles.minkowski(geometry::reflected(body)))
               .subtract(obstacles.minkowski(geometry::reflected(robot)));
  }
  return carry_room_.emplace(key, std::move(room)).first->second;
}

bool GeoCache::carry_reaches(int o, double theta, const Vec2& p) {
  if (carry_version_ != s_.version) {
    carry_.clear();
    carry_version_ = s_.version;
  }
  auto key = std::make_pair(o, theta_key(theta));
  auto it = carry_.find(key);
  if (it == carry_.end()) it = carry_.emplace(key, carry_grid(o, theta)).first;
  // The grid points about p: reached when one of them is.
  const CarryGrid& g = it->second;
  const int ix = static_cast<int>(std::floor((p.x() - g.x0) / g.h)),
            iy = static_cast<int>(std::floor((p.y() - g.y0) / g.h));
  for (int jy = iy; jy <= iy + 1; ++jy) {
    for (int jx = ix; jx <= ix + 1; ++jx) {
      if (g.inside(jx, jy) && g.reached[g.cell(jx, jy)]) return true;
    }
  }
  return false;
}

GeoCache::CarryGrid GeoCache::carry_grid(int o, double theta) {
  const Region& room = carry_room(o, theta);
  std::vector<geometry::RingsView> parts, near;
  for (const auto& part : room.components()) parts.push_back({&part.outer, &part.holes});
  for (const Region* c : others_clearance(o, theta)) {
    for (const auto& part : c->components()) near.push_back({&part.outer, &part.holes});
  }
  CarryGrid g;
  const geometry::Box2 b = s_.layout.workspace.bounds();
  g.h = std::clamp(std::min(b.hi.x() - b.lo.x(), b.hi.y() - b.lo.y()) / 60, 0.01, 0.05);
  g.x0 = b.lo.x();
  g.y0 = b.lo.y();
  g.nx = static_cast<int>(std::floor((b.hi.x() - b.lo.x()) / g.h)) + 1;
  g.ny = static_cast<int>(std::floor((b.hi.y() - b.lo.y()) / g.h)) + 1;
  std::vector<char> free(static_cast<size_t>(g.nx) * static_cast<size_t>(g.ny), 0);
  g.reached.assign(free.size(), 0);
  for (const auto& hit : geometry::grid_inside(parts, near, g.x0, g.y0, b.hi.x(), b.hi.y(), g.h, 0,
                                               std::numeric_limits<size_t>::max())) {
    const size_t i = g.index(hit.p);
    if (i < free.size()) free[i] = 1;
  }
  // Home's point: the body's centre with the robot at home, or the free
  // grid point nearest it (home against a wall).
  const Vec2 c = s_.layout.home.position() - s_.grasp_pose(o, Pose2{0, 0, theta}).position();
  size_t start = free.size();
  double best = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < free.size(); ++i) {
    if (!free[i]) continue;
    double d = (g.point(i) - c).squaredNorm();
    if (d < best) best = d, start = i;
  }
  if (start == free.size()) return g;
  std::deque<size_t> open{start};
  g.reached[start] = 1;
  while (!open.empty()) {
    const size_t i = open.front();
    open.pop_front();
    const int ix = static_cast<int>(i % static_cast<size_t>(g.nx)),
              iy = static_cast<int>(i / static_cast<size_t>(g.nx));
    const int step[4][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
    for (const auto& d : step) {
      const int jx = ix + d[0], jy = iy + d[1];
      if (!g.inside(jx, jy)) continue;
      const size_t j = g.cell(jx, jy);
      if (free[j] && !g.reached[j]) g.reached[j] = 1, open.push_back(j);
    }
  }
  return g;
}

}  // namespace hpn::stdlib
