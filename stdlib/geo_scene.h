// The scene of the geometric world (geo_world.h): what never moves (the
// layout: workspace, obstacles, the robot's shape and home), the bodies and
// what the robot holds, the collision scenes, the arenas of the regions and
// paths handed out as values, and the world's version, which every
// primitive that changes the scene advances. Every other part of the world
// (geo_cache.h, geo_grip.h, geo_suggesters.h, geo_executor.h,
// geo_belief_state.h) reads the scene; only the executor, the belief state
// and the suggesters (adding regions and paths to the arenas) write it.
// Geometry of one scene only: nothing here remembers one state in another.
#pragma once
#include <map>
#include <memory>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "geometry/collision.h"
#include "geometry/motion.h"
#include "geometry/region.h"
#include "geometry/types.h"
#include "ir/module.h"
#include "planner/task.h"

namespace hpn::stdlib {

using geometry::Footprint;
using geometry::Path2;
using geometry::Polygon2;
using geometry::Pose2;
using geometry::Region;
using geometry::Vec2;
using planner::ValueId;

constexpr int kObstacleOwner = 1000000;
// Paths are planned for the robot's footprint inflated by kPlanningMargin, so
// a placement or parking place is offered only where the robot carrying the
// body, inflated by a little more, stands clear of the fixed obstacles.
constexpr double kPlanningMargin = 0.01;
constexpr double kReachMargin = 0.0101;
constexpr int kBoundaryOwner = 1000001;

// The square of half-side e about the origin: a region grown by it gains
// every point within e in x and y (in_region's tolerance, exact fits).
inline Polygon2 tiny_square(double e) {
  return geometry::rectangle(geometry::Box2{Vec2(-e, -e), Vec2(e, e)});
}

struct Body {
  bool present = false;  // the object has geometry
  Polygon2 shape;        // around its own origin
  Pose2 pose;
  bool held = false;
  // Where the robot stands, in the body's own frame, at every grasp of it
  // (choose_grips in geo_grip.cc): turned by the robot's home orientation
  // minus the body's start orientation, over the body or beside it.
  Pose2 grip;
  // The body's place in an order of moving them (rank_bodies): a path to
  // or from it may cross bodies of smaller rank, never larger, where it can.
  int rank = 0;
};

struct RegionRec {
  Region area;
  int owner = -1;      // object whose footprint this is, or -1
  int looks_for = -1;  // a region suggest_looks made to look for this body at `pose`, or -1
  double look_p = 1;   // the probability of the observation a look there is planned on
  Pose2 pose;          // the footprint's pose
  std::string name;
  mutable std::unique_ptr<Region> grown;  // area ⊕ 1e-6 square, for containment
  // area's triangles, counter-clockwise, with their boxes: for overlaps
  mutable std::unique_ptr<std::vector<std::pair<Polygon2, geometry::Box2>>> triangles;
};

struct PathRec {
  Path2 path;  // home to the grasp pose
  int object;  // the body carried along it
  mutable std::unique_ptr<Region> swept;
};

// What never moves.
struct Layout {
  Region workspace;
  Region obstacles;
  geometry::Box2 bounds;
  Polygon2 robot_shape;
  Pose2 home;
  geometry::CollisionScene fixed;  // obstacles and the workspace boundary
};

struct Scene {
  Scene(const ir::Module& module, planner::Task& t) : m(module), task(t) {}

  const ir::Module& m;
  planner::Task& task;
  Layout layout;
  uint64_t version = 0;
  // Bumped when a suggester's answers change within a version (paths planned
  // again, World::offer_alternatives): the planner's memo is keyed by both.
  uint64_t memo_epoch = 0;
  std::vector<Body> bodies, initial;
  int held = -1;
  geometry::CollisionScene movable;  // the bodies that are down
  std::vector<RegionRec> regions;    // named regions first, by RegionId
  std::vector<PathRec> paths;
  std::map<std::pair<int, uint32_t>, uint32_t> path_index;  // (body, target footprint) -> path
  std::map<std::tuple<int, double, double, double>, uint32_t> footprint_index;
  ValueId home_value = 0;

  // The object's name, for messages.
  const std::string& name(int o) const;
  // Arenas: a footprint of body o at `pose` (one handle per body and pose),
  // any other region, and the values that stand for them.
  uint32_t footprint_handle(int o, const Pose2& pose);
  uint32_t region_handle(Region r);
  ValueId region_value(uint32_t handle);
  ValueId path_value(uint32_t handle);
  int object_of(ValueId v) const;
  uint32_t region_of(ValueId v) const;  // UINT32_MAX for another value
  // The geometry behind region and path values (null for other values).
  const Region* region_area(ValueId v) const;
  // For a region value that is a footprint of a body (from location or a
  // suggester): the body and the footprint's pose; false for other values.
  bool footprint_of(ValueId v, int* body, Pose2* pose) const;
  const Path2* path_of(ValueId v) const;
  const Region& grown(const RegionRec& r) const;  // the area grown by in_region's tolerance
  std::string region_label(uint32_t region);      // its name, or its printed value (region#3)
  // The path planned for body q to where it stands now, if one was (null:
  // none yet): the way it will be taken, which the route to it only
  // approximates.
  const Path2* known_path_to(size_t q) const;
  // The handle of that path in `paths` (null: none yet).
  const uint32_t* known_path_handle(size_t q) const;
  uint32_t* known_path_handle(size_t q);
  // The handle of body q's footprint where it stands now (null: none made).
  const uint32_t* footprint_here(size_t q) const;

  Region footprint_region(int object) const;  // current footprint (empty while held)
  Polygon2 oriented_shape(int o) const;       // the body's shape at its orientation, around the origin
  Polygon2 oriented_shape(int o, double theta) const;  // the same at orientation theta
  Polygon2 body_shape_at(size_t o) const;              // the body's shape at its pose, in the world
  // Is body o, at `pose`, inside (within 1e-6 m) or overlapping the region?
  bool in_region_at(int o, const Pose2& pose, uint32_t region) const;
  bool overlaps_at(int o, const Pose2& pose, uint32_t region) const;

  // The robot's footprint carrying body `carried` (-1: nothing), each
  // convex piece inflated by `margin`; the same for a body of `shape` (null:
  // nothing) held with `grip`; `rounded`: the pieces inflated with their
  // corners cut round (geometry::inflate_rounded), so that a body `margin`
  // from a neighbour across a corner may still be carried off.
  Footprint robot_footprint(int carried, double margin = 0) const;
  Footprint carrying_footprint(const Polygon2* shape, const Pose2& grip, double margin,
                               bool rounded = false) const;
  // Where the robot stands to grasp body o at `body_pose` (or to put it
  // there), with o's grip or with `grip`.
  Pose2 grasp_pose(int o, const Pose2& body_pose) const;
  static Pose2 grasp_pose(const Pose2& body_pose, const Pose2& grip);
  // A motion from home to `to` for `footprint` within the layout's bounds;
  // the caller says what it avoids and for how long it is sought.
  geometry::MotionRequest from_home(const Footprint& footprint, const Pose2& to) const;
  bool reachable_pose(const Pose2& pose, const Footprint& fp) const;  // clear of the fixed obstacles
  Region swept(const Path2& path, int carried) const;
};

}  // namespace hpn::stdlib
