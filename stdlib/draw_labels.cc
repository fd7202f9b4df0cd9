// The body labels' places (draw_labels.h).
#include "stdlib/draw_labels.h"

#include <algorithm>
#include <cmath>

namespace hpn::stdlib {

using geometry::Box2;
using geometry::Polygon2;
using geometry::Vec2;

namespace {
constexpr double kCharWidth = 0.62;  // of the font size, for sans-serif text
constexpr int kRings = 8;            // distances tried beside a body

bool meet(const Box2& a, const Box2& b) {
  return a.lo.x() < b.hi.x() && b.lo.x() < a.hi.x() && a.lo.y() < b.hi.y() && b.lo.y() < a.hi.y();
}

// Does the box meet any of the pieces (convex, with their boxes)?
bool meets_any(const Box2& b, const std::vector<std::pair<Polygon2, Box2>>& pieces) {
  const Polygon2 rect = geometry::rectangle(b);
  for (const auto& [p, pb] : pieces) {
    if (meet(b, pb) && geometry::convex_separation(rect, p) < 0) return true;
  }
  return false;
}
}  // namespace

LabelPlacer::LabelPlacer(const Box2& area, const geometry::Region& obstacles, std::vector<Polygon2> bodies,
                         double font)
    : area_(area), bodies_(std::move(bodies)), font_(font) {
  for (const auto& t : obstacles.triangles())
    obstacles_.emplace_back(geometry::normalised(t), geometry::bounds(t));
  for (const auto& b : bodies_) {
    pieces_.emplace_back();
    for (const auto& p : geometry::convex_pieces(b)) pieces_.back().emplace_back(p, geometry::bounds(p));
  }
}

Box2 LabelPlacer::text_box(const Vec2& c, size_t chars) const {
  Vec2 half(0.5 * kCharWidth * font_ * static_cast<double>(std::max<size_t>(chars, 1)), 0.5 * font_);
  return Box2{c - half, c + half};
}

bool LabelPlacer::clear(const Box2& b, size_t own) const {
  if (b.lo.x() < area_.lo.x() || b.lo.y() < area_.lo.y() || b.hi.x() > area_.hi.x() ||
      b.hi.y() > area_.hi.y())
    return false;
  for (size_t j = 0; j < pieces_.size(); ++j) {
    if (j != own && meets_any(b, pieces_[j])) return false;
  }
  if (meets_any(b, obstacles_)) return false;
  return std::none_of(placed_.begin(), placed_.end(), [&](const Box2& p) { return meet(b, p); });
}

bool LabelPlacer::inside(const Box2& b, size_t own) const {
  for (const Vec2& q : {b.lo, b.hi, Vec2(b.lo.x(), b.hi.y()), Vec2(b.hi.x(), b.lo.y())}) {
    if (geometry::clearance_inside(bodies_[own], {}, q) < 0) return false;
  }
  return true;
}

geometry::Vec2 LabelPlacer::place_region(const Polygon2& area, const std::string& text, double font) {
  const Box2 rb = geometry::bounds(area);
  const Vec2 half(0.5 * kCharWidth * font * static_cast<double>(std::max<size_t>(text.size(), 1)),
                  0.5 * font);
  const double pad = 0.3 * font, line = 1.5 * font;
  const double mid = (rb.lo.x() + rb.hi.x()) / 2, top = rb.hi.y() - pad - half.y();
  auto within = [&](const Box2& b) {
    for (const Vec2& q : {b.lo, b.hi, Vec2(b.lo.x(), b.hi.y()), Vec2(b.hi.x(), b.lo.y())}) {
      if (geometry::clearance_inside(area, {}, q) < 0) return false;
    }
    return true;
  };
  const int rows = std::clamp(static_cast<int>((rb.hi.y() - rb.lo.y()) / line), 1, 12);
  const int steps = std::clamp(static_cast<int>((rb.hi.x() - rb.lo.x()) / half.x()), 1, 24);
  for (int r = 0; r < rows; ++r) {
    for (int k = 0; k <= steps; ++k) {
      // 0, +1, -1, +2, -2, ... half a label's width from the centre
      const int n = (k + 1) / 2;
      double off = (k % 2 == 1 ? 1.0 : -1.0) * n * half.x();
      Vec2 at(mid + off, top - r * line);
      Box2 b{at - half, at + half};
      if (!within(b) || !clear(b, SIZE_MAX)) continue;
      placed_.push_back(b);
      return at;
    }
  }
  return Vec2(mid, top);
}

PlacedLabel LabelPlacer::place(size_t i, const std::string& text) {
  PlacedLabel out;
  const Vec2 c = geometry::centroid(bodies_[i]);
  const Box2 body = geometry::bounds(bodies_[i]);
  Box2 b = text_box(c, text.size());
  if (inside(b, i) && clear(b, i)) {
    placed_.push_back(b);
    out.at = c;
    return out;
  }
  // Beside: above, right, below, left, then the diagonals, farther each ring.
  const Vec2 half_text = (b.hi - b.lo) / 2, half_body = (body.hi - body.lo) / 2;
  const Vec2 mid = (body.lo + body.hi) / 2;
  static const double kDirs[8][2] = {{0, 1}, {1, 0}, {0, -1}, {-1, 0}, {1, 1}, {1, -1}, {-1, -1}, {-1, 1}};
  for (int ring = 1; ring <= kRings; ++ring) {
    double gap = 0.6 * font_ * ring;
    for (const auto& d : kDirs) {
      Vec2 at(mid.x() + d[0] * (half_body.x() + half_text.x() + gap),
              mid.y() + d[1] * (half_body.y() + half_text.y() + gap));
      Box2 cand = text_box(at, text.size());
      if (!clear(cand, SIZE_MAX)) continue;
      placed_.push_back(cand);
      out.where = PlacedLabel::Where::kBeside;
      out.at = at;
      // The leader ends on the body's box edge nearest the label.
      out.leader =
          Vec2(std::clamp(at.x(), body.lo.x(), body.hi.x()), std::clamp(at.y(), body.lo.y(), body.hi.y()));
      return out;
    }
  }
  out.where = PlacedLabel::Where::kLegend;
  out.number = ++legend_;
  out.at = c;
  return out;
}

}  // namespace hpn::stdlib
