// The geometric world: building it from the IR's world block (with checks of
// the start state), the arenas of regions and paths, the tests and functions.
#include "stdlib/geo_world.h"

#include <algorithm>
#include <cmath>

#include "geometry/motion.h"
#include "ir/stdlib_signatures.h"

namespace hpn::stdlib {

using planner::Value;
using planner::VKind;

namespace {
Polygon2 to_polygon(const ir::Polygon& p) {
  Polygon2 out;
  for (const auto& v : p.pts) out.pts.emplace_back(v.x, v.y);
  return geometry::normalised(out);
}
Pose2 to_pose(const ir::Pose& p) { return Pose2{p.x, p.y, p.theta}; }
}  // namespace

std::unique_ptr<GeometricWorld> GeometricWorld::create(const ir::Module& m, planner::Task& task,
                                                       const WorldOptions& options,
                                                       std::vector<WorldIssue>* issues) {
  std::unique_ptr<GeometricWorld> w(new GeometricWorld(m, task));
  if (!w->build(options, issues)) return nullptr;
  return w;
}

bool GeometricWorld::build(const WorldOptions& options, std::vector<WorldIssue>* issues) {
  const ir::WorldSpec& ws = m_.problem.world;
  size_t before = issues->size();
  geometry::seed_motion_planning(static_cast<uint32_t>(options.seed + 1));
  slip_ = options.slip;
  if (!ws.has_robot) {
    issues->push_back({ws.loc, "the world has no robot: add 'robot box(W, H) at (X, Y)'"});
    return false;
  }
  robot_shape_ = to_polygon(ws.robot_shape);
  home_ = to_pose(ws.has_home ? ws.home : ws.robot_pose);
  // Obstacles, and the workspace (by default the bounds of everything, 1 m wider).
  std::vector<Polygon2> obstacles;
  for (const auto& o : ws.obstacles) obstacles.push_back(to_polygon(o));
  obstacle_region_ = Region::from_polygons(obstacles);
  Polygon2 space;
  if (ws.has_workspace) {
    space = to_polygon(ws.workspace);
  } else {
    geometry::Box2 b{home_.position(), home_.position()};
    for (const auto& o : obstacles)
      for (const auto& v : o.pts) b.extend(v);
    for (const auto& r : ws.regions)
      for (const auto& v : r.area.pts) b.extend(Vec2(v.x, v.y));
    for (const auto& bd : ws.bodies) b.extend(Vec2(bd.pose.x, bd.pose.y));
    space = geometry::rectangle(geometry::Box2{b.lo - Vec2(1, 1), b.hi + Vec2(1, 1)});
  }
  workspace_ = Region::from_polygon(space);
  bounds_ = geometry::bounds(space);
  for (size_t i = 0; i < obstacles.size(); ++i) fixed_.add(kObstacleOwner, obstacles[i]);
  geometry::Box2 frame{bounds_.lo - Vec2(2, 2), bounds_.hi + Vec2(2, 2)};
  for (const auto& t : Region::from_polygon(geometry::rectangle(frame)).subtract(workspace_).triangles()) {
    fixed_.add(kBoundaryOwner, t);
  }
  // Named regions are the first entries of the region arena.
  for (size_t i = 0; i < ws.regions.size(); ++i) {
    RegionRec r;
    r.area = Region::from_polygon(to_polygon(ws.regions[i].area));
    r.name = m_.name(ws.regions[i].name);
    regions_.push_back(std::move(r));
  }
  // Bodies.
  bodies_.assign(m_.problem.objects.size(), Body{});
  for (const auto& b : ws.bodies) {
    Body& body = bodies_[b.object.index()];
    body.present = true;
    body.shape = to_polygon(b.shape);
    body.pose = to_pose(b.pose);
  }
  if (!build_belief(options, issues)) return false;
  auto name_of = [&](size_t o) { return m_.name(m_.problem.objects[o].name); };
  for (const auto& b : ws.bodies) {
    size_t o = b.object.index();
    Region fp = footprint_region(static_cast<int>(o));
    if (!workspace_.contains(fp)) {
      issues->push_back({b.loc, "body '" + name_of(o) + "' is not inside the workspace"});
    } else if (fp.overlaps(obstacle_region_)) {
      issues->push_back({b.loc, "body '" + name_of(o) + "' overlaps an obstacle at the start"});
    }
    for (const auto& other : ws.bodies) {
      size_t p = other.object.index();
      // Uncertain bodies may share likely places; their true poses never meet.
      if (p < o && !b.uncertain() && !other.uncertain() &&
          fp.overlaps(footprint_region(static_cast<int>(p)))) {
        issues->push_back(
            {b.loc, "bodies '" + name_of(p) + "' and '" + name_of(o) + "' overlap at the start"});
      }
    }
    movable_.add(static_cast<int>(o), body_shape_at(o));
  }
  choose_grips();
  rank_bodies();
  Footprint robot({robot_shape_});
  int hit = fixed_.first_collision(robot, home_);
  if (hit == kBoundaryOwner) {
    issues->push_back({ws.loc, "the robot's home pose is not inside the workspace"});
  } else if (hit >= 0) {
    issues->push_back({ws.loc, "the robot collides with an obstacle at its home pose"});
  }
  int body_hit = movable_.first_collision(robot, home_);
  if (body_hit >= 0) {
    issues->push_back(
        {ws.loc, "the robot starts in collision with body '" + name_of(static_cast<size_t>(body_hit)) + "'"});
  }
  initial_ = bodies_;
  Value hv = Value::of(VKind::kPose);
  hv.s = "home";
  home_value_ = task_.values.intern(hv);
  return issues->size() == before;
}

Polygon2 GeometricWorld::body_shape_at(size_t o) const {
  return geometry::transformed(bodies_[o].shape, bodies_[o].pose);
}

Polygon2 GeometricWorld::oriented_shape(int o) const {
  return oriented_shape(o, bodies_[static_cast<size_t>(o)].pose.theta);
}

Polygon2 GeometricWorld::oriented_shape(int o, double theta) const {
  return geometry::transformed(bodies_[static_cast<size_t>(o)].shape, Pose2{0, 0, theta});
}

Region GeometricWorld::footprint_region(int o) const {
  const Body& b = bodies_[static_cast<size_t>(o)];
  if (!b.present || b.held) return Region();
  return Region::from_polygon(geometry::transformed(b.shape, b.pose));
}

ValueId GeometricWorld::home() { return home_value_; }

uint64_t GeometricWorld::fingerprint() const {
  uint64_t h = 1469598103934665603ull;
  auto mix = [&](int64_t v) { h = (h ^ static_cast<uint64_t>(v)) * 1099511628211ull; };
  for (const Body& b : bodies_) {
    if (!b.present) continue;
    mix(b.held);
    mix(std::llround(b.pose.x * 1e6));
    mix(std::llround(b.pose.y * 1e6));
    mix(std::llround(geometry::wrap_angle(b.pose.theta) * 1e6));
  }
  mix(held_);
  for (const BodyBelief& bb : beliefs_) {
    for (const auto& m : bb.modes) {
      mix(std::llround(m.mean.x() * 1e6));
      mix(std::llround(m.mean.y() * 1e6));
      mix(std::llround(m.sigma * 1e6));
      mix(std::llround(m.w * 1e6));
    }
  }
  return h;
}

// ---- arenas ----

uint32_t GeometricWorld::region_handle(Region r) {
  RegionRec rec;
  rec.area = std::move(r);
  regions_.push_back(std::move(rec));
  return static_cast<uint32_t>(regions_.size() - 1);
}

uint32_t GeometricWorld::footprint_handle(int o, const Pose2& pose) {
  auto key = std::make_tuple(o, pose.x, pose.y, pose.theta);
  auto it = footprint_index_.find(key);
  if (it != footprint_index_.end()) return it->second;
  RegionRec rec;
  rec.area = Region::from_polygon(geometry::transformed(bodies_[static_cast<size_t>(o)].shape, pose));
  rec.owner = o;
  rec.pose = pose;
  regions_.push_back(std::move(rec));
  uint32_t h = static_cast<uint32_t>(regions_.size() - 1);
  footprint_index_.emplace(key, h);
  return h;
}

ValueId GeometricWorld::region_value(uint32_t handle) {
  if (handle < task_.region_values.size()) return task_.region_values[handle];
  return task_.values.made(VKind::kRegion, handle);
}

ValueId GeometricWorld::path_value(uint32_t handle) { return task_.values.made(VKind::kPath, handle); }

int GeometricWorld::object_of(ValueId v) const {
  const Value& x = task_.values.get(v);
  if (x.kind != VKind::kEntity) return -1;
  return static_cast<int>(x.i);
}

uint32_t GeometricWorld::region_of(ValueId v) const {
  const Value& x = task_.values.get(v);
  if (x.kind != VKind::kRegion) return UINT32_MAX;
  return x.handle < regions_.size() ? x.handle : UINT32_MAX;
}

const Region* GeometricWorld::region_area(ValueId v) const {
  uint32_t h = region_of(v);
  return h == UINT32_MAX ? nullptr : &regions_[h].area;
}

bool GeometricWorld::footprint_of(ValueId v, int* body, Pose2* pose) const {
  uint32_t h = region_of(v);
  if (h == UINT32_MAX || regions_[h].owner < 0) return false;
  *body = regions_[h].owner;
  *pose = regions_[h].pose;
  return true;
}

const Path2* GeometricWorld::path_of(ValueId v) const {
  const Value& x = task_.values.get(v);
  return x.kind == VKind::kPath && x.handle < paths_.size() ? &paths_[x.handle].path : nullptr;
}

bool GeometricWorld::path_clear_of_fixed(ValueId v, double step) const {
  const Value& x = task_.values.get(v);
  if (x.kind != VKind::kPath || x.handle >= paths_.size()) return false;
  const PathRec& p = paths_[x.handle];
  return geometry::path_clear(fixed_, robot_footprint(p.object), p.path, {}, step, step);
}

const Region& GeometricWorld::grown(const RegionRec& r) const {
  if (!r.grown) r.grown = std::make_unique<Region>(r.area.minkowski(tiny_square(1e-6)));
  return *r.grown;
}

// ---- tests ----

bool GeometricWorld::in_region(int o, uint32_t region) const {
  const Body& b = bodies_[static_cast<size_t>(o)];
  if (!b.present || b.held) return false;
  if (belief_ && !truth_mode_ && beliefs_[static_cast<size_t>(o)].uncertain()) {
    // Inside a footprint of o: where a grasp aimed at it would find o.
    double bar = regions_[region].owner == o ? belief_->grasp_confidence() : belief_->spec().confidence;
    return probability(o, region, true) >= bar - 1e-12;
  }
  return in_region_at(o, b.pose, region);
}

bool GeometricWorld::in_region_at(int o, const Pose2& pose, uint32_t region) const {
  const RegionRec& r = regions_[region];
  if (r.owner == o && r.pose.x == pose.x && r.pose.y == pose.y && r.pose.theta == pose.theta) return true;
  return grown(r).contains(
      Region::from_polygon(geometry::transformed(bodies_[static_cast<size_t>(o)].shape, pose)));
}

bool GeometricWorld::overlaps(int o, uint32_t region) const {
  const Body& b = bodies_[static_cast<size_t>(o)];
  if (!b.present || b.held) return false;
  if (belief_ && !truth_mode_ && beliefs_[static_cast<size_t>(o)].uncertain())
    return probability(o, region, false) > 1 - belief_->spec().confidence + 1e-12;
  return overlaps_at(o, b.pose, region);
}

bool GeometricWorld::overlaps_at(int o, const Pose2& pose, uint32_t region) const {
  const Polygon2 shape = geometry::transformed(bodies_[static_cast<size_t>(o)].shape, pose);
  // In doubles first, piece by piece against the region's triangles: a
  // separation or a penetration beyond 1e-9 m decides; only contacts within
  // it ask CGAL (the exact answer, where touching is not overlapping).
  const RegionRec& r = regions_[region];
  if (!r.triangles) {
    r.triangles = std::make_unique<std::vector<std::pair<Polygon2, geometry::Box2>>>();
    for (const auto& t : r.area.triangles())
      r.triangles->emplace_back(geometry::normalised(t), geometry::bounds(t));
  }
  constexpr double kSure = 1e-9;
  bool unsure = false;
  for (const auto& piece : geometry::convex_pieces(shape)) {
    geometry::Box2 pb = geometry::bounds(piece);
    for (const auto& [t, tb] : *r.triangles) {
      if (tb.lo.x() > pb.hi.x() + kSure || pb.lo.x() > tb.hi.x() + kSure || tb.lo.y() > pb.hi.y() + kSure ||
          pb.lo.y() > tb.hi.y() + kSure) {
        continue;
      }
      double s = geometry::convex_separation(piece, t);
      if (s < -kSure) return true;
      if (s <= kSure) unsure = true;
    }
  }
  return unsure && Region::from_polygon(shape).overlaps(r.area);
}

bool GeometricWorld::clear_except(uint32_t region, const std::vector<int>& except) const {
  for (size_t o = 0; o < bodies_.size(); ++o) {
    if (!bodies_[o].present || bodies_[o].held) continue;
    if (std::find(except.begin(), except.end(), static_cast<int>(o)) != except.end()) continue;
    if (overlaps(static_cast<int>(o), region)) return false;
  }
  return true;
}

ValueId GeometricWorld::test(ir::BuiltinId test, const std::vector<ValueId>& args) {
  try {
    return test_unguarded(test, args);
  } catch (const std::exception&) {
    return planner::kNoValue;  // the evaluator reports that the test could not be evaluated
  }
}

planner::CallResult GeometricWorld::call(ir::BuiltinId fn, const std::vector<ValueId>& args) {
  try {
    return call_unguarded(fn, args);
  } catch (const std::exception& e) {
    return planner::CallResult{false, planner::kNothing, std::string("geometry failed: ") + e.what()};
  }
}

ValueId GeometricWorld::test_unguarded(ir::BuiltinId test, const std::vector<ValueId>& args) {
  switch (builtin_of(test)) {
    case Builtin::kInRegion:
    case Builtin::kOverlaps: {
      int o = object_of(args[0]);
      uint32_t r = region_of(args[1]);
      if (o < 0 || r == UINT32_MAX) return planner::kFalse;
      return task_.values.boolean(builtin_of(test) == Builtin::kInRegion ? in_region(o, r) : overlaps(o, r));
    }
    case Builtin::kClearExcept: {
      uint32_t r = region_of(args[0]);
      if (r == UINT32_MAX) return planner::kFalse;
      std::vector<int> except;
      for (ValueId e : task_.values.get(args[1]).elems) except.push_back(object_of(e));
      return task_.values.boolean(clear_except(r, except));
    }
    // Not tests: the type checker never lets them stand here.
    case Builtin::kLocation:
    case Builtin::kSweptVol:
    case Builtin::kDisjoint:
    case Builtin::kOverlapsRegion:
    case Builtin::kContains:
    case Builtin::kMustOverlap:
    case Builtin::kFlatPlan:
    case Builtin::kPathLength:
    case Builtin::kSuggestParking:
    case Builtin::kSuggestParkingIn:
    case Builtin::kSuggestPlacements:
    case Builtin::kSuggestPlacementsAvoiding:
    case Builtin::kSuggestSources:
    case Builtin::kSuggestPaths:
    case Builtin::kSuggestLooks:
    case Builtin::kSuggestLooksAway:
    case Builtin::kLookCost:
    case Builtin::kPick:
    case Builtin::kPlace:
    case Builtin::kWash:
    case Builtin::kVacuum:
    case Builtin::kMop:
    case Builtin::kLook:
    case Builtin::kCount: break;
  }
  return planner::kNoValue;
}

Region GeometricWorld::swept(const Path2& path, int carried) const {
  // Convex hulls of consecutive footprints: exact for translations (so a
  // straight segment is one hull, however long), close for turns (split
  // every 0.1 rad: a vertex at radius r strays at most r/800 from the hull).
  Path2 dense = geometry::densify(path, 1e9, 0.1);
  Footprint fp = robot_footprint(carried);
  std::vector<Polygon2> hulls;
  for (size_t i = 0; i + 1 < dense.poses.size() || (i == 0 && dense.poses.size() == 1); ++i) {
    auto a = fp.at(dense.poses[i]);
    auto b = fp.at(dense.poses[std::min(i + 1, dense.poses.size() - 1)]);
    for (size_t k = 0; k < a.size(); ++k) {
      std::vector<Vec2> pts = a[k].pts;
      pts.insert(pts.end(), b[k].pts.begin(), b[k].pts.end());
      hulls.push_back(geometry::convex_hull(std::move(pts)));
    }
  }
  return Region::from_polygons(hulls);
}

planner::CallResult GeometricWorld::call_unguarded(ir::BuiltinId fn, const std::vector<ValueId>& args) {
  planner::CallResult r;
  r.ok = true;
  empty_reason_.clear();  // set by a suggester that finds nothing
  auto regions_of = [&](ValueId set) {
    std::vector<uint32_t> out;
    for (ValueId e : task_.values.get(set).elems) {
      uint32_t h = region_of(e);
      if (h != UINT32_MAX) out.push_back(h);
    }
    return out;
  };
  auto seq = [&](const std::vector<uint32_t>& handles, bool paths) {
    std::vector<ValueId> vs;
    vs.reserve(handles.size());
    for (uint32_t h : handles) vs.push_back(paths ? path_value(h) : region_value(h));
    return task_.values.seq(std::move(vs));
  };
  auto need_body = [&](int o) {
    if (o < 0 || !bodies_[static_cast<size_t>(o)].present) {
      r.ok = false;
      r.error = "the object has no body";
      return false;
    }
    return true;
  };
  switch (builtin_of(fn)) {
    case Builtin::kLocation: {
      int o = object_of(args[0]);
      if (o < 0) return planner::CallResult{false, planner::kNothing, "not an object"};
      const Body& b = bodies_[static_cast<size_t>(o)];
      r.value = (!b.present || b.held) ? planner::kNothing : region_value(footprint_handle(o, b.pose));
      break;
    }
    case Builtin::kSweptVol: {
      const Value& p = task_.values.get(args[0]);
      if (p.kind != VKind::kPath || p.handle >= paths_.size())
        return planner::CallResult{false, 0, "not a path"};
      const PathRec& rec = paths_[p.handle];
      if (!rec.swept) rec.swept = std::make_unique<Region>(swept(rec.path, rec.object));
      r.value = region_value(region_handle(*rec.swept));
      break;
    }
    case Builtin::kDisjoint:
    case Builtin::kOverlapsRegion:
    case Builtin::kContains: {
      uint32_t a = region_of(args[0]), b = region_of(args[1]);
      if (a == UINT32_MAX || b == UINT32_MAX) return planner::CallResult{false, 0, "not a region"};
      Builtin which = builtin_of(fn);
      bool v = which == Builtin::kContains ? grown(regions_[a]).contains(regions_[b].area)
                                           : regions_[a].area.overlaps(regions_[b].area);
      r.value = task_.values.boolean(which == Builtin::kDisjoint ? !v : v);
      break;
    }
    case Builtin::kMustOverlap: {
      int o = object_of(args[0]);
      uint32_t l = region_of(args[1]), reg = region_of(args[2]);
      if (o < 0) return planner::CallResult{false, 0, "not an object"};
      if (l == UINT32_MAX || reg == UINT32_MAX) return planner::CallResult{false, 0, "not a region"};
      // Sound, not complete: false where o might fit inside l clear of r.
      bool v = regions_[l].owner == o ? regions_[l].area.overlaps(regions_[reg].area)
                                      : regions_[reg].area.contains(regions_[l].area);
      r.value = task_.values.boolean(v);
      break;
    }
    case Builtin::kFlatPlan: r.value = task_.values.boolean(task_.values.is_flat_start(args[0])); break;
    case Builtin::kPathLength: {
      const Value& p = task_.values.get(args[0]);
      if (p.kind != VKind::kPath || p.handle >= paths_.size())
        return planner::CallResult{false, 0, "not a path"};
      r.value = task_.values.real(geometry::path_length(paths_[p.handle].path) * 2);  // out and back
      break;
    }
    case Builtin::kSuggestPlacements:
    case Builtin::kSuggestPlacementsAvoiding: {
      int o = object_of(args[0]);
      uint32_t reg = region_of(args[1]);
      if (!need_body(o)) return r;
      if (reg == UINT32_MAX) return planner::CallResult{false, 0, "not a region"};
      if (builtin_of(fn) == Builtin::kSuggestPlacements) {
        r.value = seq(suggest_placements(o, reg), false);
      } else {
        std::vector<uint32_t> avoid = regions_of(args[2]);
        if (avoid.empty()) empty_reason_ = "nothing to avoid";
        r.value =
            seq(avoid.empty() ? std::vector<uint32_t>{} : suggest_placements_avoiding(o, reg, avoid), false);
      }
      break;
    }
    case Builtin::kSuggestParking: {
      int o = object_of(args[0]);
      if (!need_body(o)) return r;
      r.value = seq(suggest_parking(o, regions_of(args[1])), false);
      break;
    }
    case Builtin::kSuggestParkingIn: {
      int o = object_of(args[0]);
      if (!need_body(o)) return r;
      std::vector<uint32_t> within = regions_of(args[1]);
      if (within.empty()) empty_reason_ = "no region to park in";
      r.value = seq(
          within.empty() ? std::vector<uint32_t>{} : suggest_parking(o, regions_of(args[2]), &within), false);
      break;
    }
    case Builtin::kSuggestSources: {
      int o = object_of(args[0]);
      if (!need_body(o)) return r;
      r.value = seq(suggest_sources(o, task_.values.is_flat_start(args[1])), false);
      break;
    }
    case Builtin::kSuggestPaths: {
      int o = object_of(args[0]);
      uint32_t to = region_of(args[1]);
      if (!need_body(o)) return r;
      if (to == UINT32_MAX) return planner::CallResult{false, 0, "not a region"};
      r.value = seq(suggest_paths(o, to), true);
      break;
    }
    case Builtin::kSuggestLooks:
    case Builtin::kSuggestLooksAway: {
      int o = object_of(args[0]);
      uint32_t reg = region_of(args[1]);
      if (!need_body(o)) return r;
      if (reg == UINT32_MAX) return planner::CallResult{false, 0, "not a region"};
      r.value =
          seq(builtin_of(fn) == Builtin::kSuggestLooks ? suggest_looks(o, reg) : suggest_looks_away(o, reg),
              false);
      r.not_applicable = !belief_ || !beliefs_[static_cast<size_t>(o)].uncertain();
      break;
    }
    case Builtin::kLookCost: {
      uint32_t reg = region_of(args[0]);
      if (reg == UINT32_MAX) return planner::CallResult{false, 0, "not a region"};
      double p = regions_[reg].look_p;
      r.value = task_.values.real(p > 0.01 ? 1 / p : 100);
      break;
    }
    // Tests and primitives are not called (test() and execute() take them).
    case Builtin::kLook:
    case Builtin::kInRegion:
    case Builtin::kOverlaps:
    case Builtin::kClearExcept:
    case Builtin::kPick:
    case Builtin::kPlace:
    case Builtin::kWash:
    case Builtin::kVacuum:
    case Builtin::kMop:
    case Builtin::kCount:
      return planner::CallResult{false, 0,
                                 "'" + m_.builtins[fn.index()].name + "' is not a function or suggester"};
  }
  if (r.ok) r.note = empty_reason_;
  return r;
}

}  // namespace hpn::stdlib
