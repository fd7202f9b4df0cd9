// Plain polygon and pose algorithms.
#include "geometry/types.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace hpn::geometry {

Eigen::Isometry2d Pose2::transform() const {
  Eigen::Isometry2d t = Eigen::Isometry2d::Identity();
  t.translate(Vec2(x, y));
  t.rotate(theta);
  return t;
}

double wrap_angle(double a) {
  while (a > M_PI) a -= 2 * M_PI;
  while (a <= -M_PI) a += 2 * M_PI;
  return a;
}

Pose2 compose(const Pose2& frame, const Pose2& local) {
  Vec2 p = frame.transform() * Vec2(local.x, local.y);
  return Pose2{p.x(), p.y(), wrap_angle(frame.theta + local.theta)};
}

Pose2 relative(const Pose2& frame, const Pose2& world) {
  Vec2 p = frame.transform().inverse() * Vec2(world.x, world.y);
  return Pose2{p.x(), p.y(), wrap_angle(world.theta - frame.theta)};
}

void Box2::extend(const Vec2& p) {
  lo = lo.cwiseMin(p);
  hi = hi.cwiseMax(p);
}

double signed_area(const Polygon2& p) {
  double a = 0;
  size_t n = p.pts.size();
  for (size_t i = 0; i < n; ++i) {
    const Vec2& u = p.pts[i];
    const Vec2& v = p.pts[(i + 1) % n];
    a += u.x() * v.y() - v.x() * u.y();
  }
  return a / 2;
}

Polygon2 normalised(Polygon2 p) {
  if (signed_area(p) < 0) std::reverse(p.pts.begin(), p.pts.end());
  return p;
}

namespace {
double cross(const Vec2& o, const Vec2& a, const Vec2& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}
}  // namespace

bool is_convex(const Polygon2& p) {
  size_t n = p.pts.size();
  if (n < 3) return false;
  int sign = 0;
  for (size_t i = 0; i < n; ++i) {
    double c = cross(p.pts[i], p.pts[(i + 1) % n], p.pts[(i + 2) % n]);
    if (std::fabs(c) < 1e-12) continue;
    int s = c > 0 ? 1 : -1;
    if (sign != 0 && s != sign) return false;
    sign = s;
  }
  return true;
}

Polygon2 transformed(const Polygon2& p, const Pose2& pose) {
  Eigen::Isometry2d t = pose.transform();
  Polygon2 out;
  out.pts.reserve(p.pts.size());
  for (const auto& v : p.pts) out.pts.push_back(t * v);
  return out;
}

Polygon2 reflected(const Polygon2& p) {
  Polygon2 out;
  for (const auto& v : p.pts) out.pts.push_back(-v);
  return out;  // a half-turn keeps the orientation
}

Box2 bounds(const Polygon2& p) {
  Box2 b{p.pts.empty() ? Vec2(0, 0) : p.pts[0], p.pts.empty() ? Vec2(0, 0) : p.pts[0]};
  for (const auto& v : p.pts) b.extend(v);
  return b;
}

Vec2 centroid(const Polygon2& p) {
  double a = signed_area(p);
  if (std::fabs(a) < 1e-15) {
    Vec2 s(0, 0);
    for (const auto& v : p.pts) s += v;
    return p.pts.empty() ? s : Vec2(s / static_cast<double>(p.pts.size()));
  }
  double cx = 0, cy = 0;
  size_t n = p.pts.size();
  for (size_t i = 0; i < n; ++i) {
    const Vec2& u = p.pts[i];
    const Vec2& v = p.pts[(i + 1) % n];
    double f = u.x() * v.y() - v.x() * u.y();
    cx += (u.x() + v.x()) * f;
    cy += (u.y() + v.y()) * f;
  }
  return Vec2(cx / (6 * a), cy / (6 * a));
}

Polygon2 rectangle(const Box2& b) {
  return Polygon2{{b.lo, Vec2(b.hi.x(), b.lo.y()), b.hi, Vec2(b.lo.x(), b.hi.y())}};
}

