// Where a body can go: candidate points of a free region (a grid, or, for a
// region too thin for any grid, points taken from its own shape), the
// orientations a body is tried at, its placements at one orientation inside
// an area, and the sentence an explanation quotes when there are none.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "geometry/grid.h"
#include "stdlib/geo_suggesters.h"

namespace hpn::stdlib {

namespace {

// Points of a thin polygon, from its shape: its centroid, points along its
// diameter (the farthest pair of vertices) `spacing` apart, and the midpoint
// of each vertex with the nearest vertex not beside it. A degenerate fit
// widened by the boundary tolerance is a strip about a segment (or a point):
// the midpoints across it and the points along its diameter lie inside.
std::vector<Vec2> thin_points(const Polygon2& ring, double spacing) {
  std::vector<Vec2> out{geometry::centroid(ring)};
  const auto& v = ring.pts;
  size_t n = std::min<size_t>(v.size(), 256);
  if (n < 2) return out;
  size_t ia = 0, ib = 1;
  double best = -1;
  for (size_t i = 0; i < n; ++i) {
    for (size_t j = i + 1; j < n; ++j) {
      double d = (v[i] - v[j]).squaredNorm();
      if (d > best) best = d, ia = i, ib = j;
    }
  }
  Vec2 a = v[ia], b = v[ib];
  double len = (b - a).norm();
  size_t steps = std::min<size_t>(64, static_cast<size_t>(len / std::max(spacing, 1e-3)) + 1);
  for (size_t k = 0; k <= steps; ++k) {
    double t = std::clamp(static_cast<double>(k) / static_cast<double>(steps), 1e-3, 1 - 1e-3);
    out.push_back(a + t * (b - a));
  }
  for (size_t i = 0; i < n; ++i) {
    size_t near = i;
    double d = 1e300;
    for (size_t j = 0; j < n; ++j) {
      if (j == i || j == (i + 1) % n || (j + 1) % n == i) continue;
      double e = (v[i] - v[j]).squaredNorm();
      if (e < d) d = e, near = j;
    }
    if (near != i) out.push_back((v[i] + v[near]) / 2);
  }
  return out;
}

// Edge directions of a ring with their lengths.
std::vector<std::pair<double, double>> edges(const Polygon2& ring) {
  std::vector<std::pair<double, double>> out;
  for (size_t i = 0; i < ring.pts.size(); ++i) {
    Vec2 d = ring.pts[(i + 1) % ring.pts.size()] - ring.pts[i];
    if (d.norm() > 1e-6) out.emplace_back(std::atan2(d.y(), d.x()), d.norm());
  }
  return out;
}

double angle_gap(double a, double b) { return std::fabs(geometry::wrap_angle(a - b)); }

}  // namespace

std::vector<Vec2> Suggesters::pick_points(const Region& free, const Vec2& near, double spacing, size_t count,
                                          const Footprint& carrying) {
  return pick_points(
      free, [&](const Vec2& p) { return (p - near).squaredNorm(); }, spacing, count, carrying);
}

std::vector<Vec2> Suggesters::pick_points(const Region& free, const std::function<double(const Vec2&)>& cost,
                                          double spacing, size_t count, const Footprint& carrying) {
  return pick_points(free, Excluded{}, cost, spacing, count, carrying, Pose2{0, 0, s_.layout.home.theta});
}

std::vector<Vec2> Suggesters::pick_points(const Region& free, const Excluded& exclude,
                                          const std::function<double(const Vec2&)>& cost, double spacing,
                                          size_t count, const Footprint& carrying, const Pose2& robot_at) {
  std::vector<Vec2> out;
  if (free.empty() || count == 0) return out;
  geometry::Box2 b = free.bounds();
  // At most about 40,000 grid points, whatever the region's size.
  double cells = (b.hi.x() - b.lo.x()) * (b.hi.y() - b.lo.y()) / (spacing * spacing);
  if (cells > 40000) spacing *= std::sqrt(cells / 40000);
  // Grid points are tested against the polygons in doubles, a row at a time
  // (CGAL's exact point location per point was most of a suggester's time,
  // and so was computing `free` minus the excluded regions: points are
  // tested against those instead). Points at least kSlack inside come
  // first: a body put there stays in its region and clear of its
  // neighbours when it slips a little (--slip).
  constexpr double kSlack = 0.06;
  std::vector<geometry::RingsView> views, excluded;
  for (const auto& part : free.components()) views.push_back({&part.outer, &part.holes});
  for (const Region* e : exclude.regions) {
    for (const auto& part : e->components()) excluded.push_back({&part.outer, &part.holes});
  }
  for (uint32_t a : exclude.avoid) {
    for (const auto& part : cache_.grown_parts(exclude.body, exclude.theta, a)) {
      excluded.push_back({&part.outer, &part.holes});
    }
  }
  double x0 = std::ceil(b.lo.x() / spacing) * spacing, y0 = std::ceil(b.lo.y() / spacing) * spacing;
  std::vector<Vec2> cands;
  std::vector<bool> snug;  // closer than kSlack to the free region's edge
  for (const auto& hit :
       geometry::grid_inside(views, excluded, x0, y0, b.hi.x(), b.hi.y(), spacing, kSlack, 40000)) {
    cands.push_back(hit.p);
    snug.push_back(hit.snug);
  }
  auto choose = [&]() {
    std::vector<std::pair<double, size_t>> order;
    for (size_t i = 0; i < cands.size(); ++i) order.emplace_back(cost(cands[i]), i);
    std::stable_sort(order.begin(), order.end(), [&](const auto& x, const auto& y) {
      if (snug[x.second] != snug[y.second]) return !snug[x.second];
      if (x.first != y.first) return x.first < y.first;
      const Vec2& p = cands[x.second];
      const Vec2& q = cands[y.second];
      return p.y() < q.y() || (p.y() == q.y() && p.x() < q.x());
    });
    double separation = std::max(spacing * 3, 0.3);
    for (const auto& [c, i] : order) {
      const Vec2& p = cands[i];
      bool apart = true;
      for (const Vec2& q : out) apart = apart && (p - q).norm() >= separation;
      if (!apart) continue;
      if (!s_.reachable_pose(Pose2{p.x() + robot_at.x, p.y() + robot_at.y, robot_at.theta}, carrying))
        continue;
      out.push_back(p);
      if (out.size() >= count) break;
    }
  };
  choose();
  if (out.empty()) {
    // A free region thinner than the grid, or whose grid points all leave
    // the robot no room: points from its own shape, each checked exactly
    // (boundary included) against free minus the excluded.
    Region rest = free;
    for (const Region* e : exclude.regions) rest = rest.subtract(*e);
    for (uint32_t a : exclude.avoid) rest = rest.subtract(cache_.grown_by(exclude.body, exclude.theta, a));
    cands.clear();
    for (const auto& c : rest.components()) {
      for (const Vec2& p : thin_points(c.outer, spacing)) cands.push_back(p);
    }
    cands.erase(
        std::remove_if(cands.begin(), cands.end(), [&](const Vec2& p) { return !rest.contains_point(p); }),
        cands.end());
    snug.assign(cands.size(), true);
    choose();
  }
  return out;
}

std::vector<double> Suggesters::orientations(int o, const Region& area) const {
  constexpr size_t kMost = 16;
  const Body& b = s_.bodies[static_cast<size_t>(o)];
  double now = geometry::wrap_angle(b.pose.theta);
  std::vector<double> out{now};
  auto add = [&](double t) {
    t = geometry::wrap_angle(t);
    for (double u : out) {
      if (angle_gap(t, u) < 1e-9) return;
    }
    if (out.size() < kMost) out.push_back(t);
  };
  // Turns that lay a body edge along an area edge, modulo a quarter turn,
  // weighed by the two edges' lengths (long edges first), each then at its
  // four quarter turns, the smallest turn from now first.
  std::vector<std::pair<double, double>> bases;  // (turn in [0, pi/2), weight)
  for (const auto& c : area.components()) {
    for (const auto& [alpha, la] : edges(c.outer)) {
      for (const auto& [beta, lb] : edges(b.shape)) {
        double t = std::fmod(alpha - beta, M_PI / 2);
        if (t < 0) t += M_PI / 2;
        if (t > M_PI / 2 - 1e-9) t = 0;
        bool merged = false;
        for (auto& [u, w] : bases) {
          if (std::fabs(u - t) < 1e-9) {
            w += la * lb;
            merged = true;
            break;
          }
        }
        if (!merged) bases.emplace_back(t, la * lb);
      }
    }
  }
  std::stable_sort(bases.begin(), bases.end(), [](const auto& x, const auto& y) {
    return x.second > y.second || (x.second == y.second && x.first < y.first);
  });
  for (const auto& [t, w] : bases) {
    std::vector<double> turns;
    turns.reserve(turns.size() + 4);
    for (int k = 0; k < 4; ++k) turns.push_back(geometry::wrap_angle(t + k * M_PI / 2));
    std::stable_sort(turns.begin(), turns.end(), [&](double x, double y) {
      double gx = angle_gap(x, now), gy = angle_gap(y, now);
      return gx < gy || (gx == gy && x < y);
    });
    for (double u : turns) add(u);
  }
  for (int k = 1; k < 4; ++k) add(now + k * M_PI / 2);
  return out;
}

Suggesters::Found Suggesters::placements_at(int o, double theta, const Region& inside,
                                            const std::vector<uint32_t>& avoid, bool parking, size_t count,
                                            const std::function<double(const Vec2&)>& cost, double spacing) {
  Found f;
  Polygon2 shape = s_.oriented_shape(o, theta);
  Region within = geometry::placements_within(inside, shape);
  if (within.empty()) return f;
  f.stage = 1;
  Footprint carrying = s_.robot_footprint(o, kReachMargin);
  Pose2 robot_at = s_.grasp_pose(o, Pose2{0, 0, theta});
  std::vector<Vec2> pts;
  if (parking) {
    // Everything blocked is tested point by point, never subtracted.
    Excluded blocked{cache_.others_clearance(o, theta), o, theta, avoid};
    blocked.regions.insert(blocked.regions.begin(), &cache_.grown_by(o, theta, GeoCache::kObstaclesKey));
    pts = pick_points(within, blocked, cost, spacing, count, carrying, robot_at);
    if (pts.empty() &&
        pick_points(within, Excluded{{&cache_.grown_by(o, theta, GeoCache::kObstaclesKey)}, -1, 0, {}}, cost,
                    spacing, 1, carrying, robot_at)
            .empty()) {
      f.stage = within.subtract(cache_.grown_by(o, theta, GeoCache::kObstaclesKey)).empty() ? 1 : 2;
    } else {
      f.stage = 3;
    }
  } else {
    Region fixed_free = within;
    fixed_free = within.subtract(cache_.grown_by(o, theta, GeoCache::kObstaclesKey));
    if (fixed_free.empty()) return f;
    f.stage = 2;
    // Clear placements leave room for the robot too: it stands at its grip
    // to put it down, and to pick it up again. The regions to avoid are
    // avoided by both kinds.
    Excluded avoided{{}, o, theta, avoid};
    Excluded clear_of{cache_.others_clearance(o, theta), o, theta, avoid};
    pts = pick_points(fixed_free, clear_of, cost, spacing, count, carrying, robot_at);
    f.clear = pts.size();
    if (pts.size() < count) {
      for (const Vec2& p : pick_points(fixed_free, avoided, cost, spacing, count, carrying, robot_at)) {
        bool dup = false;
        for (const Vec2& q : pts) dup = dup || (p - q).norm() < 1e-9;
        if (!dup && pts.size() < count + 1) pts.push_back(p);
      }
    }
    if (!pts.empty()) f.stage = 3;
  }
  for (const Vec2& p : pts) f.poses.push_back(Pose2{p.x(), p.y(), theta});
  return f;
}

std::string Suggesters::no_fit_reason(int o, const std::string& where, int stage, size_t tried) const {
  const Body& b = s_.bodies[static_cast<size_t>(o)];
  geometry::Box2 box = geometry::bounds(b.shape);
  char size[64];
  std::snprintf(size, sizeof size, "%.3g x %.3g m", box.size().x(), box.size().y());
  std::string name = s_.m.name(s_.m.problem.objects[static_cast<size_t>(o)].name);
  std::string turns =
      " (" + std::to_string(tried) + (tried == 1 ? " orientation tried)" : " orientations tried)");
  switch (stage) {
    case 0: return name + " (" + size + ") fits no placement inside " + where + turns;
    case 1:
      return name + " (" + size + ") fits no placement inside " + where +
             " clear of fixed obstacles and of the robot at home" + turns;
    default:
      return "the robot carrying " + name + " cannot stand at any placement inside " + where +
             " 1 cm clear of the fixed obstacles, as paths need" + turns;
  }
}

}  // namespace hpn::stdlib
