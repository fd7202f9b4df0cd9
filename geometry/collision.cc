// FCL-backed collision checking of 2-D polygons as thin convex prisms.
#include "geometry/collision.h"

#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

namespace hpn::geometry {
namespace {

constexpr double kHalfHeight = 1.0;

std::shared_ptr<fcl::CollisionGeometryd> prism(const Polygon2& convex) {
  Polygon2 p = normalised(convex);
  int n = static_cast<int>(p.pts.size());
  auto verts = std::make_shared<std::vector<fcl::Vector3d>>();
  for (const auto& v : p.pts) verts->emplace_back(v.x(), v.y(), -kHalfHeight);
  for (const auto& v : p.pts) verts->emplace_back(v.x(), v.y(), kHalfHeight);
  auto faces = std::make_shared<std::vector<int>>();
  faces->push_back(n);  // top, counter-clockwise seen from +z
  for (int i = 0; i < n; ++i) faces->push_back(n + i);
  faces->push_back(n);  // bottom, counter-clockwise seen from -z
  for (int i = n - 1; i >= 0; --i) faces->push_back(i);
  for (int i = 0; i < n; ++i) {  // sides
    int j = (i + 1) % n;
    faces->insert(faces->end(), {4, i, j, n + j, n + i});
  }
  return std::make_shared<fcl::Convexd>(verts, n + 2, faces);
}

fcl::Transform3d transform_of(const Pose2& pose) {
  fcl::Transform3d t = fcl::Transform3d::Identity();
  t.translate(fcl::Vector3d(pose.x, pose.y, 0));
  t.rotate(Eigen::AngleAxisd(pose.theta, fcl::Vector3d::UnitZ()));
  return t;
}

struct Piece {
  int owner;
  Box2 box;
  std::shared_ptr<fcl::CollisionObjectd> object;
};

bool boxes_meet(const Box2& a, const Box2& b) {
  return a.lo.x() < b.hi.x() && b.lo.x() < a.hi.x() && a.lo.y() < b.hi.y() && b.lo.y() < a.hi.y();
}

}  // namespace

struct Footprint::Impl {
  std::vector<Polygon2> pieces;
  std::vector<std::shared_ptr<fcl::CollisionGeometryd>> shapes;
};

Footprint::Footprint() : impl_(std::make_shared<Impl>()) {}
Footprint::Footprint(const std::vector<Polygon2>& parts) {
  auto impl = std::make_shared<Impl>();
  for (const auto& p : parts) {
    for (auto& c : convex_pieces(p)) {
      impl->shapes.push_back(prism(c));
      impl->pieces.push_back(std::move(c));
    }
  }
  impl_ = impl;
}
Footprint::~Footprint() = default;
Footprint::Footprint(const Footprint&) = default;
Footprint& Footprint::operator=(const Footprint&) = default;
const std::vector<Polygon2>& Footprint::pieces() const { return impl_->pieces; }

std::vector<Polygon2> Footprint::at(const Pose2& pose) const {
  std::vector<Polygon2> out;
  for (const auto& p : impl_->pieces) out.push_back(transformed(p, pose));
  return out;
}

struct CollisionScene::Impl {
  std::vector<Piece> pieces;  // in insertion order, which decides the owner reported
  // An index over the pieces' boxes, rebuilt after a change: the narrow ones
  // sorted by their left edge (a query looks only at those starting within
  // the widest narrow box of it), the wide ones (the workspace's walls)
  // always looked at.
  bool dirty = true;
  std::vector<uint32_t> by_left, wide;
  std::vector<double> lefts;
  double max_width = 0;
  std::vector<uint32_t> hits;  // scratch

