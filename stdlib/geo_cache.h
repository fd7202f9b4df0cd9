// What the geometric world keeps between suggester calls (geo_kept.cc,
// geo_routes.cc, geo_carry.cc), each entry with what makes it valid:
// Minkowski sums of a body's mirrored shape with the obstacles or a region
// (neither ever changes) and their unmerged pieces, the placements inside a
// space, each other body's clearance while that body stands still, the
// free space of the robot's inscribed disc, the corridors a parked body
// would block and where the robot carrying a body surely gets from home
// (all three per scene version), the bare robot's routes from home (the
// fixed obstacles never move), and the paths that could not be planned in
// this version. It reads the scene and never changes it.
#pragma once
#include <cmath>
#include <map>
#include <memory>
#include <string>
#include <tuple>
#include <unordered_map>
#include <utility>
#include <vector>

#include "stdlib/geo_scene.h"

namespace hpn::stdlib {

class GeoCache {
 public:
  explicit GeoCache(const Scene& scene) : s_(scene) {}

  using Pieces = std::vector<Region::Component>;
  // The key of the obstacles in grown_by (a region's is its handle): the
  // fixed obstacles and the robot standing at home.
  static constexpr uint32_t kObstaclesKey = UINT32_MAX;
  // The region `what` (or the obstacles) grown by body o's mirrored shape,
  // at o's current orientation or at `theta`.
  const Region& grown_by(int o, uint32_t what);
  const Region& grown_by(int o, double theta, uint32_t what);
  // grown_by of a region as parts to test points against (the regions to
  // avoid in parking and placements): its convex pieces, unmerged
  // (Region::minkowski_pieces), for the first kMergeAfter asks, then the
  // components of the merged sum. Merging costs a CGAL union, which a sum
  // asked for a few times (hierarchical planning in clutter) does not repay
  // and one asked for again and again (a long flat search) does.
  static constexpr unsigned kMergeAfter = 16;
  const Pieces& grown_parts(int o, double theta, uint32_t region);
  // The placements of o inside the workspace, or inside the union of `within`.
  const Region& free_within(int o, const std::vector<uint32_t>* within);
  const Region& free_within(int o, double theta, const std::vector<uint32_t>* within);
  // robot_clearance of each other body that is down, where it is now.
  std::vector<const Region*> others_clearance(int o);
  std::vector<const Region*> others_clearance(int o, double theta);
  // Can the robot's inscribed disc get from `from` to `to` (reference
  // points) past the fixed obstacles, and past the bodies that are down
  // except `ignore` when `bodies`? False only when certainly not: whatever
  // the robot carries and however it turns, it covers that disc.
  bool disc_may_pass(const Vec2& from, const Vec2& to, bool bodies, int ignore);
  // A collision-free route for the bare robot from home to `target` (the
  // straight line when there is none), planned once and kept.
  const std::vector<Vec2>& route_to(const Vec2& target);
  // How many likely future routes (home to each named region and to each
  // other body) a body parked at p would stand in.
  int corridors_blocked(int o, const Vec2& p);
  // Can the robot carry body o at orientation theta from home to p (the
  // body's centre) by translation alone, clear of the workspace's edges,
  // the fixed obstacles and the other bodies' clearance (geo_carry.cc)?
  // True is certain (a path exists); false is not (turning may pass).
  bool carry_reaches(int o, double theta, const Vec2& p);
  // Why no path for body o to a target footprint was found in this version
  // (null: none was sought, or one was found); and to remember one.
  const std::string* failed_path(int o, uint32_t target);
  void path_failed(int o, uint32_t target, const std::string& why);
  void forget_failed_paths() { failed_paths_.clear(); }
  // Forgets everything kept (for benchmarks).
  void forget();

 private:
  // Centres where a body of `shape`, with the robot standing at `robot_at`
  // from its centre to grasp it, would meet one of `others` (in world
  // coordinates).
  Region robot_clearance(const std::vector<Polygon2>& others, const Polygon2& shape,
                         const Pose2& robot_at) const;
  // The routes and paths corridors_blocked tests for body o, with how near
  // a point must be to stand in each, and their boxes grown by that.
  struct Corridor {
    std::vector<Vec2> line;
    double width;
    geometry::Box2 box;
  };
  std::vector<Corridor> corridor_lines(int o);
  static long long theta_key(double theta);

  const Scene& s_;
  std::map<std::pair<long long, long long>, std::vector<Vec2>> routes_;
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
  std::unordered_map<PointKey, int, PointKeyHash> corridors_;
  uint64_t corridors_version_ = UINT64_MAX;
  size_t corridors_paths_ = 0;                                     // paths.size() when corridors_ was filled
  std::unordered_map<int, std::vector<Corridor>> corridor_lines_;  // by body, as corridors_
  std::map<std::tuple<int, long long, uint32_t>, Region> grown_by_;
  struct GrownPieces {
    Pieces pieces;
    unsigned asked = 0;
  };
  std::map<std::tuple<int, long long, uint32_t>, GrownPieces> grown_pieces_;
  std::map<std::tuple<int, long long, std::vector<uint32_t>>, Region> within_free_;
  // (o, o's orientation, other body, its pose) -> robot_clearance of it
  std::map<std::tuple<int, long long, int, long long, long long, long long>, Region> clearance_of_;
  struct Disc {
    Polygon2 shape;  // empty: the robot has no inscribed disc worth testing
    Region room;     // where it fits in the workspace, clear of the obstacles
    uint64_t version = UINT64_MAX;
    std::map<int, Region> free;  // ignored body -> room clear of the others too, at `version`
  };
  std::unique_ptr<Disc> disc_;
  // Where body o at theta fits with the robot at its grip, clear of the
  // workspace's edges and the fixed obstacles (for carry_reaches).
  const Region& carry_room(int o, double theta);
  std::map<std::pair<int, long long>, Region> carry_room_;  // (body, orientation)
  // carry_reaches' grid: the points (x0 + i h, y0 + j h), row by row, home's reaches.
  struct CarryGrid {
    double x0 = 0, y0 = 0, h = 1;
    int nx = 0, ny = 0;
    std::vector<char> reached;
    size_t index(const Vec2& p) const {  // of the grid point nearest p inside the grid (none: past the end)
      long ix = std::lround((p.x() - x0) / h), iy = std::lround((p.y() - y0) / h);
      return inside(static_cast<int>(ix), static_cast<int>(iy))
                 ? cell(static_cast<int>(ix), static_cast<int>(iy))
                 : reached.size();
    }
    size_t cell(int ix, int iy) const {
      return static_cast<size_t>(iy) * static_cast<size_t>(nx) + static_cast<size_t>(ix);
    }
    bool inside(int ix, int iy) const { return ix >= 0 && iy >= 0 && ix < nx && iy < ny; }
    Vec2 point(size_t i) const {
      const size_t row = i / static_cast<size_t>(nx), col = i % static_cast<size_t>(nx);
      return {x0 + h * static_cast<double>(col), y0 + h * static_cast<double>(row)};
    }
  };
  CarryGrid carry_grid(int o, double theta);
  std::map<std::pair<int, long long>, CarryGrid> carry_;  // (body, orientation), at carry_version_
  uint64_t carry_version_ = UINT64_MAX;
  // (body, target footprint) -> why no path was found, in version failed_paths_version_
  std::map<std::pair<int, uint32_t>, std::string> failed_paths_;
  uint64_t failed_paths_version_ = 0;
};

}  // namespace hpn::stdlib
