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
// Metres a region is grown by to keep a fit that is exact in some direction:
// less than in_region's 1e-6, so whatever fits the grown region passes it.
constexpr double kFitTolerance = 0.9e-6;
constexpr size_t kPlacements = 2;
constexpr size_t kParkings = 3;
constexpr int kAroundRounds = 4;  // suggest_paths' tries around later bodies
}  // namespace

Footprint GeometricWorld::robot_footprint(int carried, double margin) const {
  if (carried >= 0 && bodies_[static_cast<size_t>(carried)].present) {
    const Body& b = bodies_[static_cast<size_t>(carried)];
    return carrying_footprint(&b.shape, b.grip, margin);
  }
  return carrying_footprint(nullptr, Pose2{}, margin);
}

Footprint GeometricWorld::carrying_footprint(const Polygon2* shape, const Pose2& grip, double margin) const {
  std::vector<Polygon2> parts;
  auto add = [&](const Polygon2& p) {
    for (const auto& c : geometry::convex_pieces(p)) parts.push_back(geometry::inflate_convex(c, margin));
  };
  add(robot_shape_);
  if (shape) add(geometry::transformed(*shape, geometry::relative(grip, Pose2{})));
  return Footprint(parts);
}

Pose2 GeometricWorld::grasp_pose(int o, const Pose2& body_pose) const {
  if (o < 0) return Pose2{body_pose.x, body_pose.y, home_.theta};
  Pose2 at = geometry::compose(body_pose, bodies_[static_cast<size_t>(o)].grip);
  at.theta = geometry::wrap_angle(at.theta);
  return at;
}