std::vector<Polygon2> triangulate(const Polygon2& poly) {
  Polygon2 p = normalised(poly);
  std::vector<Vec2> v = p.pts;
  std::vector<Polygon2> out;
  auto inside = [](const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& q) {
    return cross(a, b, q) >= 0 && cross(b, c, q) >= 0 && cross(c, a, q) >= 0;
  };
  size_t guard = 0;
  while (v.size() > 3 && guard++ < 100000) {
    bool clipped = false;
    size_t n = v.size();
    for (size_t i = 0; i < n; ++i) {
      const Vec2& a = v[(i + n - 1) % n];
      const Vec2& b = v[i];
      const Vec2& c = v[(i + 1) % n];
      if (cross(a, b, c) <= 1e-15) continue;  // reflex or flat
      bool ear = true;
      for (size_t j = 0; j < n && ear; ++j) {
        if (j == i || j == (i + 1) % n || j == (i + n - 1) % n) continue;
        if (inside(a, b, c, v[j])) ear = false;
      }
      if (!ear) continue;
      out.push_back(Polygon2{{a, b, c}});
      v.erase(v.begin() + static_cast<long>(i));
      clipped = true;
      break;
    }
    if (!clipped) break;  // degenerate input: give what we have
  }
  if (v.size() == 3) out.push_back(Polygon2{v});
  return out;
}

namespace {
// Each vertex of a convex polygon (counter-clockwise) with the outward unit
// normals of the edges before and after it, for the offsets below.
struct Corner {
  Vec2 at, n1, n2;
};
std::vector<Corner> corners_of(const Polygon2& p) {
  const size_t n = p.pts.size();
  std::vector<Corner> out;
  for (size_t i = 0; i < n; ++i) {
    const Vec2& a = p.pts[(i + n - 1) % n];
    const Vec2& b = p.pts[i];
    const Vec2& c = p.pts[(i + 1) % n];
    Vec2 d1 = (b - a).normalized(), d2 = (c - b).normalized();
    out.push_back({b, Vec2(d1.y(), -d1.x()), Vec2(d2.y(), -d2.x())});
  }
  return out;
}
}  // namespace

Polygon2 inflate_convex(const Polygon2& poly, double margin) {
  Polygon2 p = normalised(poly);
  if (p.pts.size() < 3 || margin <= 0) return p;
  Polygon2 out;
  for (const Corner& c : corners_of(p)) {
    // Offset the two edges meeting at the vertex and intersect them.
    Vec2 bis = c.n1 + c.n2;
    double k = 1 + c.n1.dot(c.n2);
    out.pts.push_back(k > 1e-9 ? Vec2(c.at + bis * (margin / k)) : Vec2(c.at + c.n1 * margin));
  }
  return out;
}

Polygon2 inflate_rounded(const Polygon2& poly, double margin) {
  Polygon2 p = normalised(poly);
  if (p.pts.size() < 3 || margin <= 0) return p;
  std::vector<Vec2> pts;
  for (const Corner& c : corners_of(p)) {
    // Both edges' offsets end at the vertex moved out along their normals;
    // between them, the point of the arc on the bisector.
    Vec2 mid = c.n1 + c.n2;
    pts.push_back(c.at + c.n1 * margin);
    if (mid.norm() > 1e-9) pts.push_back(c.at + mid.normalized() * margin);
    pts.push_back(c.at + c.n2 * margin);
  }
  return convex_hull(std::move(pts));
}

