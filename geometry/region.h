// Regions: finite unions of polygons with holes, with exact boolean algebra,
// containment, interior overlap, Minkowski sums and free placements. Backed
// by CGAL's Polygon_set_2 over the exact-constructions kernel (pimpl: CGAL is
// included by region.cc alone, so nothing else pays its compile time).
// Values are immutable and cheap to copy (shared).
#pragma once
#include <memory>
#include <vector>

#include "geometry/types.h"

namespace hpn::geometry {

class Region {
 public:
  Region();  // empty
  static Region from_polygon(const Polygon2& p);
  static Region from_polygons(const std::vector<Polygon2>& ps);  // their union

  Region unite(const Region& o) const;
  Region subtract(const Region& o) const;
  Region intersect(const Region& o) const;
  // this ⊕ shape (the shape given around the origin).
  Region minkowski(const Polygon2& shape) const;
  // The same by convex decomposition (the sum of two convex polygons is the
  // hull of their vertex sums): the fallback when CGAL's convolution throws.
  Region minkowski_by_decomposition(const Polygon2& shape) const;
  // The convex pieces whose union is this ⊕ shape, not merged: what a caller
  // that only tests points against the sum needs, without the cost of the
  // union (most of a parking suggester's time in clutter).
  std::vector<Polygon2> minkowski_pieces(const Polygon2& shape) const;

  bool empty() const;
  double area() const;
  bool overlaps(const Region& o) const;      // interiors meet
  bool contains(const Region& o) const;      // o ⊆ this
  bool contains_point(const Vec2& p) const;  // boundary included
  Box2 bounds() const;                       // kept

  struct Component {
    Polygon2 outer;
    std::vector<Polygon2> holes;
  };
  const std::vector<Component>& components() const;  // in double coordinates, kept
  std::vector<Polygon2> triangles() const;           // a triangulation, for collision checking

 private:
  struct Impl;
  explicit Region(std::shared_ptr<const Impl> impl);
  std::shared_ptr<const Impl> impl_;
};

// Reference points p at which `shape + p` lies inside `inside` and its
// interior meets no interior of `blocked`.
Region placements(const Region& inside, const Region& blocked, const Polygon2& shape);
// The same with nothing blocked: where `shape + p` lies inside `inside`.
// placements(i, b, s) is placements_within(i, s) minus b ⊕ -s, so a caller
// that meets the same pieces of b often can keep their sums.
Region placements_within(const Region& inside, const Polygon2& shape);

}  // namespace hpn::geometry
