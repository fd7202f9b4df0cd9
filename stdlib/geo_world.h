// The geometric world (docs/builtins.md): a planner::World over geometry/. It
// owns the simulated state (body poses, what the robot holds), the arenas of
// the regions and paths it hands out as values, and the built-ins'
// implementations: tests and functions in geo_world.cc, suggesters in
// geo_suggest.cc and geo_place.cc, grips and the order of moving bodies in
// geo_grip.cc, what a placement keeps clear in geo_kept.cc, primitives in
// geo_exec.cc; drawing is in world_factory.cc. A world whose problem leaves
// some pose uncertain (BELIEF.md) keeps the truth beside the belief
// (geo_look.cc, geo_belief.h): its bodies' poses are what the planner
// believes (each body at its most likely mode), the primitives run against
// the true poses.
//
// Modelling choices (docs/builtins.md): one grip per body, chosen from the
// start state (the robot over the body where it stands clear there, else
// beside it), a pose in the body's frame, so the robot carries the body
// rigidly, turning with it; after every primitive it returns home.
#pragma once
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <tuple>
#include <unordered_map>
#include <vector>

#include "geometry/collision.h"
#include "geometry/motion.h"
#include "geometry/region.h"
#include "geometry/types.h"
#include "ir/module.h"
#include "planner/task.h"
#include "planner/world.h"
#include "stdlib/geo_belief.h"
#include "stdlib/world_factory.h"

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

// One place the robot may stand to grasp a body (world coordinates), with
// the bodies it touches there: those must be moved before it.
struct GripOption {
  Pose2 at;
  std::vector<int> met;
};

// Changes `choice` (an index into each body's options, or any value for a
// body without options) so that the bodies that must move before others
// form no cycle where one grip at a time can undo it: while a cycle is left,
// the single change that leaves the fewest bodies on cycles (then the fewest
// touched) is made. Returns how many bodies remain on cycles (geo_grip.cc).
size_t untangle_grips(const std::vector<std::vector<GripOption>>& options, std::vector<size_t>* choice);

class GeometricWorld : public planner::World {
 public:
  // Null when the geometry is unusable; `issues` says why, with locations.
  static std::unique_ptr<GeometricWorld> create(const ir::Module& m, planner::Task& task,
                                                const WorldOptions& options, std::vector<WorldIssue>* issues);

  bool geometric() const override { return true; }
  uint64_t version() const override { return version_; }
  ValueId test(ir::BuiltinId test, const std::vector<ValueId>& args) override;
  planner::CallResult call(ir::BuiltinId fn, const std::vector<ValueId>& args) override;
  planner::ExecResult execute(const planner::StepInstance& step) override;
  ValueId home() override;
  uint64_t fingerprint() const override;  // the bodies' poses to the micrometre, what is held

  // For drawing and tests.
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
  struct Executed {
    Path2 path;
    int carried = -1;
    bool ok = true;
  };
  // One per primitive the world carried out (a successful execute()), in
  // order: its motions, executed()[first_motion, first_motion + motions),
  // and, when it put a body down, which and where that body came to rest
  // (after a slip). `hpn solve --json` exports them ("geometry", docs/cli.md)
  // for the independent checker of tests/geo_check.
  struct Done {
    size_t first_motion = 0;
    size_t motions = 0;
    int put_down = -1;
    Pose2 rest;
  };
  const std::vector<Body>& bodies() const { return bodies_; }
  const std::vector<Body>& initial_bodies() const { return initial_; }
  const std::vector<Executed>& executed() const { return executed_; }
  const std::vector<Done>& done() const { return done_; }
  int held() const { return held_; }
  // How far the body the last `place` put down slipped from its placement (0: none).
  double last_slip() const { return last_slip_; }
  const Region& workspace() const { return workspace_; }
  const Region& obstacles() const { return obstacle_region_; }
  const ir::Module& module() const { return m_; }
  Region footprint_region(int object) const;  // current footprint (empty while held)
  // The geometry behind region and path values (null for other values).
  const Region* region_area(ValueId v) const;
  // For a region value that is a footprint of a body (from location or a
  // suggester): the body and the footprint's pose; false for other values.
  bool footprint_of(ValueId v, int* body, Pose2* pose) const;
  const Path2* path_of(ValueId v) const;
  // Is the path, re-checked every `step` metres, clear of the fixed obstacles
  // and the workspace boundary for the robot carrying its body?
  bool path_clear_of_fixed(ValueId path, double step) const;
  Region swept(const Path2& path, int carried) const;
  // The check every motion of a primitive passes before it is carried out:
  // the robot with body `carried` (-1: none) along the path, against the
  // fixed obstacles, the workspace boundary and every body down but
  // `ignore_body`; on false `*why` says what it hits.
  bool motion_clear(const Path2& path, int carried, int ignore_body, std::string* why) const;
  // The partially observed part (geo_look.cc); null belief() in a world
  // whose poses are all known.
  const Belief* belief() const { return belief_.get(); }
  const std::vector<BodyBelief>& beliefs() const { return beliefs_; }
  const std::vector<Pose2>& truth() const { return truth_; }
  // What the last look reported.
  const std::vector<Detection>& last_detections() const { return last_detections_; }
  bool partially_observed() const override { return belief_ != nullptr; }
  std::vector<planner::Sighting> sightings() const override;
  ValueId test_true(ir::BuiltinId test, const std::vector<ValueId>& args) override;
  double believed(ir::BuiltinId test, const std::vector<ValueId>& args) override;

