// Scanline grid tests against polygons with holes.
#include "geometry/grid.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace hpn::geometry {
namespace {

struct Edge {
  Vec2 a, c;  // as clearance_inside walks them: a = v[i], c = v[i - 1]
};

// One ring in one row: the crossings of the horizontal line, sorted.
void crossings(const Polygon2& ring, double y, std::vector<double>* xs) {
  xs->clear();
  const auto& v = ring.pts;
  for (size_t i = 0, j = v.size() - 1; i < v.size(); j = i++) {
    const Vec2& a = v[i];
    const Vec2& c = v[j];
    if ((a.y() > y) != (c.y() > y)) xs->push_back((c.x() - a.x()) * (y - a.y()) / (c.y() - a.y()) + a.x());
  }
  std::sort(xs->begin(), xs->end());
}

// Odd number of crossings strictly right of x: inside, by the even-odd rule.
bool odd_right(const std::vector<double>& xs, double x) {
  return ((xs.end() - std::upper_bound(xs.begin(), xs.end(), x)) & 1) != 0;
}

struct Part {
  const Polygon2* outer;
  std::vector<const Polygon2*> holes;  // those of 3 or more points
  std::vector<Edge> edges;             // of every ring
};

std::vector<Part> parts_of(const std::vector<RingsView>& views) {
  std::vector<Part> parts;
  for (const auto& v : views) {
    if (v.outer->pts.size() < 3) continue;
    Part p{v.outer, {}, {}};
    auto add = [&](const Polygon2& ring) {
      for (size_t i = 0, j = ring.pts.size() - 1; i < ring.pts.size(); j = i++)
        p.edges.push_back({ring.pts[i], ring.pts[j]});
    };
    add(*v.outer);
    for (const auto& h : *v.holes) {
      if (h.pts.size() < 3) continue;
      p.holes.push_back(&h);
      add(h);
    }
    parts.push_back(std::move(p));
  }
  return parts;
}

// One part in one row: its rings' crossings and the edges near the row.
struct RowState {
  std::vector<double> outer_xs;
  std::vector<std::vector<double>> hole_xs;
  std::vector<const Edge*> near;

  void scan(const Part& p, double y, double reach) {
    crossings(*p.outer, y, &outer_xs);
    hole_xs.resize(p.holes.size());
    for (size_t h = 0; h < p.holes.size(); ++h) crossings(*p.holes[h], y, &hole_xs[h]);
    near.clear();
    for (const Edge& e : p.edges) {
      if (y >= std::min(e.a.y(), e.c.y()) - reach && y <= std::max(e.a.y(), e.c.y()) + reach)
        near.push_back(&e);
    }
  }
  bool inside(double x) const {
    if (!odd_right(outer_xs, x)) return false;
    for (const auto& xs : hole_xs) {
      if (odd_right(xs, x)) return false;
    }
    return true;
  }
  // Distance from q to the nearest edge within reach of it (infinity if none).
  double nearest(const Vec2& q, double reach, double sofar) const {
    for (const Edge* e : near) {
      if (q.x() < std::min(e->a.x(), e->c.x()) - reach || q.x() > std::max(e->a.x(), e->c.x()) + reach)
        continue;
      sofar = std::min(sofar, segment_distance(q, e->a, e->c));
    }
    return sofar;
  }
};

}  // namespace

std::vector<GridHit> grid_inside(const std::vector<RingsView>& views,
                                 const std::vector<RingsView>& exclude_views, double x0, double y0,
                                 double x_hi, double y_hi, double spacing, double slack, size_t max_points) {
  std::vector<Part> parts = parts_of(views), exclude = parts_of(exclude_views);
  // An edge farther than `reach` (in x or y) cannot bring a point within
  // slack, nor within 1e-9: only nearer edges are measured.
  const double reach = slack + 1e-9;
  std::vector<GridHit> out;
  std::vector<RowState> rows(parts.size()), ex_rows(exclude.size());
  for (int j = 0;; ++j) {
    double y = y0 + j * spacing;
    if (y > y_hi + 1e-12) break;
    for (size_t k = 0; k < parts.size(); ++k) rows[k].scan(parts[k], y, reach);
    for (size_t k = 0; k < exclude.size(); ++k) ex_rows[k].scan(exclude[k], y, reach);
    for (int i = 0;; ++i) {
      double x = x0 + i * spacing;
      if (x > x_hi + 1e-12) break;
      Vec2 q(x, y);
      bool excluded = false;
      for (const RowState& r : ex_rows) excluded = excluded || r.inside(x);
      if (excluded) continue;
      for (size_t k = 0; k < parts.size(); ++k) {
        if (!rows[k].inside(x)) continue;
        double nearest = rows[k].nearest(q, reach, std::numeric_limits<double>::infinity());
        for (const RowState& r : ex_rows) nearest = r.nearest(q, reach, nearest);
        if (nearest <= 1e-9) continue;  // on an edge: on the boundary, not inside
        out.push_back({q, nearest < slack});
        break;
      }
    }
    if (out.size() > max_points) break;
  }
  return out;
}

}  // namespace hpn::geometry
