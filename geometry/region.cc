// Region algebra over CGAL (exact predicates and constructions), converted to
// double at this module's boundary.
#include "geometry/region.h"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_set_2.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/minkowski_sum_2.h>

#include <list>
#include <optional>
#include <queue>

namespace hpn::geometry {
namespace {

using K = CGAL::Exact_predicates_exact_constructions_kernel;
using Point = K::Point_2;
using Polygon = CGAL::Polygon_2<K>;
using PolygonWH = CGAL::Polygon_with_holes_2<K>;
using PolySet = CGAL::Polygon_set_2<K>;

Polygon to_cgal(const Polygon2& p) {
  Polygon out;
  for (const auto& v : p.pts) {
    Point q(v.x(), v.y());
    if (out.size() > 0 && *(out.vertices_end() - 1) == q) continue;
    out.push_back(q);
  }
  if (out.size() > 1 && *out.vertices_begin() == *(out.vertices_end() - 1)) out.erase(out.vertices_end() - 1);
  if (out.size() >= 3 && out.orientation() == CGAL::CLOCKWISE) out.reverse_orientation();
  return out;
}

Polygon2 to_double(const Polygon& p) {
  Polygon2 out;
  for (auto it = p.vertices_begin(); it != p.vertices_end(); ++it) {
    out.pts.emplace_back(CGAL::to_double(it->x()), CGAL::to_double(it->y()));
  }
  return out;
}

bool usable(const Polygon& p) { return p.size() >= 3 && p.is_simple() && p.orientation() != CGAL::COLLINEAR; }

// Triangulation of the rings of a polygon set: faces inside an odd number of rings.
struct FaceInfo {
  int nesting = -1;
};
using Ki = CGAL::Exact_predicates_inexact_constructions_kernel;
using Vb = CGAL::Triangulation_vertex_base_2<Ki>;
using Fbi = CGAL::Triangulation_face_base_with_info_2<FaceInfo, Ki>;
using Fb = CGAL::Constrained_triangulation_face_base_2<Ki, Fbi>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
using CDT = CGAL::Constrained_Delaunay_triangulation_2<Ki, Tds, CGAL::Exact_predicates_tag>;

void mark_domains(CDT& cdt) {
  for (auto f = cdt.all_faces_begin(); f != cdt.all_faces_end(); ++f) f->info().nesting = -1;
  std::queue<std::pair<CDT::Face_handle, int>> border;
  border.push({cdt.infinite_face(), 0});
  while (!border.empty()) {
    auto [start, level] = border.front();
    border.pop();
    if (start->info().nesting != -1) continue;
    std::queue<CDT::Face_handle> q;
    q.push(start);
    while (!q.empty()) {
      CDT::Face_handle f = q.front();
      q.pop();
      if (f->info().nesting != -1) continue;
      f->info().nesting = level;
      for (int i = 0; i < 3; ++i) {
        CDT::Face_handle n = f->neighbor(i);
        if (n->info().nesting != -1) continue;
        if (cdt.is_constrained(CDT::Edge(f, i)))
          border.push({n, level + 1});
        else
          q.push(n);
      }
    }
  }
}

}  // namespace

struct Region::Impl {
  PolySet set;
  // Computed on first use (a region never changes once made) and not copied:
  // a copy is made to be changed.
  mutable std::optional<Box2> bounds;
  mutable std::shared_ptr<const std::vector<Component>> components;
  Impl() = default;
  Impl(const Impl& o) : set(o.set) {}
  Impl& operator=(const Impl&) = delete;
};

Region::Region() : impl_(std::make_shared<Impl>()) {}
Region::Region(std::shared_ptr<const Impl> impl) : impl_(std::move(impl)) {}

Region Region::from_polygon(const Polygon2& p) {
  auto impl = std::make_shared<Impl>();
  Polygon c = to_cgal(p);
  if (usable(c)) impl->set.insert(c);
  return Region(impl);
}

Region Region::from_polygons(const std::vector<Polygon2>& ps) {
  std::vector<Polygon> polys;
  for (const auto& p : ps) {
    Polygon c = to_cgal(p);
    if (usable(c)) polys.push_back(c);
  }
  auto impl = std::make_shared<Impl>();
  if (!polys.empty()) impl->set.join(polys.begin(), polys.end());
  return Region(impl);
}

Region Region::unite(const Region& o) const {
  auto impl = std::make_shared<Impl>(*impl_);
  impl->set.join(o.impl_->set);
  return Region(impl);
}

Region Region::subtract(const Region& o) const {
  auto impl = std::make_shared<Impl>(*impl_);
  impl->set.difference(o.impl_->set);
  return Region(impl);
}

Region Region::intersect(const Region& o) const {
  auto impl = std::make_shared<Impl>(*impl_);
  impl->set.intersection(o.impl_->set);
  return Region(impl);
}

Region Region::minkowski(const Polygon2& shape) const {
  Polygon s = to_cgal(shape);
  auto impl = std::make_shared<Impl>();
  if (!usable(s)) return Region(impl);
  std::vector<PolygonWH> parts;
  impl_->set.polygons_with_holes(std::back_inserter(parts));
  // CGAL's reduced convolution is unsafe on polygons with holes: it has
  // thrown (std::bad_array_new_length) and, under AddressSanitizer, read
  // freed memory. Those go by convex decomposition.
  for (const auto& p : parts) {
    if (p.number_of_holes() > 0) return minkowski_by_decomposition(shape);
  }
  try {
    std::vector<PolygonWH> sums;
    for (const auto& p : parts) sums.push_back(CGAL::minkowski_sum_2(p, s));
    if (!sums.empty()) impl->set.join(sums.begin(), sums.end());
    return Region(impl);
  } catch (const std::exception&) {
    // CGAL's reduced convolution has thrown on some polygons with holes
    // (std::bad_array_new_length).
    return minkowski_by_decomposition(shape);
  }
}

Region Region::minkowski_by_decomposition(const Polygon2& shape) const {
  return Region::from_polygons(minkowski_pieces(shape));
}

std::vector<Polygon2> Region::minkowski_pieces(const Polygon2& shape) const {
  std::vector<Polygon2> pieces;
  std::vector<Polygon2> shape_pieces = convex_pieces(shape);
  for (const auto& t : triangles()) {
    for (const auto& c : shape_pieces) {
      std::vector<Vec2> sums;
      for (const auto& a : t.pts)
        for (const auto& b : c.pts) sums.push_back(a + b);
      pieces.push_back(convex_hull(std::move(sums)));
    }
  }
  return pieces;
}

bool Region::empty() const { return impl_->set.is_empty(); }

double Region::area() const {
  std::vector<PolygonWH> parts;
  impl_->set.polygons_with_holes(std::back_inserter(parts));
  double a = 0;
  for (const auto& p : parts) {
    a += CGAL::to_double(p.outer_boundary().area());
    for (auto h = p.holes_begin(); h != p.holes_end(); ++h) a -= std::fabs(CGAL::to_double(h->area()));
  }
  return a;
}

bool Region::overlaps(const Region& o) const {
  if (empty() || o.empty()) return false;
  Box2 a = bounds(), b = o.bounds();
  if (a.hi.x() <= b.lo.x() || b.hi.x() <= a.lo.x() || a.hi.y() <= b.lo.y() || b.hi.y() <= a.lo.y()) {
    return false;
  }
  PolySet inter = impl_->set;
  inter.intersection(o.impl_->set);  // regularised: touching boundaries leave nothing
  return !inter.is_empty();
}

bool Region::contains(const Region& o) const {
  if (o.empty()) return true;
  PolySet rest = o.impl_->set;
  rest.difference(impl_->set);
  return rest.is_empty();
}

bool Region::contains_point(const Vec2& p) const {
  return impl_->set.oriented_side(Point(p.x(), p.y())) != CGAL::ON_NEGATIVE_SIDE;
}

Box2 Region::bounds() const {
  if (impl_->bounds) return *impl_->bounds;
  std::vector<PolygonWH> parts;
  impl_->set.polygons_with_holes(std::back_inserter(parts));
  Box2 b;
  bool first = true;
  for (const auto& p : parts) {
    CGAL::Bbox_2 bb = p.outer_boundary().bbox();
    Vec2 lo(bb.xmin(), bb.ymin()), hi(bb.xmax(), bb.ymax());
    if (first) {
      b.lo = lo;
      b.hi = hi;
      first = false;
    } else {
      b.extend(lo);
      b.extend(hi);
    }
  }
  impl_->bounds = b;
  return b;
}

const std::vector<Region::Component>& Region::components() const {
  if (impl_->components) return *impl_->components;
  std::vector<PolygonWH> parts;
  impl_->set.polygons_with_holes(std::back_inserter(parts));
  std::vector<Component> out;
  for (const auto& p : parts) {
    Component c;
    c.outer = to_double(p.outer_boundary());
    for (auto h = p.holes_begin(); h != p.holes_end(); ++h) c.holes.push_back(to_double(*h));
    out.push_back(std::move(c));
  }
  impl_->components = std::make_shared<const std::vector<Component>>(std::move(out));
  return *impl_->components;
}

std::vector<Polygon2> Region::triangles() const {
  if (empty()) return {};  // (CGAL's triangulation of nothing has no face to start from)
  CDT cdt;
  for (const auto& c : components()) {
    std::vector<const Polygon2*> rings{&c.outer};
    for (const auto& h : c.holes) rings.push_back(&h);
    for (const Polygon2* r : rings) {
      size_t n = r->pts.size();
      for (size_t i = 0; i < n; ++i) {
        const Vec2& a = r->pts[i];
        const Vec2& b = r->pts[(i + 1) % n];
        cdt.insert_constraint(Ki::Point_2(a.x(), a.y()), Ki::Point_2(b.x(), b.y()));
      }
    }
  }
  mark_domains(cdt);
  std::vector<Polygon2> out;
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
    if (f->info().nesting % 2 != 1) continue;
    Polygon2 t;
    for (int i = 0; i < 3; ++i) t.pts.emplace_back(f->vertex(i)->point().x(), f->vertex(i)->point().y());
    out.push_back(normalised(t));
  }
  return out;
}

Region placements_within(const Region& inside, const Polygon2& shape) {
  if (inside.empty()) return Region();
  Polygon2 mirror = reflected(shape);
  Box2 in = inside.bounds();
  Box2 fb = bounds(shape);
  Vec2 margin = (fb.hi - fb.lo) + Vec2(1, 1);
  Box2 frame{in.lo - margin, in.hi + margin};
  // Points whose shape leaves `inside`: the outside grown by the mirrored shape.
  Region outside = Region::from_polygon(rectangle(frame)).subtract(inside);
  return Region::from_polygon(rectangle(in)).subtract(outside.minkowski(mirror));
}

Region placements(const Region& inside, const Region& blocked, const Polygon2& shape) {
  Region ok = placements_within(inside, shape);
  if (!ok.empty() && !blocked.empty()) ok = ok.subtract(blocked.minkowski(reflected(shape)));
  return ok;
}

}  // namespace hpn::geometry