  // Forgets the kept Minkowski sums, disc spaces and per-body paths, so that
  // the next suggester call computes everything: for benchmarks only (a run
  // relies on keeping one path per body and target).
  void forget_kept();

  // Built-in implementations, by name (geo_world.cc, geo_suggest.cc, geo_place.cc).
  bool in_region(int o, uint32_t region) const;
  bool overlaps(int o, uint32_t region) const;
  bool clear_except(uint32_t region, const std::vector<int>& except) const;
  std::vector<uint32_t> suggest_placements(int o, uint32_t region);
  // Where o may be picked from: its footprint now (unless held); for a flat
  // PLAN call also suggest_placements' answers in every named region.
  std::vector<uint32_t> suggest_sources(int o, bool flat);
  // The same, overlapping none of `avoid`: places in a region that leave
  // room for what the goal still needs (nothing when avoid is empty).
  std::vector<uint32_t> suggest_placements_avoiding(int o, uint32_t region,
                                                    const std::vector<uint32_t>& avoid);
  // Inside the union of `within` when it is given.
  std::vector<uint32_t> suggest_parking(int o, const std::vector<uint32_t>& avoid,
                                        const std::vector<uint32_t>* within = nullptr);
  std::vector<uint32_t> suggest_paths(int o, uint32_t to);
  // Why the last suggester call returned nothing ("" when it returned
  // something): the reason an explanation quotes.
  const std::string& empty_reason() const { return empty_reason_; }

 private:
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

  GeometricWorld(const ir::Module& m, planner::Task& task) : m_(m), task_(task) {}
  // The interface methods without the guard that turns a geometry library's
  // exception into a refusal (a failed call, an inapplicable instance).
  ValueId test_unguarded(ir::BuiltinId test, const std::vector<ValueId>& args);
  planner::CallResult call_unguarded(ir::BuiltinId fn, const std::vector<ValueId>& args);
  planner::ExecResult execute_unguarded(const planner::StepInstance& step);
  bool build(const WorldOptions& options, std::vector<WorldIssue>* issues);

  // Arenas.
  uint32_t footprint_handle(int o, const Pose2& pose);
  uint32_t region_handle(Region r);
  ValueId region_value(uint32_t handle);
  ValueId path_value(uint32_t handle);
  const Region& grown(const RegionRec& r) const;
  int object_of(ValueId v) const;
  uint32_t region_of(ValueId v) const;

