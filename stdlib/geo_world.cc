// The geometric world: building its parts from the IR's world block (with
// checks of the start state), and the built-ins dispatched to them by id.
#include "stdlib/geo_world.h"

#include <algorithm>
#include <cmath>

#include "geometry/motion.h"
#include "ir/stdlib_signatures.h"
#include "stdlib/geo_features.h"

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

// The region handles among the elements of a set value.
std::vector<uint32_t> regions_in(const Scene& s, ValueId set) {
  std::vector<uint32_t> out;
  for (ValueId e : s.task.values.get(set).elems) {
    uint32_t h = s.region_of(e);
    if (h != UINT32_MAX) out.push_back(h);
  }
  return out;
}

// A refused call: true, for "the call was dispatched".
bool refuse(planner::CallResult* r, ValueId v, const char* why) {
  *r = planner::CallResult{false, v, why};
  return true;
}

// Every suggester's first argument is a body: *o, or false with the error in *r.
bool body_of(const Scene& s, ValueId v, int* o, planner::CallResult* r) {
  *o = s.object_of(v);
  if (*o >= 0 && s.bodies[static_cast<size_t>(*o)].present) return true;
  r->ok = false;
  r->error = "the object has no body";
  return false;
}

// A sequence value of region (or path) handles.
ValueId seq_of(Scene& s, const std::vector<uint32_t>& handles, bool paths) {
  std::vector<ValueId> vs;
  vs.reserve(handles.size());
  for (uint32_t h : handles) vs.push_back(paths ? s.path_value(h) : s.region_value(h));
  return s.task.values.seq(std::move(vs));
}
}  // namespace

GeometricWorld::GeometricWorld(const ir::Module& m, planner::Task& task, const WorldOptions& options)
    : scene_(m, task),
      cache_(scene_),
      belief_state_(scene_, cache_),
      suggesters_(scene_, cache_, belief_state_),
      executor_(scene_, belief_state_, suggesters_, options.slip),
      ranker_(options.ranker),
      calls_(options.calls) {}

std::unique_ptr<GeometricWorld> GeometricWorld::create(const ir::Module& m, planner::Task& task,
                                                       const WorldOptions& options,
                                                       std::vector<WorldIssue>* issues) {
  std::unique_ptr<GeometricWorld> w(new GeometricWorld(m, task, options));
  if (!w->build(options, issues)) return nullptr;
  return w;
}

bool GeometricWorld::build(const WorldOptions& options, std::vector<WorldIssue>* issues) {
  const ir::WorldSpec& ws = scene_.m.problem.world;
  size_t before = issues->size();
  geometry::seed_motion_planning(static_cast<uint32_t>(options.seed + 1));
  if (!ws.has_robot) {
    issues->push_back({ws.loc, "the world has no robot: add 'robot box(W, H) at (X, Y)'"});
    return false;
  }
  build_layout();
  if (!belief_state_.build(options, issues)) return false;
  check_start(issues);
  scene_.initial = scene_.bodies;
  Value hv = Value::of(VKind::kPose);
  hv.s = "home";
  scene_.home_value = scene_.task.values.intern(hv);
  return issues->size() == before;
}