  void index() {
    if (!dirty) return;
    dirty = false;
    by_left.clear();
    wide.clear();
    lefts.clear();
    max_width = 0;
    for (uint32_t i = 0; i < pieces.size(); ++i) {
      double w = pieces[i].box.hi.x() - pieces[i].box.lo.x();
      if (w > 2.0) {
        wide.push_back(i);
      } else {
        by_left.push_back(i);
        max_width = std::max(max_width, w);
      }
    }
    std::sort(by_left.begin(), by_left.end(), [&](uint32_t a, uint32_t b) {
      return pieces[a].box.lo.x() < pieces[b].box.lo.x() ||
             (pieces[a].box.lo.x() == pieces[b].box.lo.x() && a < b);
    });
    for (uint32_t i : by_left) lefts.push_back(pieces[i].box.lo.x());
  }
  // The pieces whose boxes meet `box`, in insertion order.
  const std::vector<uint32_t>& meeting(const Box2& box) {
    index();
    hits.clear();
    for (uint32_t i : wide) {
      if (boxes_meet(box, pieces[i].box)) hits.push_back(i);
    }
    auto from = std::lower_bound(lefts.begin(), lefts.end(), box.lo.x() - max_width);
    for (auto it = from; it != lefts.end() && *it < box.hi.x(); ++it) {
      uint32_t i = by_left[static_cast<size_t>(it - lefts.begin())];
      if (boxes_meet(box, pieces[i].box)) hits.push_back(i);
    }
    std::sort(hits.begin(), hits.end());
    return hits;
  }
};

CollisionScene::CollisionScene() : impl_(std::make_unique<Impl>()) {}
CollisionScene::~CollisionScene() = default;

void CollisionScene::add(int id, const Polygon2& polygon) {
  for (const auto& c : convex_pieces(polygon)) {
    auto obj = std::make_shared<fcl::CollisionObjectd>(prism(c), fcl::Transform3d::Identity());
    obj->computeAABB();
    impl_->pieces.push_back(Piece{id, bounds(c), obj});
  }
  impl_->dirty = true;
}

void CollisionScene::remove(int id) {
  auto& v = impl_->pieces;
  v.erase(std::remove_if(v.begin(), v.end(), [&](const Piece& p) { return p.owner == id; }), v.end());
  impl_->dirty = true;
}

size_t CollisionScene::size() const { return impl_->pieces.size(); }

int CollisionScene::first_collision(const Footprint& fp, const Pose2& pose,
                                    const std::vector<int>& ignore) const {
  // libccd: GST_INDEP detects the contact but reports wrong penetration
  // depths for Convex shapes (measured -0.2 for a true 0.3).
  fcl::CollisionRequestd req;
  req.gjk_solver_type = fcl::GST_LIBCCD;
  req.enable_contact = true;
  req.num_max_contacts = 1;
  const double c = std::cos(pose.theta), s = std::sin(pose.theta);
  fcl::Transform3d tf = fcl::Transform3d::Identity();
  tf.linear() << c, -s, 0, s, c, 0, 0, 0, 1;
  tf.translation() = fcl::Vector3d(pose.x, pose.y, 0);
  for (size_t k = 0; k < fp.impl_->shapes.size(); ++k) {
    // The piece's box at the pose, without building the moved polygon; the
    // FCL object only once some fixed piece's box meets it.
    Box2 box{Vec2(1e300, 1e300), Vec2(-1e300, -1e300)};
    for (const Vec2& v : fp.impl_->pieces[k].pts)
      box.extend(Vec2(c * v.x() - s * v.y() + pose.x, s * v.x() + c * v.y() + pose.y));
    std::optional<fcl::CollisionObjectd> moving;
    for (uint32_t i : impl_->meeting(box)) {
      const Piece& p = impl_->pieces[i];
      if (std::find(ignore.begin(), ignore.end(), p.owner) != ignore.end()) continue;
      if (!moving) {
        moving.emplace(fp.impl_->shapes[k], tf);
        moving->computeAABB();
      }
      fcl::CollisionResultd res;
      if (fcl::collide(&*moving, p.object.get(), req, res) > 0) {
        // Touching along an edge is not a collision: ask for real penetration.
        double depth = res.getContact(0).penetration_depth;
        if (depth > 1e-9 || depth != depth) return p.owner;
      }
    }
  }
  return -1;
}

bool CollisionScene::collides(const Footprint& fp, const Pose2& pose, const std::vector<int>& ignore) const {
  return first_collision(fp, pose, ignore) >= 0;
}

std::vector<int> CollisionScene::collisions(const Footprint& fp, const Pose2& pose,
                                            std::vector<int> ignore) const {
  std::vector<int> out;
  for (int hit; (hit = first_collision(fp, pose, ignore)) >= 0;) {
    out.push_back(hit);
    ignore.push_back(hit);
  }
  return out;
}

double CollisionScene::distance(const Footprint& fp, const Pose2& pose,
                                const std::vector<int>& ignore) const {
  fcl::DistanceRequestd req;
  req.gjk_solver_type = fcl::GST_INDEP;
  double best = std::numeric_limits<double>::infinity();
  fcl::Transform3d tf = transform_of(pose);
  for (size_t k = 0; k < fp.impl_->shapes.size(); ++k) {
    fcl::CollisionObjectd moving(fp.impl_->shapes[k], tf);
    moving.computeAABB();
    for (const auto& p : impl_->pieces) {
      if (std::find(ignore.begin(), ignore.end(), p.owner) != ignore.end()) continue;
      fcl::DistanceResultd res;
      fcl::distance(&moving, p.object.get(), req, res);
      best = std::min(best, std::max(0.0, res.min_distance));
    }
  }
  return best;
}

}  // namespace hpn::geometry
