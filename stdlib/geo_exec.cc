// The primitives, simulated for real: each checks the gripper, where the body
// is, and the whole motion against the obstacles and the current bodies with
// FCL, and changes nothing when it cannot be done. Each one carried out is
// recorded in done(): its motions and where a body put down came to rest.
#include <algorithm>
#include <cmath>

#include "geometry/motion.h"
#include "ir/stdlib_signatures.h"
#include "stdlib/geo_executor.h"

namespace hpn::stdlib {

using planner::ExecResult;
using planner::Value;
using planner::VKind;

namespace {
Path2 reversed(const Path2& p) {
  Path2 r = p;
  std::reverse(r.poses.begin(), r.poses.end());
  return r;
}
bool same_pose(const Pose2& a, const Pose2& b) {
  return std::hypot(a.x - b.x, a.y - b.y) < 1e-6 && std::fabs(geometry::wrap_angle(a.theta - b.theta)) < 1e-6;
}
}  // namespace

bool Executor::path_clear_of_fixed(ValueId v, double step) const {
  const Value& x = s_.task.values.get(v);
  if (x.kind != VKind::kPath || x.handle >= s_.paths.size()) return false;
  const PathRec& p = s_.paths[x.handle];
  return geometry::path_clear(s_.layout.fixed, s_.robot_footprint(p.object), p.path, {}, step, step);
}

bool Executor::motion_clear(const Path2& path, int carried, int ignore_body, std::string* why) {
  Footprint fp = s_.robot_footprint(carried);
  std::vector<int> ignore;
  if (ignore_body >= 0) ignore.push_back(ignore_body);
  int owner = -1;
  if (!geometry::path_clear(s_.layout.fixed, fp, path, {}, 0.005, 0.01, &owner)) {
    *why = owner == kBoundaryOwner ? "the motion leaves the workspace" : "the motion hits an obstacle";
    return false;
  }
  if (!geometry::path_clear(bs_.true_scene(), fp, path, ignore, 0.005, 0.01, &owner)) {
    last_hit_ = owner;
    *why = "the motion hits body '" + s_.m.name(s_.m.problem.objects[static_cast<size_t>(owner)].name) + "'";
    return false;
  }
  return true;
}

ExecResult Executor::pick(int o, uint32_t at, uint32_t path) {
  const std::string name = s_.m.name(s_.m.problem.objects[static_cast<size_t>(o)].name);
  Body& b = s_.bodies[static_cast<size_t>(o)];
  if (s_.held >= 0)
    return {false, "the robot already holds '" +
                       s_.m.name(s_.m.problem.objects[static_cast<size_t>(s_.held)].name) + "'"};
  if (!b.present) return {false, "'" + name + "' has no body"};
  const bool uncertain = bs_.belief() && bs_.beliefs()[static_cast<size_t>(o)].uncertain();
  // Where the path leads: the footprint the step names, or where o is
  // believed to be. The grasp closes on o's believed position near it.
  const Pose2 planned = s_.regions[at].owner == o && uncertain ? s_.regions[at].pose : b.pose;
  Pose2 aim = planned;
  if (uncertain) {
    Vec2 a = bs_.belief()->grasp_aim(bs_.beliefs()[static_cast<size_t>(o)], planned.position());
    aim.x = a.x(), aim.y = a.y();
  }
  if (!uncertain && !bs_.in_region(o, at)) return {false, "'" + name + "' is not where the step expects it"};
  const PathRec& p = s_.paths[path];
  if (p.object != o || !same_pose(p.path.poses.back(), s_.grasp_pose(o, planned))) {
    return {false, "the path does not lead to '" + name + "'"};
  }
  std::string why;
  // The body is no obstacle on the way to it where it truly is near the
  // aim; a body truly elsewhere is one like any other.
  const Pose2& t = bs_.truth()[static_cast<size_t>(o)];  // read in a partially observed world only
  bool near = !uncertain || std::hypot(t.x - planned.x, t.y - planned.y) <=
                                2 * s_.m.problem.world.belief.grasp_tolerance + 1e-9;
  if (!motion_clear(p.path, -1, near ? o : -1, &why)) {
    observe_contact();
    return {false, why + " on the way to '" + name + "'"};
  }
  if (bs_.belief()) {
    if (std::hypot(t.x - aim.x, t.y - aim.y) > s_.m.problem.world.belief.grasp_tolerance + 1e-9) {
      // The grasp closes on nothing; the robot has learnt that o is not there.
      executed_.push_back({p.path, -1, true});
      executed_.push_back({reversed(p.path), -1, true});
      bs_.grasp_missed(o, aim.position());
      ++s_.version;
      return {false,
              "the grasp missed '" + name + "': it is not within the grasp tolerance of where it was aimed"};
    }
  }
  if (!motion_clear(reversed(p.path), o, o, &why)) {
    observe_contact();
    return {false, why + " carrying '" + name + "' back"};
  }
  b.held = true;
  s_.held = o;
  s_.movable.remove(o);
  bs_.picked(o);
  executed_.push_back({p.path, -1, true});
  executed_.push_back({reversed(p.path), o, true});
  ++s_.version;
  return {true, ""};
}

ExecResult Executor::place(int o, uint32_t at, uint32_t path) {
  const std::string name = s_.m.name(s_.m.problem.objects[static_cast<size_t>(o)].name);
  Body& b = s_.bodies[static_cast<size_t>(o)];
  if (s_.held != o) return {false, "the robot does not hold '" + name + "'"};
  const RegionRec& r = s_.regions[at];
  if (r.owner != o)
    return {false, "place needs a placement of '" + name + "' (from a suggester or location)"};
  const PathRec& p = s_.paths[path];
  if (p.object != o || !same_pose(p.path.poses.back(), s_.grasp_pose(o, r.pose))) {
    return {false, "the path does not lead to the placement"};
  }
  std::string why;
  if (!motion_clear(p.path, o, -1, &why)) {
    observe_contact();
    return {false, why + " carrying '" + name + "'"};
  }
  Footprint body_fp({b.shape});
  // The robot returns home after putting the body down: home must stay clear of it.
  geometry::CollisionScene home;
  home.add(0, geometry::transformed(s_.layout.robot_shape, s_.layout.home));
  auto free_at = [&](const Pose2& pose) {
    return !s_.layout.fixed.collides(body_fp, pose) && !bs_.true_scene().collides(body_fp, pose, {o}) &&
           !home.collides(body_fp, pose);
  };
  if (!free_at(r.pose)) {
    if (home.collides(body_fp, r.pose))
      return {false, "'" + name + "' put down there would stand where the robot returns to, at home"};
    last_hit_ = bs_.true_scene().first_collision(body_fp, r.pose, {o});
    observe_contact();
    return {false, "the placement of '" + name + "' is not free"};
  }
  Pose2 final_pose = r.pose;
  if (slip_ > 0) {
    // The body slips by up to slip_ metres in a random direction; a slip into
    // something is shortened until the body rests free.
    double d = slip_ * s_.task.state.uniform(), a = 2 * M_PI * s_.task.state.uniform();
    for (int k = 0; k < 8 && d > 1e-9; ++k, d /= 2) {
      Pose2 slipped{r.pose.x + d * std::cos(a), r.pose.y + d * std::sin(a), r.pose.theta};
      if (free_at(slipped)) {
        final_pose = slipped;
        break;
      }
    }
  }
  last_slip_ = std::hypot(final_pose.x - r.pose.x, final_pose.y - r.pose.y);
  b.pose = final_pose;
  b.held = false;
  s_.held = -1;
  bs_.placed(o, r.pose, slip_);
  s_.movable.add(o, s_.body_shape_at(static_cast<size_t>(o)));
  executed_.push_back({p.path, o, true});
  executed_.push_back({reversed(p.path), -1, true});
  ++s_.version;
  return {true, ""};
}

// Washing happens where the operator says: every region its preconditions
// require the body to lie in (an `In(o, R)` over `in_region`) must hold it,
// and there must be at least one.
ExecResult Executor::wash(const planner::StepInstance& step, int o) {
  const std::string name = s_.m.name(s_.m.problem.objects[static_cast<size_t>(o)].name);
  ValueId body = s_.task.object_values[static_cast<size_t>(o)];
  bool named = false;
  for (const auto& [level, lit] : step.pres) {
    const planner::Atom& a = s_.task.atoms.get(lit.atom);
    const ir::Fluent& f = s_.m.fluent(a.fluent);
    if (!f.computed || builtin_of(f.test) != Builtin::kInRegion || lit.value != planner::kTrue ||
        a.args.size() != 2 || a.args[0] != body)
      continue;
    uint32_t r = s_.region_of(a.args[1]);
    if (r == UINT32_MAX) continue;
    named = true;
    if (!bs_.in_region(o, r)) return {false, "'" + name + "' is not in " + s_.task.print(a.args[1])};
  }
  if (!named) {
    return {false, "wash(" + name + ") needs its operator to say where washing happens: a precondition In(" +
                       name + ", REGION) over in_region"};
  }
  return {true, ""};
}

ExecResult Executor::clean_room(uint32_t room, const char* what) {
  const RegionRec& r = s_.regions[room];
  std::string rname = r.name.empty() ? "the region" : "'" + r.name + "'";
  for (size_t o = 0; o < s_.bodies.size(); ++o) {
    if (s_.bodies[o].present && !s_.bodies[o].held && bs_.overlaps(static_cast<int>(o), room)) {
      return {false, std::string("cannot ") + what + " " + rname + ": '" +
                         s_.m.name(s_.m.problem.objects[o].name) + "' is on the floor"};
    }
  }
  // The robot drives into the room and back.
  Region free =
      geometry::placements(r.area.intersect(s_.layout.workspace), s_.layout.obstacles, s_.layout.robot_shape);
  geometry::Box2 b = r.area.bounds();
  Footprint robot = s_.robot_footprint(s_.held);
  std::vector<Vec2> pts = sg_.pick_points(free, (b.lo + b.hi) / 2, 0.1, 1, robot);
  if (pts.empty()) return {false, std::string("the robot does not fit in ") + rname};
  geometry::MotionRequest req =
      s_.from_home(s_.robot_footprint(s_.held, 0.01), Pose2{pts[0].x(), pts[0].y(), s_.layout.home.theta});
  req.avoid = {{&s_.layout.fixed, {}},
               {&s_.movable, {}}};  // the robot drives around the bodies that are down
  req.time_limit = 2.0;
  auto path = geometry::plan_motion(req);
  if (!path) return {false, std::string("no path into ") + rname};
  std::string why;
  if (!motion_clear(*path, s_.held, -1, &why)) return {false, why + " on the way into " + rname};
  executed_.push_back({*path, s_.held, true});
  executed_.push_back({reversed(*path), s_.held, true});
  return {true, ""};
}

ExecResult Executor::execute(const planner::StepInstance& step) {
  const size_t motions_before = executed_.size();
  const int held_before = s_.held;
  bs_.clear_detections();  // what this step sees, if it looks
  ExecResult r;
  try {
    r = execute_unguarded(step);
  } catch (const std::exception& e) {
    r = {false, std::string("geometry failed: ") + e.what()};
  }
  if (r.ok) {
    // What the step used, for the JSON's "geometry" (done()).
    Done d;
    d.first_motion = motions_before;
    d.motions = executed_.size() - motions_before;
    if (held_before >= 0 && s_.held < 0) {
      d.put_down = held_before;
      // Where it truly came to rest (in a partially observed world, a slip
      // leaves it believed at the placement).
      d.rest = bs_.belief() ? bs_.truth()[static_cast<size_t>(held_before)]
                            : s_.bodies[static_cast<size_t>(held_before)].pose;
    }
    done_.push_back(d);
  }
  return r;
}

ExecResult Executor::execute_unguarded(const planner::StepInstance& step) {
  if (!step.prim_builtin.valid())
    return {false, "'" + s_.m.name(step.prim) + "' is not a registered primitive"};
  const std::string& name = s_.m.builtins[step.prim_builtin.index()].name;
  const auto& a = step.prim_args;
  auto obj = [&](size_t i) { return i < a.size() ? s_.object_of(a[i]) : -1; };
  auto reg = [&](size_t i) { return i < a.size() ? s_.region_of(a[i]) : UINT32_MAX; };
  auto path = [&](size_t i) -> uint32_t {
    if (i >= a.size()) return UINT32_MAX;
    const planner::Value& v = s_.task.values.get(a[i]);
    return v.kind == planner::VKind::kPath && v.handle < s_.paths.size() ? v.handle : UINT32_MAX;
  };
  const Builtin which = builtin_of(step.prim_builtin);
  switch (which) {
    case Builtin::kPick:
    case Builtin::kPlace: {
      int o = obj(0);
      uint32_t at = reg(1), p = path(2);
      if (o < 0 || at == UINT32_MAX || p == UINT32_MAX)
        return {false, name + " needs an object, a region and a path"};
      return which == Builtin::kPick ? pick(o, at, p) : place(o, at, p);
    }
    case Builtin::kWash: {
      int o = obj(0);
      if (o < 0 || !s_.bodies[static_cast<size_t>(o)].present || s_.bodies[static_cast<size_t>(o)].held) {
        return {false, "wash needs a body that is down"};
      }
      return wash(step, o);
    }
    case Builtin::kVacuum:
    case Builtin::kMop: {
      uint32_t r = reg(0);
      if (r == UINT32_MAX) return {false, name + " needs a region"};
      return clean_room(r, name.c_str());
    }
    case Builtin::kLook: {
      uint32_t r = reg(0), p = path(1);
      if (r == UINT32_MAX || p == UINT32_MAX) return {false, "look needs a region and a path"};
      return look(r, p);
    }
    // Not primitives: the linter rejects them after prim.
    case Builtin::kInRegion:
    case Builtin::kOverlaps:
    case Builtin::kClearExcept:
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
    case Builtin::kCount: break;
  }
  return {false, "the geometric world cannot execute '" + name + "'"};
}

ExecResult Executor::look(uint32_t at, uint32_t path) {
  const PathRec& p = s_.paths[path];
  std::string why;
  Path2 back = p.path;
  std::reverse(back.poses.begin(), back.poses.end());
  // The robot stands where it would grasp the body it looks for, over it
  // or beside it, as a pick's motion does: that body is no obstacle when it
  // is truly there; elsewhere it is one like any other.
  const Region& seen_area = s_.regions[at].area;
  int excused = -1;
  if (p.object >= 0 && p.object < static_cast<int>(s_.bodies.size()) &&
      !s_.bodies[static_cast<size_t>(p.object)].held &&
      Region::from_polygon(geometry::transformed(s_.bodies[static_cast<size_t>(p.object)].shape,
                                                 bs_.truth()[static_cast<size_t>(p.object)]))
          .overlaps(seen_area))
    excused = p.object;
  if (!motion_clear(p.path, s_.held, excused, &why) || !motion_clear(back, s_.held, excused, &why)) {
    observe_contact();
    return {false, why + " on the way to look"};
  }
  executed_.push_back({p.path, s_.held, true});
  executed_.push_back({back, s_.held, true});
  const Vec2 from = p.path.poses.back().position();
  const Region& seen = s_.regions[at].area;
  bs_.look_from(from, seen);
  ++s_.version;
  return {true, ""};
}

void Executor::observe_contact() {
  int q = last_hit_;
  last_hit_ = -1;
  bs_.observe_contact(q);
}

}  // namespace hpn::stdlib