void GeometricWorld::build_layout() {
  const ir::WorldSpec& ws = scene_.m.problem.world;
  Layout& l = scene_.layout;
  l.robot_shape = to_polygon(ws.robot_shape);
  l.home = to_pose(ws.has_home ? ws.home : ws.robot_pose);
  // Obstacles, and the workspace (by default the bounds of everything, 1 m wider).
  std::vector<Polygon2> obstacles;
  for (const auto& o : ws.obstacles) obstacles.push_back(to_polygon(o));
  l.obstacles = Region::from_polygons(obstacles);
  Polygon2 space;
  if (ws.has_workspace) {
    space = to_polygon(ws.workspace);
  } else {
    geometry::Box2 b{l.home.position(), l.home.position()};
    for (const auto& o : obstacles)
      for (const auto& v : o.pts) b.extend(v);
    for (const auto& r : ws.regions)
      for (const auto& v : r.area.pts) b.extend(Vec2(v.x, v.y));
    for (const auto& bd : ws.bodies) b.extend(Vec2(bd.pose.x, bd.pose.y));
    space = geometry::rectangle(geometry::Box2{b.lo - Vec2(1, 1), b.hi + Vec2(1, 1)});
  }
  l.workspace = Region::from_polygon(space);
  l.bounds = geometry::bounds(space);
  for (size_t i = 0; i < obstacles.size(); ++i) l.fixed.add(kObstacleOwner, obstacles[i]);
  geometry::Box2 frame{l.bounds.lo - Vec2(2, 2), l.bounds.hi + Vec2(2, 2)};
  for (const auto& t : Region::from_polygon(geometry::rectangle(frame)).subtract(l.workspace).triangles()) {
    l.fixed.add(kBoundaryOwner, t);
  }
  // Named regions are the first entries of the region arena.
  for (size_t i = 0; i < ws.regions.size(); ++i) {
    RegionRec r;
    r.area = Region::from_polygon(to_polygon(ws.regions[i].area));
    r.name = scene_.m.name(ws.regions[i].name);
    scene_.regions.push_back(std::move(r));
  }
  // Bodies.
  scene_.bodies.assign(scene_.m.problem.objects.size(), Body{});
  for (const auto& b : ws.bodies) {
    Body& body = scene_.bodies[b.object.index()];
    body.present = true;
    body.shape = to_polygon(b.shape);
    body.pose = to_pose(b.pose);
  }
}

void GeometricWorld::check_start(std::vector<WorldIssue>* issues) {
  const ir::WorldSpec& ws = scene_.m.problem.world;
  const Layout& l = scene_.layout;
  auto name_of = [&](size_t o) { return scene_.name(static_cast<int>(o)); };
  for (const auto& b : ws.bodies) {
    size_t o = b.object.index();
    Region fp = scene_.footprint_region(static_cast<int>(o));
    if (!l.workspace.contains(fp)) {
      issues->push_back({b.loc, "body '" + name_of(o) + "' is not inside the workspace"});
    } else if (fp.overlaps(l.obstacles)) {
      issues->push_back({b.loc, "body '" + name_of(o) + "' overlaps an obstacle at the start"});
    }
    for (const auto& other : ws.bodies) {
      size_t p = other.object.index();
      // Uncertain bodies may share likely places; their true poses never meet.
      if (p < o && !b.uncertain() && !other.uncertain() &&
          fp.overlaps(scene_.footprint_region(static_cast<int>(p)))) {
        issues->push_back(
            {b.loc, "bodies '" + name_of(p) + "' and '" + name_of(o) + "' overlap at the start"});
      }
    }
    scene_.movable.add(static_cast<int>(o), scene_.body_shape_at(o));
  }
  choose_grips(&scene_);
  rank_bodies(&scene_);
  Footprint robot({l.robot_shape});
  const ir::SourceLoc& at_home = ws.home_loc.valid ? ws.home_loc : ws.loc;
  int hit = l.fixed.first_collision(robot, l.home);
  // The boundary is a band around the workspace: a robot far outside it
  // meets no part of it, and is outside all the same.
  bool outside = !l.workspace.contains(Region::from_polygon(geometry::transformed(l.robot_shape, l.home)));
  if (hit == kBoundaryOwner || outside) {
    issues->push_back({at_home, "the robot's home pose is not inside the workspace"});
  } else if (hit >= 0) {
    issues->push_back({at_home, "the robot collides with an obstacle at its home pose"});
  }
  int body_hit = scene_.movable.first_collision(robot, l.home);
  if (body_hit >= 0) {
    std::string where =
        ws.has_home ? "the robot's home pose is on body '" : "the robot starts in collision with body '";
    issues->push_back({at_home, where + name_of(static_cast<size_t>(body_hit)) + "'"});
  }
}

