// The primitives, simulated for real: each checks the gripper, where the body
// is, and the whole motion against the obstacles and the current bodies with
// FCL, and changes nothing when it cannot be done. Each one carried out is
// recorded in done(): its motions and where a body put down came to rest.
#include <cmath>

#include "geometry/motion.h"
#include "ir/stdlib_signatures.h"
#include "stdlib/geo_world.h"

namespace hpn::stdlib {

using planner::ExecResult;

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

bool GeometricWorld::motion_clear(const Path2& path, int carried, int ignore_body, std::string* why) const {
  Footprint fp = robot_footprint(carried);
  std::vector<int> ignore;
  if (ignore_body >= 0) ignore.push_back(ignore_body);
  int owner = -1;
  if (!geometry::path_clear(fixed_, fp, path, {}, 0.005, 0.01, &owner)) {
    *why = owner == kBoundaryOwner ? "the motion leaves the workspace" : "the motion hits an obstacle";
    return false;
  }
  if (!geometry::path_clear(true_scene(), fp, path, ignore, 0.005, 0.01, &owner)) {
    last_hit_ = owner;
    *why = "the motion hits body '" + m_.name(m_.problem.objects[static_cast<size_t>(owner)].name) + "'";
    return false;
  }
  return true;
}

ExecResult GeometricWorld::pick(int o, uint32_t at, uint32_t path) {
  const std::string name = m_.name(m_.problem.objects[static_cast<size_t>(o)].name);
  Body& b = bodies_[static_cast<size_t>(o)];
  if (held_ >= 0)
    return {false,
            "the robot already holds '" + m_.name(m_.problem.objects[static_cast<size_t>(held_)].name) + "'"};
  if (!b.present) return {false, "'" + name + "' has no body"};
  const bool uncertain = belief_ && beliefs_[static_cast<size_t>(o)].uncertain();
  // Where the path leads: the footprint the step names, or where o is
  // believed to be. The grasp closes on o's believed position near it.
  const Pose2 planned = regions_[at].owner == o && uncertain ? regions_[at].pose : b.pose;
  Pose2 aim = planned;
  if (uncertain) {
    Vec2 a = belief_->grasp_aim(beliefs_[static_cast<size_t>(o)], planned.position());
    aim.x = a.x(), aim.y = a.y();
  }
  if (!uncertain && !in_region(o, at)) return {false, "'" + name + "' is not where the step expects it"};
  const PathRec& p = paths_[path];
  if (p.object != o || !same_pose(p.path.poses.back(), grasp_pose(o, planned))) {
    return {false, "the path does not lead to '" + name + "'"};
  }
  std::string why;
  // The body is no obstacle on the way to it where it truly is near the
  // aim; a body truly elsewhere is one like any other.
  const Pose2& t = truth_[static_cast<size_t>(o)];  // read in a partially observed world only
  bool near = !uncertain || std::hypot(t.x - planned.x, t.y - planned.y) <=
                                2 * m_.problem.world.belief.grasp_tolerance + 1e-9;
  if (!motion_clear(p.path, -1, near ? o : -1, &why)) {
    observe_contact();
    return {false, why + " on the way to '" + name + "'"};
  }
  if (belief_) {
    if (std::hypot(t.x - aim.x, t.y - aim.y) > m_.problem.world.belief.grasp_tolerance + 1e-9) {
      // The grasp closes on nothing; the robot has learnt that o is not there.
      executed_.push_back({p.path, -1, true});
      executed_.push_back({reversed(p.path), -1, true});
      belief_->grasp_failed(&beliefs_[static_cast<size_t>(o)], aim.position());
      sync_view(o);
      ++version_;
      return {false,
              "the grasp missed '" + name + "': it is not within the grasp tolerance of where it was aimed"};
    }
  }
  if (!motion_clear(reversed(p.path), o, o, &why)) {
    observe_contact();
    return {false, why + " carrying '" + name + "' back"};
  }
  b.held = true;
  held_ = o;
  movable_.remove(o);
  if (belief_) truth_scene_.remove(o);
  executed_.push_back({p.path, -1, true});
  executed_.push_back({reversed(p.path), o, true});
  ++version_;
  return {true, ""};
}

ExecResult GeometricWorld::place(int o, uint32_t at, uint32_t path) {
  const std::string name = m_.name(m_.problem.objects[static_cast<size_t>(o)].name);
  Body& b = bodies_[static_cast<size_t>(o)];
  if (held_ != o) return {false, "the robot does not hold '" + name + "'"};
  const RegionRec& r = regions_[at];
  if (r.owner != o)
    return {false, "place needs a placement of '" + name + "' (from a suggester or location)"};
  const PathRec& p = paths_[path];
  if (p.object != o || !same_pose(p.path.poses.back(), grasp_pose(o, r.pose))) {
    return {false, "the path does not lead to the placement"};
  }
  std::string why;
  if (!motion_clear(p.path, o, -1, &why)) {
    observe_contact();
    return {false, why + " carrying '" + name + "'"};
  }
  Footprint body_fp({b.shape});
  auto free_at = [&](const Pose2& pose) {
    return !fixed_.collides(body_fp, pose) && !true_scene().collides(body_fp, pose, {o});
  };
  if (!free_at(r.pose)) {
    last_hit_ = true_scene().first_collision(body_fp, r.pose, {o});
    observe_contact();
    return {false, "the placement of '" + name + "' is not free"};
  }
  Pose2 final_pose = r.pose;
  if (slip_ > 0) {
    // The body slips by up to slip_ metres in a random direction; a slip into
    // something is shortened until the body rests free.
    double d = slip_ * task_.state.uniform(), a = 2 * M_PI * task_.state.uniform();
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
  held_ = -1;
  if (belief_) {
    // Where it came to rest is known to within the place's own accuracy:
    // exactly without slips, else about the placement, half the slip wide.
    truth_[static_cast<size_t>(o)] = final_pose;
    truth_scene_.add(o, body_shape_at(static_cast<size_t>(o)));
    beliefs_[static_cast<size_t>(o)] =
        slip_ > 0 ? BodyBelief::at(r.pose.position(), slip_ / 2) : BodyBelief::at(final_pose.position());
    b.pose = slip_ > 0 ? r.pose : final_pose;
  }
  movable_.add(o, body_shape_at(static_cast<size_t>(o)));
  executed_.push_back({p.path, o, true});
  executed_.push_back({reversed(p.path), -1, true});
  ++version_;
  return {true, ""};
}

// Washing happens where the operator says: every region its preconditions
// require the body to lie in (an `In(o, R)` over `in_region`) must hold it,
// and there must be at least one.
ExecResult GeometricWorld::wash(const planner::StepInstance& step, int o) {
  const std::string name = m_.name(m_.problem.objects[static_cast<size_t>(o)].name);
  ValueId body = task_.object_values[static_cast<size_t>(o)];
  bool named = false;
  for (const auto& [level, lit] : step.pres) {
    const planner::Atom& a = task_.atoms.get(lit.atom);
    const ir::Fluent& f = m_.fluent(a.fluent);
    if (!f.computed || builtin_of(f.test) != Builtin::kInRegion || lit.value != planner::kTrue ||
        a.args.size() != 2 || a.args[0] != body)
      continue;
    uint32_t r = region_of(a.args[1]);
    if (r == UINT32_MAX) continue;
    named = true;
    if (!in_region(o, r)) return {false, "'" + name + "' is not in " + task_.print(a.args[1])};
  }
  if (!named) {
    return {false, "wash(" + name + ") needs its operator to say where washing happens: a precondition In(" +
                       name + ", REGION) over in_region"};
  }
  return {true, ""};
}

ExecResult GeometricWorld::clean_room(uint32_t room, const char* what) {
  const RegionRec& r = regions_[room];
  std::string rname = r.name.empty() ? "the region" : "'" + r.name + "'";
  for (size_t o = 0; o < bodies_.size(); ++o) {
    if (bodies_[o].present && !bodies_[o].held && overlaps(static_cast<int>(o), room)) {
      return {false, std::string("cannot ") + what + " " + rname + ": '" +
                         m_.name(m_.problem.objects[o].name) + "' is on the floor"};
    }
  }
  // The robot drives into the room and back.
  Region free = geometry::placements(r.area.intersect(workspace_), obstacle_region_, robot_shape_);
  geometry::Box2 b = r.area.bounds();
  Footprint robot = robot_footprint(held_);
  std::vector<Vec2> pts = pick_points(free, (b.lo + b.hi) / 2, 0.1, 1, robot);
  if (pts.empty()) return {false, std::string("the robot does not fit in ") + rname};
  geometry::MotionRequest req;
  req.bounds = bounds_;
  req.footprint = robot_footprint(held_, 0.01);
  req.from = home_;
  req.to = Pose2{pts[0].x(), pts[0].y(), home_.theta};
  req.avoid = {{&fixed_, {}}, {&movable_, {}}};  // the robot drives around the bodies that are down
  req.time_limit = 2.0;
  auto path = geometry::plan_motion(req);
  if (!path) return {false, std::string("no path into ") + rname};
  std::string why;
  if (!motion_clear(*path, held_, -1, &why)) return {false, why + " on the way into " + rname};
  executed_.push_back({*path, held_, true});
  executed_.push_back({reversed(*path), held_, true});
  return {true, ""};
}

ExecResult GeometricWorld::execute(const planner::StepInstance& step) {
  const size_t motions_before = executed_.size();
  const int held_before = held_;
  last_detections_.clear();  // what this step sees, if it looks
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
    if (held_before >= 0 && held_ < 0) {
      d.put_down = held_before;
      // Where it truly came to rest (in a partially observed world, a slip
      // leaves it believed at the placement).
      d.rest =
          belief_ ? truth_[static_cast<size_t>(held_before)] : bodies_[static_cast<size_t>(held_before)].pose;
    }
    done_.push_back(d);
  }
  return r;
}

ExecResult GeometricWorld::execute_unguarded(const planner::StepInstance& step) {
  if (!step.prim_builtin.valid())
    return {false, "'" + m_.name(step.prim) + "' is not a registered primitive"};
  const std::string& name = m_.builtins[step.prim_builtin.index()].name;
  const auto& a = step.prim_args;
  auto obj = [&](size_t i) { return i < a.size() ? object_of(a[i]) : -1; };
  auto reg = [&](size_t i) { return i < a.size() ? region_of(a[i]) : UINT32_MAX; };
  auto path = [&](size_t i) -> uint32_t {
    if (i >= a.size()) return UINT32_MAX;
    const planner::Value& v = task_.values.get(a[i]);
    return v.kind == planner::VKind::kPath && v.handle < paths_.size() ? v.handle : UINT32_MAX;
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
      if (o < 0 || !bodies_[static_cast<size_t>(o)].present || bodies_[static_cast<size_t>(o)].held) {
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

}  // namespace hpn::stdlib