  Footprint robot_footprint(int carried, double margin = 0) const;
  // Where the robot stands to grasp body o at `body_pose` (or to put it there).
  Pose2 grasp_pose(int o, const Pose2& body_pose) const;
  Polygon2 oriented_shape(int o) const;  // the body's shape at its orientation, around the origin
  Polygon2 oriented_shape(int o, double theta) const;  // the same at orientation theta
  Polygon2 body_shape_at(size_t o) const;              // the body's shape at its pose, in the world
  // Grid points of `free`, spread apart, where the robot carrying a body fits
  // (standing at `robot_at` from the point), best first by `cost` (then by position, for
  // determinism). A free region too thin for the grid (a degenerate fit grown
  // by the boundary tolerance) gives points from its own geometry instead.
  std::vector<Vec2> pick_points(const Region& free, const std::function<double(const Vec2&)>& cost,
                                double spacing, size_t count, const Footprint& carrying) const;
  // What pick_points leaves out: regions, and the regions `avoid` grown by
  // body `body` at `theta` (as grown_parts); nothing is merged with anything
  // else.
  using Pieces = std::vector<Region::Component>;
  struct Excluded {
    std::vector<const Region*> regions;
    int body = -1;
    double theta = 0;
    std::vector<uint32_t> avoid;
  };
  // The same over free minus the union of `exclude`, never computed.
  std::vector<Vec2> pick_points(const Region& free, const Excluded& exclude,
                                const std::function<double(const Vec2&)>& cost, double spacing, size_t count,
                                const Footprint& carrying, const Pose2& robot_at) const;
  // Orientations to try for body o in `area`: its current one first, then
  // those that lay one of its edges along one of the area's edges, then its
  // quarter turns (docs/builtins.md, "Orientations").
  std::vector<double> orientations(int o, const Region& area) const;
  // Placements of o at orientation theta inside `inside` (geo_place.cc),
  // best first by `cost`. For a placement: clear of the obstacles, those
  // clear of the other bodies first (`clear` of them), then up to one more
  // that is not. For parking: clear of the obstacles, the other bodies and
  // the regions in `avoid`. `stage` says how far the search got.
  struct Found {
    std::vector<Pose2> poses;
    size_t clear = 0;
    int stage = 0;  // 0 nothing inside, 1 none clear of obstacles, 2 none reachable or free, 3 found
  };
  Found placements_at(int o, double theta, const Region& inside, const std::vector<uint32_t>& avoid,
                      bool parking, size_t count, const std::function<double(const Vec2&)>& cost,
                      double spacing);
  // "a (0.5 x 0.5 m) fits no placement inside bin ..." for the furthest stage reached.
  std::string no_fit_reason(int o, const std::string& where, int stage, size_t tried) const;
  std::string region_label(uint32_t region);  // its name, or its printed value (region#3)
  std::vector<Vec2> pick_points(const Region& free, const Vec2& near, double spacing, size_t count,
                                const Footprint& carrying) const;
  // How many likely future routes (home to each named region and to each
  // other body) a body parked at p would stand in.
  int corridors_blocked(int o, const Vec2& p) const;
  // The routes and paths corridors_blocked tests for body o, with how near
  // a point must be to stand in each, and their boxes grown by that.
  struct Corridor {
    std::vector<Vec2> line;
    double width;
    geometry::Box2 box;
  };
  std::vector<Corridor> corridor_lines(int o) const;
  // The path planned for body q to where it stands now, if one was (null:
  // none yet): the way it will be taken, which the route to it only
  // approximates.
  const Path2* known_path_to(size_t q) const;
  // Plans the paths of the other bodies that overlap a region of `avoid`
  // (the ones that are to leave it too), so that parking o keeps off them.
  void plan_leaving_paths(int o, const std::vector<uint32_t>& avoid);
  // A collision-free route for the bare robot from home to `target` (the
  // straight line when there is none), planned once and kept: the fixed
  // obstacles never move.
  const std::vector<Vec2>& route_to(const Vec2& target) const;
  bool reachable_pose(const Pose2& pose, const Footprint& fp) const;
  // Centres where a body of `shape`, with the robot standing at `robot_at`
  // from its centre to grasp it, would meet one of `others` (in world
  // coordinates).
  Region robot_clearance(const std::vector<Polygon2>& others, const Polygon2& shape,
                         const Pose2& robot_at) const;
  // Body::grip of every body, chosen once from the start state, nearest
  // home first, then untangled (geo_grip.cc); grip_options are the places
  // the robot may stand to grasp body o: over it, else beside it.
  void choose_grips();
  std::vector<GripOption> grip_options(size_t o) const;
  // Sets Body::rank from the start state: bodies the robot touches where it
  // stands to grasp a body come before it; otherwise (and to break cycles)
  // bodies nearer home come first.
  void rank_bodies();
  // A path for o through bodies (`req` planned past the fixed obstacles
  // alone) replaced, where the motion planner finds one, by a path around
  // the bodies ranked after o that it crosses (suggest_paths).
  void around_later_bodies(int o, geometry::MotionRequest req, Path2* path) const;
  // The robot's footprint carrying a body of `shape` (null: nothing) held
  // with `grip`, each convex piece inflated by `margin`.
  Footprint carrying_footprint(const Polygon2* shape, const Pose2& grip, double margin) const;
  // Kept Minkowski sums for parking, of body o's mirrored shape at its
  // current orientation: with a region (or, for kObstaclesKey, with the
  // obstacles); the placements inside the workspace or inside `within`; and
  // robot_clearance of each other body where it is now.
  static constexpr uint32_t kObstaclesKey = UINT32_MAX;
  // Each at o's current orientation, or at `theta`.
  const Region& grown_by(int o, uint32_t what) const;
  const Region& grown_by(int o, double theta, uint32_t what) const;
  // grown_by of a region as parts to test points against (the regions to
  // avoid in parking and placements): its convex pieces, unmerged
  // (Region::minkowski_pieces), for the first kMergeAfter asks, then the
  // components of the merged sum. Merging costs a CGAL union, which a sum
  // asked for a few times (hierarchical planning in clutter) does not repay
  // and one asked for again and again (a long flat search) does.
  static constexpr unsigned kMergeAfter = 16;
  const Pieces& grown_parts(int o, double theta, uint32_t region) const;
  const Region& free_within(int o, const std::vector<uint32_t>* within) const;
  const Region& free_within(int o, double theta, const std::vector<uint32_t>* within) const;
  std::vector<const Region*> others_clearance(int o) const;
  std::vector<const Region*> others_clearance(int o, double theta) const;
  static long long theta_key(double theta);
  // Can the robot's inscribed disc get from `from` to `to` (reference
  // points) past the fixed obstacles, and past the bodies that are down
  // except `ignore` when `bodies`? False only when certainly not: whatever
  // the robot carries and however it turns, it covers that disc.
  bool disc_may_pass(const Vec2& from, const Vec2& to, bool bodies, int ignore) const;

