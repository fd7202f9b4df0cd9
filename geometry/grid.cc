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
  double y_lo, y_hi;                   // the outer ring's extent in y
};

std::vector<Part> parts_of(const std::vector<RingsView>& views) {
  std::vector<Part> parts;
  for (const auto& v : views) {
    if (v.outer->pts.size() < 3) continue;
    Part p{v.outer, {}, {}, v.outer->pts[0].y(), v.outer->pts[0].y()};
    for (const Vec2& q : v.outer->pts) {
      p.y_lo = std::min(p.y_lo, q.y());
      p.y_hi = std::max(p.y_hi, q.y());
    }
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
  // Per row: the excluded parts the row meets (or comes within reach of),
  // those of them with holes, and the x intervals inside the hole-free
  // ones, merged.
  std::vector<size_t> active, holed;
  std::vector<std::pair<double, double>> spans;
  for (int j = 0;; ++j) {
    double y = y0 + j * spacing;
    if (y > y_hi + 1e-12) break;
    for (size_t k = 0; k < parts.size(); ++k) rows[k].scan(parts[k], y, reach);
    active.clear();
    holed.clear();
    spans.clear();
    for (size_t k = 0; k < exclude.size(); ++k) {
      if (y < exclude[k].y_lo - reach || y > exclude[k].y_hi + reach) continue;
      ex_rows[k].scan(exclude[k], y, reach);
      active.push_back(k);
      if (!exclude[k].holes.empty()) {
        holed.push_back(k);
        continue;
      }
      // Even-odd: inside on [x0, x1), [x2, x3), ... exactly as RowState::inside.
      const auto& xs = ex_rows[k].outer_xs;
      for (size_t c = 0; c + 1 < xs.size(); c += 2) spans.emplace_back(xs[c], xs[c + 1]);
    }
    std::sort(spans.begin(), spans.end());
    size_t merged = 0;
    for (const auto& sp : spans) {
      if (merged > 0 && sp.first <= spans[merged - 1].second) {
        spans[merged - 1].second = std::max(spans[merged - 1].second, sp.second);
      } else {
        spans[merged++] = sp;
      }
    }
    spans.resize(merged);
    size_t next_span = 0;
    auto in_span = [&](double x) {  // x grows along the row
      while (next_span < spans.size() && spans[next_span].second <= x) ++next_span;
      return next_span < spans.size() && spans[next_span].first <= x;
    };
    for (int i = 0;; ++i) {
      double x = x0 + i * spacing;
      if (x > x_hi + 1e-12) break;
      Vec2 q(x, y);
      bool excluded = in_span(x);
      for (size_t k : holed) excluded = excluded || ex_rows[k].inside(x);
      if (excluded) continue;
      for (size_t k = 0; k < parts.size(); ++k) {
        if (!rows[k].inside(x)) continue;
        double nearest = rows[k].nearest(q, reach, std::numeric_limits<double>::infinity());
        for (size_t e : active) nearest = ex_rows[e].nearest(q, reach, nearest);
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
