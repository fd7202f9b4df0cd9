// The placing suggesters: a few deterministic candidates, best first.
// Placements come from free space (the target region eroded by the body's
// footprint, minus obstacles and bodies grown by it; the grown pieces are
// kept, geo_kept.cc); candidate points are taken on a grid, tested against
// those pieces, spread apart, and kept only where the robot carrying the
// body fits (geo_place.cc). Where a body may be picked from, and where to
// park it out of the way.
#include <algorithm>
#include <cmath>

#include "stdlib/geo_suggesters.h"

namespace hpn::stdlib {

namespace {
// Metres a region is grown by to keep a fit that is exact in some direction:
// less than in_region's 1e-6, so whatever fits the grown region passes it.
constexpr double kFitTolerance = 0.9e-6;
constexpr size_t kPlacements = 2;
constexpr size_t kParkings = 3;

double grid_spacing(const geometry::Box2& b) {
  double s = std::min(b.hi.x() - b.lo.x(), b.hi.y() - b.lo.y()) / 10;
  return std::clamp(s, 0.02, 0.1);
}
}  // namespace

void Suggesters::plan_leaving_paths(int o, const std::vector<uint32_t>& avoid) {
  std::string reason = empty_reason_;
  for (size_t q = 0; q < s_.bodies.size(); ++q) {
    if (static_cast<int>(q) == o || !s_.bodies[q].present || s_.bodies[q].held) continue;
    bool leaving = false;
    for (uint32_t a : avoid)
      leaving = leaving || (s_.regions[a].owner < 0 && bs_.overlaps(static_cast<int>(q), a));
    if (leaving)
      suggest_paths(static_cast<int>(q), s_.footprint_handle(static_cast<int>(q), s_.bodies[q].pose));
  }
  empty_reason_ = reason;
}

std::vector<uint32_t> Suggesters::suggest_sources(int o, bool flat) {
  std::vector<uint32_t> out;
  const Body& body = s_.bodies[static_cast<size_t>(o)];
  if (!body.held) out.push_back(s_.footprint_handle(o, body.pose));
  if (!body.held && bs_.belief() && bs_.beliefs()[static_cast<size_t>(o)].uncertain()) {
    // A body whose place is not known may be picked wherever it may be:
    // after the most likely place, the others, likeliest first (for when
    // the most likely cannot be reached).
    const BodyBelief& bb = bs_.beliefs()[static_cast<size_t>(o)];
    std::vector<size_t> order(bb.modes.size());
    for (size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::stable_sort(order.begin(), order.end(),
                     [&](size_t a, size_t b) { return bb.modes[a].w > bb.modes[b].w + 1e-9; });
    for (size_t i : order) {
      uint32_t h = s_.footprint_handle(o, Pose2{bb.modes[i].mean.x(), bb.modes[i].mean.y(), body.pose.theta});
      if (std::find(out.begin(), out.end(), h) == out.end()) out.push_back(h);
    }
  }
  if (!flat) return out;
  // A flat plan picks a body from where one of its own earlier steps put it,
  // which the state at planning time does not show: every placement the
  // placing suggester offers it in a named region.
  for (uint32_t r = 0; r < s_.task.region_values.size(); ++r) {
    for (uint32_t h : suggest_placements(o, r)) {
      if (std::find(out.begin(), out.end(), h) == out.end()) out.push_back(h);
    }
  }
  empty_reason_.clear();
  return out;
}

std::vector<uint32_t> Suggesters::suggest_placements(int o, uint32_t region) {
  return suggest_placements_avoiding(o, region, {});
}

std::vector<uint32_t> Suggesters::suggest_placements_avoiding(int o, uint32_t region,
                                                              const std::vector<uint32_t>& avoid) {
  empty_reason_.clear();
  if (s_.regions[region].owner == o) return {region};  // a footprint of o: that placement alone
  const Body& body = s_.bodies[static_cast<size_t>(o)];
  Region inside = s_.regions[region].area.intersect(s_.layout.workspace);
  if (inside.empty()) {
    empty_reason_ = s_.region_label(region) + " lies outside the workspace";
    return {};
  }
  double spacing = grid_spacing(inside.bounds());
  // Deepest first (farthest from home): a region filled from the back keeps
  // the way to its free places clear of the bodies already in it.
  Vec2 home = s_.layout.home.position();
  auto deep = [&](const Vec2& p) { return -(p - home).norm(); };
  std::vector<uint32_t> out;
  auto handles = [&](const std::vector<Pose2>& poses) {
    for (const Pose2& q : poses) out.push_back(s_.footprint_handle(o, q));
    return out;
  };
  // As the body stands, the region as it is.
  Found now = placements_at(o, body.pose.theta, inside, avoid, false, kPlacements, deep, spacing);
  if (!now.poses.empty()) return handles(now.poses);
  // Else a fit that is exact in some direction (its centres a point or a
  // segment, which a regularised region drops): the region grown by less
  // than in_region's tolerance keeps it as a thin polygon. And turned: every
  // orientation tried, the clear placements first over all of them.
  Region tolerant =
      s_.regions[region].area.minkowski(tiny_square(kFitTolerance)).intersect(s_.layout.workspace);
  std::vector<double> turns = orientations(o, inside);
  std::vector<Pose2> clear, other;
  int stage = now.stage;
  for (double theta : turns) {
    Found f = placements_at(o, theta, tolerant, avoid, false, kPlacements, deep, spacing);
    stage = std::max(stage, f.stage);
    for (size_t i = 0; i < f.poses.size(); ++i) {
      // The exact containment test the goal will ask, so nothing returned fails it.
      Region fp = Region::from_polygon(geometry::transformed(body.shape, f.poses[i]));
      if (!s_.grown(s_.regions[region]).contains(fp)) continue;
      (i < f.clear ? clear : other).push_back(f.poses[i]);
    }
    if (clear.size() >= kPlacements) break;
  }
  if (clear.size() > kPlacements) clear.resize(kPlacements);
  for (const Pose2& q : other) {
    if (clear.size() >= kPlacements + 1) break;
    clear.push_back(q);
  }
  if (clear.empty()) {
    empty_reason_ = !avoid.empty() && stage >= 2
                        ? "no placement inside " + s_.region_label(region) +
                              " stays clear of the regions to avoid (" + std::to_string(turns.size()) +
                              " orientations tried)"
                        : no_fit_reason(o, s_.region_label(region), stage, turns.size());
  }
  return handles(clear);
}

std::vector<uint32_t> Suggesters::suggest_parking(int o, const std::vector<uint32_t>& avoid,
                                                  const std::vector<uint32_t>* within) {
  empty_reason_.clear();
  const Body& body = s_.bodies[static_cast<size_t>(o)];
  // The placements inside the space, minus the obstacles, the avoided
  // regions and the other bodies each grown by the body's mirrored shape
  // (Minkowski sums distribute over unions, so each piece's sum is kept and
  // reused across calls), the bodies' grown also by the robot at o's grip.
  double spacing = grid_spacing(s_.layout.workspace.bounds());
  // Out of the likely future routes first, then near where the body is.
  Vec2 here = body.pose.position();
  plan_leaving_paths(o, avoid);
  auto park = [&](double theta) {
    // Then where the robot surely carries it from home to (a path that
    // crosses no body needs no body moved first).
    auto cost = [&](const Vec2& p) {
      return 1000.0 * cache_.corridors_blocked(o, p) + (cache_.carry_reaches(o, theta, p) ? 0.0 : 1500.0) +
             (p - here).norm();
    };
    Region free = cache_.free_within(o, theta, within);
    Excluded blocked{cache_.others_clearance(o, theta), o, theta, avoid};
    blocked.regions.insert(blocked.regions.begin(), &cache_.grown_by(o, theta, GeoCache::kObstaclesKey));
    Pose2 robot_at = s_.grasp_pose(o, Pose2{0, 0, theta});
    return pick_points(free, blocked, cost, spacing, kParkings, s_.robot_footprint(o, kReachMargin),
                       robot_at);
  };
  std::vector<Vec2> pts = park(body.pose.theta);
  double theta = body.pose.theta;
  std::vector<double> turns{theta};
  if (pts.empty()) {
    // Turned, in the orientations of the space's edges.
    Region space = s_.layout.workspace;
    if (within) {
      space = Region();
      for (uint32_t w : *within) space = space.unite(s_.regions[w].area);
    }
    turns = orientations(o, space);
    for (size_t i = 1; i < turns.size() && pts.empty(); ++i) {
      theta = turns[i];
      pts = park(theta);
    }
  }
  std::vector<uint32_t> out;
  out.reserve(out.size() + pts.size());
  for (const Vec2& p : pts) out.push_back(s_.footprint_handle(o, Pose2{p.x(), p.y(), theta}));
  if (out.empty()) {
    std::string name = s_.m.name(s_.m.problem.objects[static_cast<size_t>(o)].name);
    std::string where = within ? "inside the regions given" : "in the workspace";
    empty_reason_ =
        "no place " + where + " where " + name + " stands clear of the fixed obstacles, the other bodies" +
        (avoid.empty() ? "" : " and the regions to avoid") + " with room for the robot (" +
        std::to_string(turns.size()) + (turns.size() == 1 ? " orientation" : " orientations") + " tried)";
  }
  return out;
}

}  // namespace hpn::stdlib
