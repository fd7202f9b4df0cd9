// The suggesters: a few deterministic candidates, best first. Placements come
// from free space (the target region eroded by the body's footprint, minus
// obstacles and bodies grown by it; the grown pieces are kept, geo_kept.cc);
// candidate points are taken on a grid, tested against those pieces, spread
// apart, and kept only where the robot carrying the body fits; paths come
// from OMPL.
#include <algorithm>
#include <cmath>

#include "geometry/grid.h"
#include "geometry/motion.h"
#include "stdlib/geo_world.h"

namespace hpn::stdlib {

namespace {
constexpr double kPlanningMargin = 0.01;  // metres of inflation while planning
constexpr size_t kPlacements = 2;
constexpr size_t kParkings = 3;
}  // namespace

Footprint GeometricWorld::robot_footprint(int carried, double margin) const {
  std::vector<Polygon2> parts;
  auto add = [&](const Polygon2& p) {
    for (const auto& c : geometry::convex_pieces(p)) parts.push_back(geometry::inflate_convex(c, margin));
  };
  add(robot_shape_);
  if (carried >= 0 && bodies_[static_cast<size_t>(carried)].present) {
    const Body& b = bodies_[static_cast<size_t>(carried)];
    add(geometry::transformed(b.shape, Pose2{0, 0, geometry::wrap_angle(b.pose.theta - home_.theta)}));
  }
  return Footprint(parts);
}

Pose2 GeometricWorld::grasp_pose(const Pose2& body_pose) const {
  return Pose2{body_pose.x, body_pose.y, home_.theta};
}

bool GeometricWorld::reachable_pose(const Pose2& pose, const Footprint& fp) const {
  return !fixed_.collides(fp, pose);
}

std::vector<Vec2> GeometricWorld::pick_points(const Region& free, const Vec2& near, double spacing,
                                              size_t count, const Footprint& carrying) const {
  return pick_points(free, [&](const Vec2& p) { return (p - near).squaredNorm(); }, spacing, count, carrying);
}

namespace {
double radius(const Polygon2& p) {
  double r = 0;
  for (const auto& v : p.pts) r = std::max(r, v.norm());
  return r;
}
}  // namespace

const std::vector<Vec2>& GeometricWorld::route_to(const Vec2& target) const {
  auto key = std::make_pair(std::llround(target.x() * 1e6), std::llround(target.y() * 1e6));
  auto it = routes_.find(key);
  if (it != routes_.end()) return it->second;
  std::vector<Vec2> line{home_.position()};
  geometry::MotionRequest req;
  req.bounds = bounds_;
  req.avoid = {{&fixed_, {}}};
  req.footprint = robot_footprint(-1, kPlanningMargin);
  req.from = home_;
  req.to = Pose2{target.x(), target.y(), home_.theta};
  req.time_limit = 0.5;
  if (!fixed_.collides(req.footprint, req.to)) {
    if (auto path = geometry::plan_motion(req)) {
      line.clear();
      for (const auto& q : path->poses) line.push_back(q.position());
    }
  }
  if (line.size() < 2) line.push_back(target);  // no route: the straight line stands in
  return routes_.emplace(key, std::move(line)).first->second;
}

int GeometricWorld::corridors_blocked(int o, const Vec2& p) const {
  double width = radius(robot_shape_) + 2 * radius(bodies_[static_cast<size_t>(o)].shape) + 0.05;
  auto near_route = [&](const std::vector<Vec2>& r) {
    for (size_t i = 0; i + 1 < r.size(); ++i) {
      if (geometry::segment_distance(p, r[i], r[i + 1]) < width) return true;
    }
    return false;
  };
  int n = 0;
  for (const auto& r : regions_) {
    if (r.name.empty()) break;  // named regions come first
    geometry::Box2 b = r.area.bounds();
    n += near_route(route_to((b.lo + b.hi) / 2)) ? 1 : 0;
    // Standing in a named region (a washer, a storage shelf, a room) takes
    // room that a goal is likely to want.
    double grow = radius(bodies_[static_cast<size_t>(o)].shape);
    bool inside = p.x() > b.lo.x() - grow && p.x() < b.hi.x() + grow && p.y() > b.lo.y() - grow &&
                  p.y() < b.hi.y() + grow;
    n += inside ? 1 : 0;
  }
  for (size_t q = 0; q < bodies_.size(); ++q) {
    if (static_cast<int>(q) == o || !bodies_[q].present || bodies_[q].held) continue;
    n += near_route(route_to(bodies_[q].pose.position())) ? 1 : 0;
  }
  return n;
}

std::vector<Vec2> GeometricWorld::pick_points(const Region& free, const std::function<double(const Vec2&)>& cost,
                                              double spacing, size_t count, const Footprint& carrying) const {
  return pick_points(free, {}, cost, spacing, count, carrying);
}

std::vector<Vec2> GeometricWorld::pick_points(const Region& free, const std::vector<const Region*>& exclude,
                                              const std::function<double(const Vec2&)>& cost, double spacing,
                                              size_t count, const Footprint& carrying) const {
  std::vector<Vec2> out;
  if (free.empty() || count == 0) return out;
  geometry::Box2 b = free.bounds();
  // At most about 40,000 grid points, whatever the region's size.
  double cells = (b.hi.x() - b.lo.x()) * (b.hi.y() - b.lo.y()) / (spacing * spacing);
  if (cells > 40000) spacing *= std::sqrt(cells / 40000);
  // Grid points are tested against the polygons in doubles, a row at a time
  // (CGAL's exact point location per point was most of a suggester's time,
  // and so was computing `free` minus the excluded regions: points are
  // tested against those instead). Points at least kSlack inside come
  // first: a body put there stays in its region and clear of its
  // neighbours when it slips a little (--slip).
  constexpr double kSlack = 0.06;
  std::vector<geometry::RingsView> views, excluded;
  for (const auto& part : free.components()) views.push_back({&part.outer, &part.holes});
  for (const Region* e : exclude) {
    for (const auto& part : e->components()) excluded.push_back({&part.outer, &part.holes});
  }
  double x0 = std::ceil(b.lo.x() / spacing) * spacing, y0 = std::ceil(b.lo.y() / spacing) * spacing;
  std::vector<Vec2> cands;
  std::vector<bool> snug;  // closer than kSlack to the free region's edge
  for (const auto& hit : geometry::grid_inside(views, excluded, x0, y0, b.hi.x(), b.hi.y(), spacing, kSlack, 40000)) {
    cands.push_back(hit.p);
    snug.push_back(hit.snug);
  }
  if (cands.empty()) {
    // A free region thinner than the grid: its centroid-most vertex will do.
    Region rest = free;
    for (const Region* e : exclude) rest = rest.subtract(*e);
    for (const auto& c : rest.components()) cands.push_back(geometry::centroid(c.outer));
    cands.erase(std::remove_if(cands.begin(), cands.end(), [&](const Vec2& p) { return !rest.contains_point(p); }),
                cands.end());
    snug.assign(cands.size(), true);
  }
  std::vector<std::pair<double, size_t>> order;
  for (size_t i = 0; i < cands.size(); ++i) order.emplace_back(cost(cands[i]), i);
  std::stable_sort(order.begin(), order.end(), [&](const auto& x, const auto& y) {
    if (snug[x.second] != snug[y.second]) return !snug[x.second];
    if (x.first != y.first) return x.first < y.first;
    const Vec2& p = cands[x.second];
    const Vec2& q = cands[y.second];
    return p.y() < q.y() || (p.y() == q.y() && p.x() < q.x());
  });
  double separation = std::max(spacing * 3, 0.3);
  for (const auto& [c, i] : order) {
    const Vec2& p = cands[i];
    bool apart = true;
    for (const Vec2& q : out) apart = apart && (p - q).norm() >= separation;
    if (!apart) continue;
    if (!reachable_pose(grasp_pose(Pose2{p.x(), p.y(), 0}), carrying)) continue;
    out.push_back(p);
    if (out.size() >= count) break;
  }
  return out;
}

namespace {
double grid_spacing(const geometry::Box2& b) {
  double s = std::min(b.hi.x() - b.lo.x(), b.hi.y() - b.lo.y()) / 10;
  return std::clamp(s, 0.02, 0.1);
}
}  // namespace

std::vector<uint32_t> GeometricWorld::suggest_placements(int o, uint32_t region) {
  if (regions_[region].owner == o) return {region};  // a footprint of o: that placement alone
  const Body& body = bodies_[static_cast<size_t>(o)];
  Polygon2 shape = oriented_shape(o);
  Region inside = regions_[region].area.intersect(workspace_);
  Region fixed_free = geometry::placements(inside, obstacle_region_, shape);
  // Clear placements leave room for the robot too: it stands over the body
  // to put it down, and to pick it up again.
  std::vector<const Region*> clear_of = others_clearance(o);
  geometry::Box2 b = inside.bounds();
  double spacing = grid_spacing(b);
  Footprint carrying = robot_footprint(o);
  // Deepest first (farthest from home): a region filled from the back keeps
  // the way to its free places clear of the bodies already in it.
  Vec2 home = home_.position();
  auto deep = [&](const Vec2& p) { return -(p - home).norm(); };
  std::vector<Vec2> pts = pick_points(fixed_free, clear_of, deep, spacing, kPlacements, carrying);
  if (pts.size() < kPlacements) {
    for (const Vec2& p : pick_points(fixed_free, deep, spacing, kPlacements, carrying)) {
      bool dup = false;
      for (const Vec2& q : pts) dup = dup || (p - q).norm() < 1e-9;
      if (!dup && pts.size() < kPlacements + 1) pts.push_back(p);
    }
  }
  std::vector<uint32_t> out;
  for (const Vec2& p : pts) out.push_back(footprint_handle(o, Pose2{p.x(), p.y(), body.pose.theta}));
  return out;
}

std::vector<uint32_t> GeometricWorld::suggest_parking(int o, const std::vector<uint32_t>& avoid,
                                                      const std::vector<uint32_t>* within) {
  const Body& body = bodies_[static_cast<size_t>(o)];
  // The placements inside the space, minus the obstacles, the avoided
  // regions and the other bodies each grown by the body's mirrored shape
  // (Minkowski sums distribute over unions, so each piece's sum is kept and
  // reused across calls), the bodies' grown also by the robot standing over o.
  Region free = free_within(o, within);
  std::vector<const Region*> blocked = others_clearance(o);
  blocked.insert(blocked.begin(), &grown_by(o, kObstaclesKey));
  for (uint32_t a : avoid) blocked.push_back(&grown_by(o, a));
  double spacing = grid_spacing(workspace_.bounds());
  // Out of the likely future routes first, then near where the body is.
  Vec2 here = body.pose.position();
  auto cost = [&](const Vec2& p) { return 1000.0 * corridors_blocked(o, p) + (p - here).norm(); };
  std::vector<Vec2> pts = pick_points(free, blocked, cost, spacing, kParkings, robot_footprint(o));
  std::vector<uint32_t> out;
  for (const Vec2& p : pts) out.push_back(footprint_handle(o, Pose2{p.x(), p.y(), body.pose.theta}));
  return out;
}

std::vector<uint32_t> GeometricWorld::suggest_paths(int o, uint32_t to) {
  uint32_t target_region = to;
  if (regions_[to].owner != o) {
    std::vector<uint32_t> c = suggest_placements(o, to);
    if (c.empty()) return {};
    target_region = c.front();
  }
  // Paths avoid the fixed obstacles alone, which never move: one path per
  // body and target serves every state, so the path a step was planned with
  // at one level is the path it is refined with at the next.
  auto known = path_index_.find({o, target_region});
  if (known != path_index_.end()) return {known->second};
  geometry::MotionRequest req;
  req.bounds = bounds_;
  req.footprint = robot_footprint(o, kPlanningMargin);
  req.from = home_;
  req.to = grasp_pose(regions_[target_region].pose);
  // Around the bodies that are down if that can be done (a path that stands
  // clear of them needs nothing moved), else through them.
  // A search that cannot succeed spends its whole budget: it is skipped when
  // even the robot's inscribed disc cannot get there.
  req.avoid = {{&fixed_, {}}, {&movable_, {o}}};
  req.time_limit = 0.2;
  std::optional<Path2> path;
  if (disc_may_pass(req.from.position(), req.to.position(), true, o)) path = geometry::plan_motion(req);
  if (!path) {
    req.avoid.pop_back();  // the fixed obstacles alone
    req.time_limit = 2.0;
    if (disc_may_pass(req.from.position(), req.to.position(), false, o)) path = geometry::plan_motion(req);
  }
  if (!path) return {};
  PathRec rec;
  rec.path = std::move(*path);
  rec.object = o;
  paths_.push_back(std::move(rec));
  uint32_t handle = static_cast<uint32_t>(paths_.size() - 1);
  path_index_.emplace(std::make_pair(o, target_region), handle);
  return {handle};
}

}  // namespace hpn::stdlib