bool GeometricWorld::reachable_pose(const Pose2& pose, const Footprint& fp) const {
  return !fixed_.collides(fp, pose);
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
  if (corridors_version_ != version_ || corridors_paths_ != paths_.size()) {
    corridors_.clear();
    corridor_lines_.clear();
    corridors_version_ = version_;
    corridors_paths_ = paths_.size();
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
  double grow = radius(bodies_[static_cast<size_t>(o)].shape);
  for (const auto& r : regions_) {
    if (r.name.empty()) break;  // named regions come first
    geometry::Box2 b = r.area.bounds();
    bool inside = p.x() > b.lo.x() - grow && p.x() < b.hi.x() + grow && p.y() > b.lo.y() - grow &&
                  p.y() < b.hi.y() + grow;
    n += inside ? 1 : 0;
  }
  corridors_.emplace(key, n);
  return n;
}

std::vector<GeometricWorld::Corridor> GeometricWorld::corridor_lines(int o) const {
  std::vector<Corridor> out;
  double parked = radius(bodies_[static_cast<size_t>(o)].shape);
  double width = radius(robot_shape_) + 2 * parked + 0.05;
  auto add = [&](std::vector<Vec2> line, double w) {
    Corridor c{std::move(line), w, {}};
    c.box.lo = c.box.hi = c.line.front();
    for (const Vec2& v : c.line) c.box.extend(v);
    c.box.lo -= Vec2(w, w);
    c.box.hi += Vec2(w, w);
    out.push_back(std::move(c));
  };
  for (const auto& r : regions_) {
    if (r.name.empty()) break;  // named regions come first
    geometry::Box2 b = r.area.bounds();
    add(route_to((b.lo + b.hi) / 2), width);
  }
  // The way to another body is the path planned for it where there is one
  // (taken back carrying it: as wide as the robot or as the reach of the
  // body at its grip, whichever is wider), else the route to it.
  for (size_t q = 0; q < bodies_.size(); ++q) {
    if (static_cast<int>(q) == o || !bodies_[q].present || bodies_[q].held) continue;
    const Path2* planned = known_path_to(q);
    if (planned == nullptr) {
      add(route_to(bodies_[q].pose.position()), width);
      continue;
    }
    std::vector<Vec2> along;
    for (const Pose2& at : planned->poses) along.push_back(at.position());
    double reach =
        std::max(radius(robot_shape_), bodies_[q].grip.position().norm() + radius(bodies_[q].shape));
    add(std::move(along), reach + parked + 0.05);
  }
  return out;
}

const Path2* GeometricWorld::known_path_to(size_t q) const {
  const Pose2& at = bodies_[q].pose;
  auto fp = footprint_index_.find(std::make_tuple(static_cast<int>(q), at.x, at.y, at.theta));
  if (fp == footprint_index_.end()) return nullptr;
  auto known = path_index_.find({static_cast<int>(q), fp->second});
  return known == path_index_.end() ? nullptr : &paths_[known->second].path;
}

void GeometricWorld::plan_leaving_paths(int o, const std::vector<uint32_t>& avoid) {
  std::string reason = empty_reason_;
  for (size_t q = 0; q < bodies_.size(); ++q) {
    if (static_cast<int>(q) == o || !bodies_[q].present || bodies_[q].held) continue;
    bool leaving = false;
    for (uint32_t a : avoid) leaving = leaving || (regions_[a].owner < 0 && overlaps(static_cast<int>(q), a));
    if (leaving) suggest_paths(static_cast<int>(q), footprint_handle(static_cast<int>(q), bodies_[q].pose));
  }
  empty_reason_ = reason;
}

namespace {
double grid_spacing(const geometry::Box2& b) {
  double s = std::min(b.hi.x() - b.lo.x(), b.hi.y() - b.lo.y()) / 10;
  return std::clamp(s, 0.02, 0.1);
}
}  // namespace

std::string GeometricWorld::region_label(uint32_t region) {
  return regions_[region].name.empty() ? task_.print(region_value(region)) : regions_[region].name;
}

std::vector<uint32_t> GeometricWorld::suggest_sources(int o, bool flat) {
  std::vector<uint32_t> out;
  const Body& body = bodies_[static_cast<size_t>(o)];
  if (!body.held) out.push_back(footprint_handle(o, body.pose));
  if (!body.held && belief_ && beliefs_[static_cast<size_t>(o)].uncertain()) {
    // A body whose place is not known may be picked wherever it may be:
    // after the most likely place, the others, likeliest first (for when
    // the most likely cannot be reached).
    const BodyBelief& bb = beliefs_[static_cast<size_t>(o)];
    std::vector<size_t> order(bb.modes.size());
    for (size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::stable_sort(order.begin(), order.end(),
                     [&](size_t a, size_t b) { return bb.modes[a].w > bb.modes[b].w + 1e-9; });
    for (size_t i : order) {
      uint32_t h = footprint_handle(o, Pose2{bb.modes[i].mean.x(), bb.modes[i].mean.y(), body.pose.theta});
      if (std::find(out.begin(), out.end(), h) == out.end()) out.push_back(h);
    }
  }
  if (!flat) return out;
  // A flat plan picks a body from where one of its own earlier steps put it,
  // which the state at planning time does not show: every placement the
  // placing suggester offers it in a named region.
  for (uint32_t r = 0; r < task_.region_values.size(); ++r) {
    for (uint32_t h : suggest_placements(o, r)) {
      if (std::find(out.begin(), out.end(), h) == out.end()) out.push_back(h);
    }
  }
  empty_reason_.clear();
  return out;
}

std::vector<uint32_t> GeometricWorld::suggest_placements(int o, uint32_t region) {
  return suggest_placements_avoiding(o, region, {});
}

std::vector<uint32_t> GeometricWorld::suggest_placements_avoiding(int o, uint32_t region,
                                                                  const std::vector<uint32_t>& avoid) {
  empty_reason_.clear();
  if (regions_[region].owner == o) return {region};  // a footprint of o: that placement alone
  const Body& body = bodies_[static_cast<size_t>(o)];
  Region inside = regions_[region].area.intersect(workspace_);
  if (inside.empty()) {
    empty_reason_ = region_label(region) + " lies outside the workspace";
    return {};
  }
  double spacing = grid_spacing(inside.bounds());
  // Deepest first (farthest from home): a region filled from the back keeps
  // the way to its free places clear of the bodies already in it.
  Vec2 home = home_.position();
  auto deep = [&](const Vec2& p) { return -(p - home).norm(); };
  std::vector<uint32_t> out;
  auto handles = [&](const std::vector<Pose2>& poses) {
    for (const Pose2& q : poses) out.push_back(footprint_handle(o, q));
    return out;
  };
  // As the body stands, the region as it is.
  Found now = placements_at(o, body.pose.theta, inside, avoid, false, kPlacements, deep, spacing);
  if (!now.poses.empty()) return handles(now.poses);
  // Else a fit that is exact in some direction (its centres a point or a
  // segment, which a regularised region drops): the region grown by less
  // than in_region's tolerance keeps it as a thin polygon. And turned: every
  // orientation tried, the clear placements first over all of them.
  Region tolerant = regions_[region].area.minkowski(tiny_square(kFitTolerance)).intersect(workspace_);
  std::vector<double> turns = orientations(o, inside);
  std::vector<Pose2> clear, other;
  int stage = now.stage;
  for (double theta : turns) {
    Found f = placements_at(o, theta, tolerant, avoid, false, kPlacements, deep, spacing);
    stage = std::max(stage, f.stage);
    for (size_t i = 0; i < f.poses.size(); ++i) {
      // The exact containment test the goal will ask, so nothing returned fails it.
      Region fp = Region::from_polygon(geometry::transformed(body.shape, f.poses[i]));
      if (!grown(regions_[region]).contains(fp)) continue;
      (i < f.clear ? clear : other).push_back(f.poses[i]);
    }
    if (clear.size() >= kPlacements) break;
  }
  if (clear.size() > kPlacements) clear.resize(kPlacements);
  for (const Pose2& q : other) {
    if (clear.size() >= kPlacements + 1) break;
    clear.push_back(q);
  }
  if (clear.empty()) {
    empty_reason_ = !avoid.empty() && stage >= 2
                        ? "no placement inside " + region_label(region) +
                              " stays clear of the regions to avoid (" + std::to_string(turns.size()) +
                              " orientations tried)"
                        : no_fit_reason(o, region_label(region), stage, turns.size());
  }
  return handles(clear);
}

std::vector<uint32_t> GeometricWorld::suggest_parking(int o, const std::vector<uint32_t>& avoid,
                                                      const std::vector<uint32_t>* within) {
  empty_reason_.clear();
  const Body& body = bodies_[static_cast<size_t>(o)];
  // The placements inside the space, minus the obstacles, the avoided
  // regions and the other bodies each grown by the body's mirrored shape
  // (Minkowski sums distribute over unions, so each piece's sum is kept and
  // reused across calls), the bodies' grown also by the robot at o's grip.
  double spacing = grid_spacing(workspace_.bounds());
  // Out of the likely future routes first, then near where the body is.
  Vec2 here = body.pose.position();
  plan_leaving_paths(o, avoid);
  auto cost = [&](const Vec2& p) { return 1000.0 * corridors_blocked(o, p) + (p - here).norm(); };
  auto park = [&](double theta) {
    Region free = free_within(o, theta, within);
    Excluded blocked{others_clearance(o, theta), o, theta, avoid};
    blocked.regions.insert(blocked.regions.begin(), &grown_by(o, theta, kObstaclesKey));
    Pose2 robot_at = grasp_pose(o, Pose2{0, 0, theta});
    return pick_points(free, blocked, cost, spacing, kParkings, robot_footprint(o, kReachMargin), robot_at);
  };
  std::vector<Vec2> pts = park(body.pose.theta);
  double theta = body.pose.theta;
  std::vector<double> turns{theta};
  if (pts.empty()) {
    // Turned, in the orientations of the space's edges.
    Region space = workspace_;
    if (within) {
      space = Region();
      for (uint32_t w : *within) space = space.unite(regions_[w].area);
    }
    turns = orientations(o, space);
    for (size_t i = 1; i < turns.size() && pts.empty(); ++i) {
      theta = turns[i];
      pts = park(theta);
    }
  }
  std::vector<uint32_t> out;
  out.reserve(out.size() + pts.size());
  for (const Vec2& p : pts) out.push_back(footprint_handle(o, Pose2{p.x(), p.y(), theta}));
  if (out.empty()) {
    std::string name = m_.name(m_.problem.objects[static_cast<size_t>(o)].name);
    std::string where = within ? "inside the regions given" : "in the workspace";
    empty_reason_ =
        "no place " + where + " where " + name + " stands clear of the fixed obstacles, the other bodies" +
        (avoid.empty() ? "" : " and the regions to avoid") + " with room for the robot (" +
        std::to_string(turns.size()) + (turns.size() == 1 ? " orientation" : " orientations") + " tried)";
  }
  return out;
}

std::vector<uint32_t> GeometricWorld::suggest_paths(int o, uint32_t to) {
  uint32_t target_region = to;
  // A look for o (a region suggest_looks made) stands back from where it
  // looks, so that what may be there does not stand in its way.
  const bool look = regions_[to].owner != o && regions_[to].looks_for == o;
  if (!look && regions_[to].owner != o) {
    std::vector<uint32_t> c = suggest_placements(o, to);
    if (c.empty()) return {};  // with suggest_placements' reason
    target_region = c.front();
  }
  empty_reason_.clear();
  // Paths avoid the fixed obstacles alone, which never move: one path per
  // body and target serves every state, so the path a step was planned with
  // at one level is the path it is refined with at the next.
  auto known = path_index_.find({o, target_region});
  if (known != path_index_.end()) return {known->second};
  // A path that could not be planned in this state is not sought again in
  // it: parking calls plan the paths of the bodies leaving with theirs
  // (plan_leaving_paths), outside the Task's memo of built-in calls.
  if (failed_paths_version_ != version_) {
    failed_paths_.clear();
    failed_paths_version_ = version_;
  }
  if (auto failed = failed_paths_.find({o, target_region}); failed != failed_paths_.end()) {
    empty_reason_ = failed->second;
    return {};
  }
  geometry::MotionRequest req;
  req.bounds = bounds_;
  req.footprint = robot_footprint(o, kPlanningMargin);
  req.from = home_;
  req.to = look ? view_pose(o, regions_[to].pose) : grasp_pose(o, regions_[target_region].pose);
  // Around the bodies that are down if that can be done (a path that stands
  // clear of them needs nothing moved), else through them; and when that
  // path crosses bodies after o in the order of moving them (Body::rank),
  // around those where it can be done. The last try keeps clutter solvable:
  // when every path crosses only bodies before its own, no two bodies each
  // stand in the other's way, so some order of moving them exists.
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
    if (path) around_later_bodies(o, req, &*path);
  }
  if (!path) {
    std::string name = m_.name(m_.problem.objects[static_cast<size_t>(o)].name);
    Footprint carrying = robot_footprint(o, kPlanningMargin);
    auto what_at = [&](const Pose2& q) {
      return fixed_.first_collision(carrying, q) == kBoundaryOwner ? "leaves the workspace"
                                                                   : "meets a fixed obstacle";
    };
    if (fixed_.collides(carrying, req.from)) {
      empty_reason_ = std::string("the robot carrying ") + name + " " + what_at(req.from) +
                      " at home (paths keep 1 cm clear)";
    } else if (fixed_.collides(carrying, req.to)) {
      empty_reason_ = "the robot carrying " + name + " " + what_at(req.to) +
                      " (paths keep 1 cm clear) where it would stand to reach " + region_label(target_region);
    } else if (!disc_may_pass(req.from.position(), req.to.position(), false, o)) {
      empty_reason_ = "no way from home to " + region_label(target_region) + " past the fixed obstacles";
    } else {
      empty_reason_ = "the motion planner found no path from home to " + region_label(target_region) +
                      " for the robot carrying " + name;
    }
    failed_paths_.emplace(std::make_pair(o, target_region), empty_reason_);
    return {};
  }
  PathRec rec;
  rec.path = std::move(*path);
  rec.object = o;
  paths_.push_back(std::move(rec));
  uint32_t handle = static_cast<uint32_t>(paths_.size() - 1);
  path_index_.emplace(std::make_pair(o, target_region), handle);
  return {handle};
}

void GeometricWorld::around_later_bodies(int o, geometry::MotionRequest req, Path2* path) const {
  // Bodies ranked before o, and those the robot touches where it stands
  // at the end (in the way whatever the path), may be crossed.
  std::vector<int> crossable{o};
  for (size_t q = 0; q < bodies_.size(); ++q) {
    if (static_cast<int>(q) == o || !bodies_[q].present || bodies_[q].held) continue;
    if (bodies_[q].rank < bodies_[static_cast<size_t>(o)].rank) crossable.push_back(static_cast<int>(q));
  }
  for (const Pose2& end : {req.to, req.from}) {
    for (int hit : movable_.collisions(req.footprint, end, crossable)) crossable.push_back(hit);
  }
  // Later bodies the path crosses are then avoided a few at a time: those
  // this path crosses, then also those the new path crosses, and so on
  // (fewer obstacles than all the later bodies at once, so a way around
  // is found more often; each try has a quarter of the first one's budget).
  Footprint carried = robot_footprint(o);
  auto crossed_later = [&](const Path2& p) {
    std::vector<int> out, skip = crossable;
    for (const Pose2& q : geometry::densify(p, 0.02, 0.05).poses) {
      for (int hit : movable_.collisions(carried, q, skip)) {
        out.push_back(hit);
        skip.push_back(hit);
      }
    }
    return out;
  };
  std::vector<int> avoided;
  for (int round = 0; round < kAroundRounds; ++round) {
    std::vector<int> more = crossed_later(*path);
    if (more.empty()) break;
    avoided.insert(avoided.end(), more.begin(), more.end());
    std::vector<int> others;  // every body but the avoided
    for (size_t q = 0; q < bodies_.size(); ++q) {
      if (std::find(avoided.begin(), avoided.end(), static_cast<int>(q)) == avoided.end()) {
        others.push_back(static_cast<int>(q));
      }
    }
    req.avoid = {{&fixed_, {}}, {&movable_, others}};
    req.time_limit = 0.05;
    auto around = geometry::plan_motion(req);
    if (!around) break;
    *path = std::move(*around);
  }
}

}  // namespace hpn::stdlib