Polygon2 convex_hull(std::vector<Vec2> pts) {
  std::sort(pts.begin(), pts.end(),
            [](const Vec2& a, const Vec2& b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
  pts.erase(std::unique(pts.begin(), pts.end()), pts.end());
  if (pts.size() < 3) return Polygon2{pts};
  std::vector<Vec2> h(2 * pts.size());
  size_t k = 0;
  for (size_t i = 0; i < pts.size(); ++i) {
    while (k >= 2 && cross(h[k - 2], h[k - 1], pts[i]) <= 0) --k;
    h[k++] = pts[i];
  }
  for (size_t i = pts.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && cross(h[k - 2], h[k - 1], pts[i - 1]) <= 0) --k;
    h[k++] = pts[i - 1];
  }
  h.resize(k - 1);
  return Polygon2{h};
}

std::vector<Polygon2> convex_pieces(const Polygon2& p) {
  if (is_convex(p)) return {normalised(p)};
  return triangulate(p);
}

double convex_separation(const Polygon2& a, const Polygon2& b) {
  double best = -std::numeric_limits<double>::infinity();
  auto along_edges = [&best](const Polygon2& p, const Polygon2& q) {
    for (size_t i = 0, n = p.pts.size(); i < n; ++i) {
      Vec2 e = p.pts[(i + 1) % n] - p.pts[i];
      double len = e.norm();
      if (len <= 0) continue;
      Vec2 out(e.y() / len, -e.x() / len);  // outward for counter-clockwise p
      double gap = std::numeric_limits<double>::infinity();
      for (const Vec2& v : q.pts) gap = std::min(gap, out.dot(v - p.pts[i]));
      best = std::max(best, gap);
    }
  };
  along_edges(a, b);
  along_edges(b, a);
  return best;
}

double path_length(const Path2& p) {
  double len = 0;
  for (size_t i = 1; i < p.poses.size(); ++i) {
    const Pose2& a = p.poses[i - 1];
    const Pose2& b = p.poses[i];
    len += std::hypot(b.x - a.x, b.y - a.y) + std::fabs(wrap_angle(b.theta - a.theta));
  }
  return len;
}

Path2 densify(const Path2& p, double step, double turn) {
  Path2 out;
  if (p.poses.empty()) return out;
  out.poses.push_back(p.poses[0]);
  for (size_t i = 1; i < p.poses.size(); ++i) {
    const Pose2& a = p.poses[i - 1];
    const Pose2& b = p.poses[i];
    double dtheta = wrap_angle(b.theta - a.theta);
    int n = static_cast<int>(
        std::ceil(std::max(std::hypot(b.x - a.x, b.y - a.y) / step, std::fabs(dtheta) / turn)));
    n = std::max(n, 1);
    for (int k = 1; k <= n; ++k) {
      double t = static_cast<double>(k) / n;
      out.poses.push_back(
          Pose2{a.x + t * (b.x - a.x), a.y + t * (b.y - a.y), wrap_angle(a.theta + t * dtheta)});
    }
  }
  return out;
}

double segment_distance(const Vec2& q, const Vec2& a, const Vec2& b) {
  Vec2 d = b - a;
  double len2 = d.squaredNorm();
  double t = len2 > 0 ? std::clamp((q - a).dot(d) / len2, 0.0, 1.0) : 0.0;
  return (q - (a + t * d)).norm();
}

namespace {
// Crossing parity of q against the ring, and q's distance to its nearest edge.
bool ring_inside(const Polygon2& ring, const Vec2& q, double* nearest) {
  bool in = false;
  const auto& v = ring.pts;
  for (size_t i = 0, j = v.size() - 1; i < v.size(); j = i++) {
    Vec2 a = v[i], c = v[j];
    *nearest = std::min(*nearest, segment_distance(q, a, c));
    if ((a.y() > q.y()) != (c.y() > q.y()) &&
        q.x() < (c.x() - a.x()) * (q.y() - a.y()) / (c.y() - a.y()) + a.x()) {
      in = !in;
    }
  }
  return in;
}
}  // namespace

double clearance_inside(const Polygon2& outer, const std::vector<Polygon2>& holes, const Vec2& q) {
  if (outer.pts.size() < 3) return -1;
  double nearest = std::numeric_limits<double>::infinity();
  if (!ring_inside(outer, q, &nearest)) return -1;
  for (const auto& h : holes) {
    if (h.pts.size() >= 3 && ring_inside(h, q, &nearest)) return -1;
  }
  return nearest > 1e-9 ? nearest : -1;
}

}  // namespace hpn::geometry
