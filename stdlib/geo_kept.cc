// What the world keeps between suggester calls, and why it may: Minkowski
// sums of a body's mirrored shape with the obstacles or a region (neither
// ever changes) and their unmerged pieces, the placements inside a space,
// each other body's clearance (the body grown by the shape and by the robot
// standing at its grip) while that body stands still, the free space of
// the robot's inscribed disc per state, which tells when a motion search
// cannot succeed, and the paths that could not be planned in a state.
#include <cmath>

#include "stdlib/geo_blockers.h"
#include "stdlib/geo_cache.h"

namespace hpn::stdlib {

Region GeoCache::robot_clearance(const std::vector<Polygon2>& others, const Polygon2& shape,
                                 const Pose2& robot_at) const {
  constexpr double kClearance = 0.03;  // metres between the robot and a neighbour
  Region bodies = Region::from_polygons(others);
  Polygon2 robot = geometry::transformed(s_.layout.robot_shape, robot_at);
  Region out = bodies.minkowski(geometry::reflected(shape));
  for (const auto& piece : geometry::convex_pieces(robot)) {
    out = out.unite(bodies.minkowski(geometry::reflected(geometry::inflate_convex(piece, kClearance))));
  }
  return out;
}

const Region& GeoCache::grown_by(int o, uint32_t what) {
  return grown_by(o, s_.bodies[static_cast<size_t>(o)].pose.theta, what);
}

const Region& GeoCache::grown_by(int o, double theta, uint32_t what) {
  auto key = std::make_tuple(o, theta_key(theta), what);
  auto it = grown_by_.find(key);
  if (it != grown_by_.end()) return it->second;
  if (what == kObstaclesKey) {
    // The robot at home counts as an obstacle: a body put down there would
    // leave it nowhere to return to.
    Polygon2 home =
        geometry::inflate_convex(geometry::transformed(s_.layout.robot_shape, s_.layout.home), kReachMargin);
    Region blocked = s_.layout.obstacles.unite(Region::from_polygons({home}));
    return grown_by_.emplace(key, blocked.minkowski(geometry::reflected(s_.oriented_shape(o, theta))))
        .first->second;
  }
  const Region& r = s_.regions[what].area;
  return grown_by_.emplace(key, r.minkowski(geometry::reflected(s_.oriented_shape(o, theta)))).first->second;
}

const GeoCache::Pieces& GeoCache::grown_parts(int o, double theta, uint32_t region) {
  auto key = std::make_tuple(o, theta_key(theta), region);
  auto [it, fresh] = grown_pieces_.try_emplace(key);
  GrownPieces& g = it->second;
  // The pieces stay once made: a caller may still hold views of them.
  if (++g.asked > kMergeAfter) return grown_by(o, theta, region).components();
  if (fresh) {
    // Each piece grown by a hair, so that a point on an edge two pieces
    // share (inside their union) is inside one of them.
    constexpr double kSeam = 1e-7;
    for (const auto& p :
         s_.regions[region].area.minkowski_pieces(geometry::reflected(s_.oriented_shape(o, theta)))) {
      g.pieces.push_back(Region::Component{geometry::inflate_convex(p, kSeam), {}});
    }
  }
  return g.pieces;
}

const Region& GeoCache::free_within(int o, const std::vector<uint32_t>* within) {
  return free_within(o, s_.bodies[static_cast<size_t>(o)].pose.theta, within);
}

const Region& GeoCache::free_within(int o, double theta, const std::vector<uint32_t>* within) {
  auto key = std::make_tuple(o, theta_key(theta), within ? *within : std::vector<uint32_t>{});
  auto it = within_free_.find(key);
  if (it != within_free_.end()) return it->second;
  Region space = s_.layout.workspace;
  if (within) {
    Region inside;
    for (uint32_t w : *within) inside = inside.unite(s_.regions[w].area);
    space = inside.intersect(s_.layout.workspace);
  }
  return within_free_.emplace(key, geometry::placements_within(space, s_.oriented_shape(o, theta)))
      .first->second;
}

std::vector<const Region*> GeoCache::others_clearance(int o) {
  return others_clearance(o, s_.bodies[static_cast<size_t>(o)].pose.theta);
}

std::vector<const Region*> GeoCache::others_clearance(int o, double theta) {
  // Per other body where it stands, kept while it stands there: bodies that
  // do not move are not grown again in the next state.
  std::vector<const Region*> out;
  for (size_t p = 0; p < s_.bodies.size(); ++p) {
    if (static_cast<int>(p) == o || !s_.bodies[p].present || s_.bodies[p].held) continue;
    const Pose2& at = s_.bodies[p].pose;
    auto key = std::make_tuple(o, theta_key(theta), static_cast<int>(p), std::llround(at.x * 1e9),
                               std::llround(at.y * 1e9), std::llround(at.theta * 1e9));
    auto it = clearance_of_.find(key);
    if (it == clearance_of_.end()) {
      Pose2 robot_at = s_.grasp_pose(o, Pose2{0, 0, theta});
      it = clearance_of_
               .emplace(key, robot_clearance({s_.body_shape_at(p)}, s_.oriented_shape(o, theta), robot_at))
               .first;
    }
    out.push_back(&it->second);
  }
  return out;
}

bool GeoCache::disc_may_pass(const Vec2& from, const Vec2& to, bool bodies, int ignore) {
  if (!disc_) {
    Disc d;
    d.shape = inscribed_disc(s_.layout.robot_shape);
    if (!d.shape.pts.empty()) d.room = disc_room(s_.layout, d.shape);
    disc_ = std::make_unique<Disc>(std::move(d));
  }
  Disc& d = *disc_;
  if (d.shape.pts.empty()) return true;
  if (d.version != s_.version) {
    d.free.clear();
    d.version = s_.version;
  }
  const Region* free = &d.room;
  if (bodies) {
    auto it = d.free.find(ignore);
    if (it == d.free.end()) {
      // Each convex piece of a body grown by the disc is the hull of their
      // vertex sums: one union and one difference for all the bodies.
      std::vector<Polygon2> grown;
      for (size_t p = 0; p < s_.bodies.size(); ++p) {
        if (static_cast<int>(p) == ignore || !s_.bodies[p].present || s_.bodies[p].held) continue;
        for (Polygon2& g : grown_by_disc(s_.body_shape_at(p), d.shape)) grown.push_back(std::move(g));
      }
      it = d.free.emplace(ignore, grown.empty() ? d.room : d.room.subtract(Region::from_polygons(grown)))
               .first;
    }
    free = &it->second;
  }
  // Which component holds each end; an end on no component's inside (or on
  // an edge) leaves it open.
  int a = component_of(*free, from), b = component_of(*free, to);
  return a < 0 || b < 0 || a == b;
}

void GeoCache::forget() {
  failed_paths_.clear();
  corridors_.clear();
  grown_by_.clear();
  grown_pieces_.clear();
  within_free_.clear();
  clearance_of_.clear();
  disc_.reset();
  carry_.clear();
  carry_room_.clear();
}

long long GeoCache::theta_key(double theta) { return std::llround(geometry::wrap_angle(theta) * 1e9); }

const std::string* GeoCache::failed_path(int o, uint32_t target) {
  // A path that could not be planned in this state is not sought again in it.
  if (failed_paths_version_ != s_.version) {
    failed_paths_.clear();
    failed_paths_version_ = s_.version;
  }
  auto it = failed_paths_.find({o, target});
  return it == failed_paths_.end() ? nullptr : &it->second;
}

void GeoCache::path_failed(int o, uint32_t target, const std::string& why) {
  failed_paths_.emplace(std::make_pair(o, target), why);
}

}  // namespace hpn::stdlib
