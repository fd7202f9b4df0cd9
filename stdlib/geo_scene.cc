// The scene: its arenas of regions and paths, the shapes and footprints of
// its bodies and of the robot carrying one, the plain geometric tests of a
// body at a pose, and the volume a motion sweeps.
#include "stdlib/geo_scene.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace hpn::stdlib {

using planner::Value;
using planner::VKind;

const std::string& Scene::name(int o) const { return m.name(m.problem.objects[static_cast<size_t>(o)].name); }

Polygon2 Scene::body_shape_at(size_t o) const {
  return geometry::transformed(bodies[o].shape, bodies[o].pose);
}

Polygon2 Scene::oriented_shape(int o) const {
  return oriented_shape(o, bodies[static_cast<size_t>(o)].pose.theta);
}

Polygon2 Scene::oriented_shape(int o, double theta) const {
  return geometry::transformed(bodies[static_cast<size_t>(o)].shape, Pose2{0, 0, theta});
}

Region Scene::footprint_region(int o) const {
  const Body& b = bodies[static_cast<size_t>(o)];
  if (!b.present || b.held) return Region();
  return Region::from_polygon(geometry::transformed(b.shape, b.pose));
}

uint32_t Scene::region_handle(Region r) {
  RegionRec rec;
  rec.area = std::move(r);
  regions.push_back(std::move(rec));
  return static_cast<uint32_t>(regions.size() - 1);
}

uint32_t Scene::footprint_handle(int o, const Pose2& pose) {
  auto key = std::make_tuple(o, pose.x, pose.y, pose.theta);
  auto it = footprint_index.find(key);
  if (it != footprint_index.end()) return it->second;
  RegionRec rec;
  rec.area = Region::from_polygon(geometry::transformed(bodies[static_cast<size_t>(o)].shape, pose));
  rec.owner = o;
  rec.pose = pose;
  regions.push_back(std::move(rec));
  uint32_t h = static_cast<uint32_t>(regions.size() - 1);
  footprint_index.emplace(key, h);
  return h;
}

ValueId Scene::region_value(uint32_t handle) {
  if (handle < task.region_values.size()) return task.region_values[handle];
  return task.values.made(VKind::kRegion, handle);
}

ValueId Scene::path_value(uint32_t handle) { return task.values.made(VKind::kPath, handle); }

int Scene::object_of(ValueId v) const {
  const Value& x = task.values.get(v);
  if (x.kind != VKind::kEntity) return -1;
  return static_cast<int>(x.i);
}

uint32_t Scene::region_of(ValueId v) const {
  const Value& x = task.values.get(v);
  if (x.kind != VKind::kRegion) return UINT32_MAX;
  return x.handle < regions.size() ? x.handle : UINT32_MAX;
}

const Region* Scene::region_area(ValueId v) const {
  uint32_t h = region_of(v);
  return h == UINT32_MAX ? nullptr : &regions[h].area;
}

bool Scene::footprint_of(ValueId v, int* body, Pose2* pose) const {
  uint32_t h = region_of(v);
  if (h == UINT32_MAX || regions[h].owner < 0) return false;
  *body = regions[h].owner;
  *pose = regions[h].pose;
  return true;
}

const Path2* Scene::path_of(ValueId v) const {
  const Value& x = task.values.get(v);
  return x.kind == VKind::kPath && x.handle < paths.size() ? &paths[x.handle].path : nullptr;
}

const Region& Scene::grown(const RegionRec& r) const {
  if (!r.grown) r.grown = std::make_unique<Region>(r.area.minkowski(tiny_square(1e-6)));
  return *r.grown;
}

std::string Scene::region_label(uint32_t region) {
  return regions[region].name.empty() ? task.print(region_value(region)) : regions[region].name;
}

const Path2* Scene::known_path_to(size_t q) const {
  const uint32_t* handle = known_path_handle(q);
  return handle ? &paths[*handle].path : nullptr;
}

const uint32_t* Scene::footprint_here(size_t q) const {
  const Pose2& at = bodies[q].pose;
  auto fp = footprint_index.find(std::make_tuple(static_cast<int>(q), at.x, at.y, at.theta));
  return fp == footprint_index.end() ? nullptr : &fp->second;
}

const uint32_t* Scene::known_path_handle(size_t q) const {
  const uint32_t* here = footprint_here(q);
  if (!here) return nullptr;
  auto known = path_index.find({static_cast<int>(q), *here});
  return known == path_index.end() ? nullptr : &known->second;
}

uint32_t* Scene::known_path_handle(size_t q) {
  return const_cast<uint32_t*>(std::as_const(*this).known_path_handle(q));
}

bool Scene::in_region_at(int o, const Pose2& pose, uint32_t region) const {
  const RegionRec& r = regions[region];
  if (r.owner == o && r.pose.x == pose.x && r.pose.y == pose.y && r.pose.theta == pose.theta) return true;
  return grown(r).contains(
      Region::from_polygon(geometry::transformed(bodies[static_cast<size_t>(o)].shape, pose)));
}

bool Scene::overlaps_at(int o, const Pose2& pose, uint32_t region) const {
  const Polygon2 shape = geometry::transformed(bodies[static_cast<size_t>(o)].shape, pose);
  // In doubles first, piece by piece against the region's triangles: a
  // separation or a penetration beyond 1e-9 m decides; only contacts within
  // it ask CGAL (the exact answer, where touching is not overlapping).
  const RegionRec& r = regions[region];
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

Footprint Scene::robot_footprint(int carried, double margin) const {
  if (carried >= 0 && bodies[static_cast<size_t>(carried)].present) {
    const Body& b = bodies[static_cast<size_t>(carried)];
    return carrying_footprint(&b.shape, b.grip, margin);
  }
  return carrying_footprint(nullptr, Pose2{}, margin);
}

Footprint Scene::carrying_footprint(const Polygon2* shape, const Pose2& grip, double margin,
                                    bool rounded) const {
  std::vector<Polygon2> parts;
  auto add = [&](const Polygon2& p) {
    for (const auto& c : geometry::convex_pieces(p))
      parts.push_back(rounded ? geometry::inflate_rounded(c, margin) : geometry::inflate_convex(c, margin));
  };
  add(layout.robot_shape);
  if (shape) add(geometry::transformed(*shape, geometry::relative(grip, Pose2{})));
  return Footprint(parts);
}

geometry::MotionRequest Scene::from_home(const Footprint& footprint, const Pose2& to) const {
  geometry::MotionRequest req;
  req.bounds = layout.bounds;
  req.footprint = footprint;
  req.from = layout.home;
  req.to = to;
  return req;
}

Pose2 Scene::grasp_pose(int o, const Pose2& body_pose) const {
  if (o < 0) return Pose2{body_pose.x, body_pose.y, layout.home.theta};
  return grasp_pose(body_pose, bodies[static_cast<size_t>(o)].grip);
}

Pose2 Scene::grasp_pose(const Pose2& body_pose, const Pose2& grip) {
  Pose2 at = geometry::compose(body_pose, grip);
  at.theta = geometry::wrap_angle(at.theta);
  return at;
}

bool Scene::reachable_pose(const Pose2& pose, const Footprint& fp) const {
  return !layout.fixed.collides(fp, pose);
}

Region Scene::swept(const Path2& path, int carried) const {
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

}  // namespace hpn::stdlib