  // The belief (geo_look.cc): set up in build, the truth drawn; the view
  // pose of body o (bodies_[o].pose) set to its most likely mode; the
  // probability that body o's footprint lies inside (`inside`) or meets a
  // region; the look primitive and the suggester of where to look.
  bool build_belief(const WorldOptions& options, std::vector<WorldIssue>* issues);
  void sync_view(int o);
  size_t view_mode(int o) const;  // the mode of beliefs_[o] the planner assumes
  void regrip(int o);
  // Where the robot stands to look for o at `at`: back from where it would
  // grasp it there, away from the place (clear of the fixed obstacles, in
  // the sensor's range), else where it would grasp it.
  Pose2 view_pose(int o, const Pose2& at) const;
  double probability(int o, uint32_t region, bool inside) const;
  // Does mode m of body o count as inside (or as meeting) the region, all
  // over its confidence circle (or anywhere on it)?
  bool mode_counts(int o, const BeliefMode& m, uint32_t region, bool inside) const;
  // Is body o uncertain and down, so that there is something to look for?
  // Otherwise empty_reason_ says why not.
  bool may_look_for(int o);
  bool in_region_at(int o, const Pose2& pose, uint32_t region) const;
  bool overlaps_at(int o, const Pose2& pose, uint32_t region) const;
  std::vector<uint32_t> suggest_looks(int o, uint32_t region);
  std::vector<uint32_t> suggest_looks_away(int o, uint32_t region);
  // One region per mode of o's belief, to look at it: its footprint at the
  // mode grown by three deviations; `none` is the reason when there is none.
  // `away`: the look is planned on not seeing o there.
  std::vector<uint32_t> look_regions(int o, const std::vector<size_t>& modes, const std::string& none,
                                     bool away = false);
  planner::ExecResult look(uint32_t at, uint32_t path);
  // A motion refused because it met body last_hit_'s true footprint tells
  // where that body is: the belief takes it as a detection.
  void observe_contact();
  // The scene the primitives' motions are checked against: the bodies where
  // they truly are.
  const geometry::CollisionScene& true_scene() const { return belief_ ? truth_scene_ : movable_; }