namespace {
// Measured on bench/clutter_layouts_gen.py's corners, walls and shelves:
// with 2, every run break_cycles solved keeps its plan; with 0 or 1, two of
// them move more bodies (wall 40 seed 3: 46 steps instead of 32).
constexpr int kBreakRounds = 2;
}  // namespace

bool GeometricWorld::offer_alternatives() {
  // First the paths that close a cycle, planned again one at a time; after
  // kBreakRounds of that in one scene version, every pick path in one order.
  if (alternatives_version_ != scene_.version) {
    alternatives_version_ = scene_.version;
    alternatives_ = 0;
  }
  const bool peel = ++alternatives_ > kBreakRounds;
  if (peel && !suggesters_.plan_in_moving_order().empty()) {
    ++scene_.memo_epoch;
    return true;
  }
  // Nothing to break: the one order now, if not tried already.
  if (!suggesters_.break_cycles() && (peel || suggesters_.plan_in_moving_order().empty())) return false;
  ++scene_.memo_epoch;
  return true;
}

int GeometricWorld::move_order(ValueId v) const {
  int o = scene_.object_of(v);
  if (o < 0 || o >= static_cast<int>(scene_.bodies.size()) || !scene_.bodies[o].present) return -1;
  return scene_.bodies[o].rank;
}

