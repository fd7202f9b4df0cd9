// How the robot holds each body, and in what order bodies are moved. One
// grip per body, chosen from the start state and kept for the whole run (so
// one path per body and target serves every state). The robot stands over the body's centre when it can do so
// clear of the fixed obstacles and of every other body; where neighbours
// crowd it, it stands beside the body instead, on the side with the fewest
// bodies in its way (nearest the side facing home on a tie). Without this,
// two bodies standing close could never be picked: the robot over either
// would stand on the other. The order (rank_bodies) is what suggest_paths
// keeps a path through clutter to: crossing only bodies ranked earlier.
#include <algorithm>
#include <climits>
#include <cmath>

#include "stdlib/geo_world.h"

namespace hpn::stdlib {

namespace {

constexpr double kGripGap = 0.01;  // metres between the robot's front and the body
constexpr int kSides = 8;          // headings tried, every 45 degrees

// How far polygon p (about its own origin) reaches in direction u.
double support(const Polygon2& p, const Vec2& u) {
  double best = -1e300;
  for (const Vec2& v : p.pts) best = std::max(best, v.dot(u));
  return best;
}

}  // namespace

Pose2 GeometricWorld::choose_grip(size_t o, const std::vector<std::vector<int>>& touches,
                                  std::vector<int>* touched) const {
  const Body& b = bodies_[o];
  Footprint robot = robot_footprint(-1, kReachMargin);
  // The bodies the robot meets standing at `at` (false where a fixed
  // obstacle or the workspace boundary is in its way).
  auto crowd = [&](const Pose2& at, std::vector<int>* met) {
    met->clear();
    if (fixed_.collides(robot, at)) return false;
    *met = movable_.collisions(robot, at, {static_cast<int>(o)});
    return true;
  };
  // Of those, the bodies whose own grip (chosen already) touches o: each
  // would have to move before the other.
  auto mutual = [&](const std::vector<int>& met) {
    int n = 0;
    for (int q : met) {
      const auto& t = touches[static_cast<size_t>(q)];
      n += std::find(t.begin(), t.end(), static_cast<int>(o)) != t.end() ? 1 : 0;
    }
    return n;
  };
  Pose2 over{b.pose.x, b.pose.y, home_.theta};
  std::vector<int> met;
  bool over_ok = crowd(over, &met);
  if (over_ok && met.empty()) {
    touched->clear();
    return geometry::relative(b.pose, over);
  }
  // Candidates by (bodies in a mutual block, bodies met); over the body
  // first on a tie, then the sides from home's.
  Pose2 best = over;
  std::pair<int, int> best_score{over_ok ? mutual(met) : INT_MAX,
                                 over_ok ? static_cast<int>(met.size()) : INT_MAX};
  *touched = met;
  Polygon2 body = geometry::transformed(b.shape, Pose2{0, 0, b.pose.theta});
  Polygon2 bare = geometry::transformed(robot_shape_, Pose2{0, 0, home_.theta});
  Vec2 centre = b.pose.position();
  Vec2 to_body = centre - home_.position();
  double facing = to_body.norm() > 1e-9 ? std::atan2(to_body.y(), to_body.x()) : 0.0;
  for (int k = 0; k < kSides; ++k) {
    // k = 0 faces the body from home's side, then alternately either way.
    int step = (k + 1) / 2 * (k % 2 == 1 ? 1 : -1);
    double phi = facing + step * (2 * M_PI / kSides);
    Vec2 u(std::cos(phi), std::sin(phi));
    double d = support(bare, u) + support(body, -u) + kGripGap;
    Pose2 at{centre.x() - d * u.x(), centre.y() - d * u.y(), home_.theta};
    // The robot must stand clear of the fixed obstacles, and get home with
    // the body held so.
    if (!crowd(at, &met) ||
        fixed_.collides(carrying_footprint(&b.shape, geometry::relative(b.pose, at), kReachMargin), home_)) {
      continue;
    }
    std::pair<int, int> score{mutual(met), static_cast<int>(met.size())};
    if (score < best_score) {
      best = at;
      best_score = score;
      *touched = met;
    }
  }
  return geometry::relative(b.pose, best);
}

void GeometricWorld::choose_grips() {
  // Nearest home first: a body farther in avoids standing on a nearer one
  // that would have to stand on it.
  std::vector<size_t> order;
  for (size_t o = 0; o < bodies_.size(); ++o) {
    if (bodies_[o].present) order.push_back(o);
  }
  auto dist = [&](size_t o) { return (bodies_[o].pose.position() - home_.position()).norm(); };
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return dist(a) < dist(b); });
  std::vector<std::vector<int>> touches(bodies_.size());
  for (size_t o : order) bodies_[o].grip = choose_grip(o, touches, &touches[o]);
}

void GeometricWorld::rank_bodies() {
  // before[a]: the bodies the robot touches standing to grasp a.
  std::vector<std::vector<size_t>> before(bodies_.size());
  std::vector<double> dist(bodies_.size(), 0);
  std::vector<size_t> present;
  for (size_t a = 0; a < bodies_.size(); ++a) {
    if (!bodies_[a].present) continue;
    present.push_back(a);
    dist[a] = (bodies_[a].pose.position() - home_.position()).norm();
    Footprint fp = robot_footprint(-1, kPlanningMargin);  // the robot, not its load
    Pose2 at = grasp_pose(static_cast<int>(a), bodies_[a].pose);
    for (int hit : movable_.collisions(fp, at, {static_cast<int>(a)}))
      before[a].push_back(static_cast<size_t>(hit));
  }
  // Repeatedly the nearest body whose predecessors are all ranked; when
  // a cycle leaves none, the nearest body left.
  std::vector<bool> ranked(bodies_.size(), false);
  for (int r = 0; r < static_cast<int>(present.size()); ++r) {
    size_t pick = SIZE_MAX, fallback = SIZE_MAX;
    for (size_t a : present) {
      if (ranked[a]) continue;
      if (fallback == SIZE_MAX || dist[a] < dist[fallback]) fallback = a;
      bool ready = std::all_of(before[a].begin(), before[a].end(), [&](size_t b) { return ranked[b]; });
      if (ready && (pick == SIZE_MAX || dist[a] < dist[pick])) pick = a;
    }
    if (pick == SIZE_MAX) pick = fallback;
    ranked[pick] = true;
    bodies_[pick].rank = r;
  }
}

}  // namespace hpn::stdlib