  // Primitives (geo_exec.cc).
  planner::ExecResult pick(int o, uint32_t at, uint32_t path);
  planner::ExecResult place(int o, uint32_t at, uint32_t path);
  planner::ExecResult wash(const planner::StepInstance& step, int o);
  planner::ExecResult clean_room(uint32_t room, const char* what);

  const ir::Module& m_;
  planner::Task& task_;
  uint64_t version_ = 0;
  Region workspace_;
  Region obstacle_region_;
  geometry::Box2 bounds_;
  Polygon2 robot_shape_;
  Pose2 home_;
  double slip_ = 0;
  std::vector<Body> bodies_, initial_;
  int held_ = -1;
  double last_slip_ = 0;
  geometry::CollisionScene fixed_;    // obstacles and the workspace boundary
  geometry::CollisionScene movable_;  // the bodies that are down
  std::vector<RegionRec> regions_;    // named regions first, by RegionId
  std::vector<PathRec> paths_;
  std::map<std::pair<int, uint32_t>, uint32_t> path_index_;  // (body, target footprint) -> path
  // (body, target footprint) -> why no path was found, in world version failed_paths_version_
  std::map<std::pair<int, uint32_t>, std::string> failed_paths_;
  uint64_t failed_paths_version_ = 0;
  std::map<std::tuple<int, double, double, double>, uint32_t> footprint_index_;
  std::vector<Executed> executed_;
  std::vector<Done> done_;
  ValueId home_value_ = 0;
  std::string empty_reason_;
  mutable std::map<std::pair<long long, long long>, std::vector<Vec2>> routes_;
  // corridors_blocked per (body, point to the micrometre) in the state of
  // version corridors_version_: parking one body with different regions to
  // avoid prices the same grid points again.
  struct PointKey {
    int o;
    long long x, y;
    bool operator==(const PointKey& k) const { return o == k.o && x == k.x && y == k.y; }
  };
  struct PointKeyHash {
    size_t operator()(const PointKey& k) const {
      return std::hash<long long>()(k.x * 1000003 + k.y) ^ (static_cast<size_t>(k.o) * 0x9E3779B97F4A7C15ull);
    }
  };
  mutable std::unordered_map<PointKey, int, PointKeyHash> corridors_;
  mutable uint64_t corridors_version_ = UINT64_MAX;
  mutable size_t corridors_paths_ = 0;  // paths_.size() when corridors_ was filled
  mutable std::unordered_map<int, std::vector<Corridor>> corridor_lines_;  // by body, as corridors_
  mutable std::map<std::tuple<int, long long, uint32_t>, Region> grown_by_;
  struct GrownPieces {
    Pieces pieces;
    unsigned asked = 0;
  };
  mutable std::map<std::tuple<int, long long, uint32_t>, GrownPieces> grown_pieces_;
  mutable std::map<std::tuple<int, long long, std::vector<uint32_t>>, Region> within_free_;
  // (o, o's orientation, other body, its pose) -> robot_clearance of it
  mutable std::map<std::tuple<int, long long, int, long long, long long, long long>, Region> clearance_of_;
  struct Disc {
    Polygon2 shape;  // empty: the robot has no inscribed disc worth testing
    Region room;     // where it fits in the workspace, clear of the obstacles
    uint64_t version = UINT64_MAX;
    std::map<int, Region> free;  // ignored body -> room clear of the others too, at `version`
  };
  mutable std::unique_ptr<Disc> disc_;
  // Partial observability (geo_look.cc): null and empty when every pose is known.
  std::unique_ptr<Belief> belief_;
  std::vector<BodyBelief> beliefs_;
  std::vector<Pose2> truth_;
  geometry::CollisionScene truth_scene_;
  std::vector<Detection> last_detections_;
  mutable int last_hit_ = -1;
  bool truth_mode_ = false;  // test_true() at work: bodies_ hold the true poses, tests are plain
};

}  // namespace hpn::stdlib