uint64_t GeometricWorld::fingerprint() const {
  uint64_t h = 1469598103934665603ull;
  auto mix = [&](int64_t v) { h = (h ^ static_cast<uint64_t>(v)) * 1099511628211ull; };
  for (const Body& b : scene_.bodies) {
    if (!b.present) continue;
    mix(b.held);
    mix(std::llround(b.pose.x * 1e6));
    mix(std::llround(b.pose.y * 1e6));
    mix(std::llround(geometry::wrap_angle(b.pose.theta) * 1e6));
  }
  mix(scene_.held);
  for (const BodyBelief& bb : belief_state_.beliefs()) {
    for (const auto& m : bb.modes) {
      mix(std::llround(m.mean.x() * 1e6));
      mix(std::llround(m.mean.y() * 1e6));
      mix(std::llround(m.sigma * 1e6));
      mix(std::llround(m.w * 1e6));
    }
  }
  return h;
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
      int o = scene_.object_of(args[0]);
      uint32_t r = scene_.region_of(args[1]);
      if (o < 0 || r == UINT32_MAX) return planner::kFalse;
      return scene_.task.values.boolean(builtin_of(test) == Builtin::kInRegion
                                            ? belief_state_.in_region(o, r)
                                            : belief_state_.overlaps(o, r));
    }
    case Builtin::kClearExcept: {
      uint32_t r = scene_.region_of(args[0]);
      if (r == UINT32_MAX) return planner::kFalse;
      std::vector<int> except;
      for (ValueId e : scene_.task.values.get(args[1]).elems) except.push_back(scene_.object_of(e));
      return scene_.task.values.boolean(belief_state_.clear_except(r, except));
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

ValueId GeometricWorld::test_true(ir::BuiltinId test, const std::vector<ValueId>& args) {
  if (!belief_state_.belief()) return this->test(test, args);
  return belief_state_.with_truth([&] { return this->test(test, args); });
}

double GeometricWorld::believed(ir::BuiltinId test, const std::vector<ValueId>& args) {
  // The probability that the test answers true: the truth's answer where
  // nothing it reads is uncertain.
  if (!belief_state_.belief()) return this->test(test, args) == planner::kTrue ? 1 : 0;
  return belief_state_.believed(test, args,
                                [&] { return test_true(test, args) == planner::kTrue ? 1.0 : 0.0; });
}

planner::ExecResult GeometricWorld::execute(const planner::StepInstance& step) {
  return executor_.execute(step);
}

void GeometricWorld::forget_kept() {
  scene_.path_index.clear();
  cache_.forget();
}

planner::CallResult GeometricWorld::call_unguarded(ir::BuiltinId fn, const std::vector<ValueId>& args) {
  planner::CallResult r;
  r.ok = true;
  suggesters_.set_empty_reason("");  // set by a suggester that finds nothing
  if (!call_function(fn, args, &r) && !call_suggester(fn, args, &r)) {
    // Tests and primitives are not called (test() and execute() take them).
    return planner::CallResult{false, 0,
                               "'" + scene_.m.builtins[fn.index()].name + "' is not a function or suggester"};
  }
  if (r.ok) r.note = suggesters_.empty_reason();
  return r;
}

bool GeometricWorld::call_function(ir::BuiltinId fn, const std::vector<ValueId>& args,
                                   planner::CallResult* r) {
  planner::ValueTable& values = scene_.task.values;
  switch (builtin_of(fn)) {
    case Builtin::kLocation: {
      int o = scene_.object_of(args[0]);
      if (o < 0) return refuse(r, planner::kNothing, "not an object");
      const Body& b = scene_.bodies[static_cast<size_t>(o)];
      r->value = (!b.present || b.held) ? planner::kNothing
                                        : scene_.region_value(scene_.footprint_handle(o, b.pose));
      return true;
    }
    case Builtin::kSweptVol: {
      const Value& p = values.get(args[0]);
      if (p.kind != VKind::kPath || p.handle >= scene_.paths.size()) return refuse(r, 0, "not a path");
      const PathRec& rec = scene_.paths[p.handle];
      if (!rec.swept) rec.swept = std::make_unique<Region>(scene_.swept(rec.path, rec.object));
      r->value = scene_.region_value(scene_.region_handle(*rec.swept));
      return true;
    }
    case Builtin::kDisjoint:
    case Builtin::kOverlapsRegion:
    case Builtin::kContains: {
      uint32_t a = scene_.region_of(args[0]), b = scene_.region_of(args[1]);
      if (a == UINT32_MAX || b == UINT32_MAX) return refuse(r, 0, "not a region");
      Builtin which = builtin_of(fn);
      const std::vector<RegionRec>& regions = scene_.regions;
      bool v = which == Builtin::kContains ? scene_.grown(regions[a]).contains(regions[b].area)
                                           : regions[a].area.overlaps(regions[b].area);
      r->value = values.boolean(which == Builtin::kDisjoint ? !v : v);
      return true;
    }
    case Builtin::kMustOverlap: {
      int o = scene_.object_of(args[0]);
      uint32_t l = scene_.region_of(args[1]), reg = scene_.region_of(args[2]);
      if (o < 0) return refuse(r, 0, "not an object");
      if (l == UINT32_MAX || reg == UINT32_MAX) return refuse(r, 0, "not a region");
      // Sound, not complete: false where o might fit inside l clear of r.
      const std::vector<RegionRec>& regions = scene_.regions;
      bool v = regions[l].owner == o ? regions[l].area.overlaps(regions[reg].area)
                                     : regions[reg].area.contains(regions[l].area);
      r->value = values.boolean(v);
      return true;
    }
    case Builtin::kFlatPlan: r->value = values.boolean(values.is_flat_start(args[0])); return true;
    case Builtin::kPathLength: {
      const Value& p = values.get(args[0]);
      if (p.kind != VKind::kPath || p.handle >= scene_.paths.size()) return refuse(r, 0, "not a path");
      r->value = values.real(geometry::path_length(scene_.paths[p.handle].path) * 2);  // out and back
      return true;
    }
    case Builtin::kLookCost: {
      uint32_t reg = scene_.region_of(args[0]);
      if (reg == UINT32_MAX) return refuse(r, 0, "not a region");
      double p = scene_.regions[reg].look_p;
      r->value = values.real(p > 0.01 ? 1 / p : 100);
      return true;
    }
    // Not functions: the suggesters (call_suggester), tests and primitives.
    case Builtin::kSuggestParking:
    case Builtin::kSuggestParkingIn:
    case Builtin::kSuggestPlacements:
    case Builtin::kSuggestPlacementsAvoiding:
    case Builtin::kSuggestSources:
    case Builtin::kSuggestPaths:
    case Builtin::kSuggestLooks:
    case Builtin::kSuggestLooksAway:
    case Builtin::kLook:
    case Builtin::kInRegion:
    case Builtin::kOverlaps:
    case Builtin::kClearExcept:
    case Builtin::kPick:
    case Builtin::kPlace:
    case Builtin::kWash:
    case Builtin::kVacuum:
    case Builtin::kMop:
    case Builtin::kCount: break;
  }
  return false;
}

bool GeometricWorld::call_suggester(ir::BuiltinId fn, const std::vector<ValueId>& args,
                                    planner::CallResult* r) {
  Suggesters& sg = suggesters_;
  const Builtin which = builtin_of(fn);
  int o = -1;
  auto body = [&] { return body_of(scene_, args[0], &o, r); };
  auto regions = [&](size_t i) { return regions_in(scene_, args[i]); };
  auto answer = [&](std::vector<uint32_t> handles, bool paths = false) {
    rank_candidates(scene_, which, o, &handles, paths, ranker_, calls_);
    r->value = seq_of(scene_, handles, paths);
    return true;
  };
  switch (which) {
    case Builtin::kSuggestPlacements:
    case Builtin::kSuggestPlacementsAvoiding: {
      if (!body()) return true;
      uint32_t reg = scene_.region_of(args[1]);
      if (reg == UINT32_MAX) return refuse(r, 0, "not a region");
      if (which == Builtin::kSuggestPlacements) return answer(sg.suggest_placements(o, reg));
      std::vector<uint32_t> avoid = regions(2);
      if (avoid.empty()) sg.set_empty_reason("nothing to avoid");
      return answer(avoid.empty() ? std::vector<uint32_t>{} : sg.suggest_placements_avoiding(o, reg, avoid));
    }
    case Builtin::kSuggestParking: return body() ? answer(sg.suggest_parking(o, regions(1))) : true;
    case Builtin::kSuggestParkingIn: {
      if (!body()) return true;
      std::vector<uint32_t> within = regions(1);
      if (within.empty()) sg.set_empty_reason("no region to park in");
      return answer(within.empty() ? std::vector<uint32_t>{} : sg.suggest_parking(o, regions(2), &within));
    }
    case Builtin::kSuggestSources:
      return body() ? answer(sg.suggest_sources(o, scene_.task.values.is_flat_start(args[1]))) : true;
    case Builtin::kSuggestPaths: {
      if (!body()) return true;
      uint32_t to = scene_.region_of(args[1]);
      if (to == UINT32_MAX) return refuse(r, 0, "not a region");
      return answer(sg.suggest_paths(o, to), true);
    }
    case Builtin::kSuggestLooks:
    case Builtin::kSuggestLooksAway: {
      if (!body()) return true;
      uint32_t reg = scene_.region_of(args[1]);
      if (reg == UINT32_MAX) return refuse(r, 0, "not a region");
      answer(which == Builtin::kSuggestLooks ? sg.suggest_looks(o, reg) : sg.suggest_looks_away(o, reg));
      r->not_applicable = !belief_state_.uncertain(o);
      return true;
    }
    // Not suggesters: call_function takes the functions; tests and
    // primitives are not called (test() and execute() take them).
    case Builtin::kLocation:
    case Builtin::kSweptVol:
    case Builtin::kDisjoint:
    case Builtin::kOverlapsRegion:
    case Builtin::kContains:
    case Builtin::kMustOverlap:
    case Builtin::kFlatPlan:
    case Builtin::kPathLength:
    case Builtin::kLookCost:
    case Builtin::kLook:
    case Builtin::kInRegion:
    case Builtin::kOverlaps:
    case Builtin::kClearExcept:
    case Builtin::kPick:
    case Builtin::kPlace:
    case Builtin::kWash:
    case Builtin::kVacuum:
    case Builtin::kMop:
    case Builtin::kCount: break;
  }
  return false;
}

}  // namespace hpn::stdlib
