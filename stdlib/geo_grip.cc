// How the robot holds each body: one grip per body, chosen from the start
// state and kept for the whole run (so one path per body and target serves
// every state). The robot stands over the body's centre when it can do so
// clear of the fixed obstacles and of every other body; where neighbours
// crowd it, it stands beside the body instead, on the side with the fewest
// bodies in its way (nearest the side facing home on a tie). Without this,
// two bodies standing close could never be picked: the robot over either
// would stand on the other.
#include <algorithm>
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

Pose2 GeometricWorld::choose_grip(size_t o) const {
  const Body& b = bodies_[o];
  Footprint robot = robot_footprint(-1, kReachMargin);
  // Bodies the robot meets standing at `at`, or -1 where a fixed obstacle
  // or the workspace boundary is in its way.
  auto crowd = [&](const Pose2& at) {
    if (fixed_.collides(robot, at)) return -1;
    std::vector<int> met{static_cast<int>(o)};
    for (;;) {
      int hit = movable_.first_collision(robot, at, met);
      if (hit < 0) return static_cast<int>(met.size()) - 1;
      met.push_back(hit);
    }
  };
  Pose2 over{b.pose.x, b.pose.y, home_.theta};
  int over_crowd = crowd(over);
  if (over_crowd == 0) return geometry::relative(b.pose, over);

  Polygon2 body = geometry::transformed(b.shape, Pose2{0, 0, b.pose.theta});
  Polygon2 bare = geometry::transformed(robot_shape_, Pose2{0, 0, home_.theta});
  Vec2 centre = b.pose.position();
  Vec2 to_body = centre - home_.position();
  double facing = to_body.norm() > 1e-9 ? std::atan2(to_body.y(), to_body.x()) : 0.0;
  Pose2 best = over;
  int best_crowd = over_crowd;
  for (int k = 0; k < kSides; ++k) {
    // k = 0 faces the body from home's side, then alternately either way.
    int step = (k + 1) / 2 * (k % 2 == 1 ? 1 : -1);
    double phi = facing + step * (2 * M_PI / kSides);
    Vec2 u(std::cos(phi), std::sin(phi));
    double d = support(bare, u) + support(body, -u) + kGripGap;
    Pose2 at{centre.x() - d * u.x(), centre.y() - d * u.y(), home_.theta};
    int c = crowd(at);
    // The robot must also get home with the body held so.
    if (c < 0 || fixed_.collides(carrying_footprint(&b.shape, geometry::relative(b.pose, at), kReachMargin), home_)) {
      continue;
    }
    if (best_crowd < 0 || c < best_crowd) {
      best = at;
      best_crowd = c;
    }
  }
  return geometry::relative(b.pose, best);
}

}  // namespace hpn::stdlib

namespace hpn::stdlib {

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
    std::vector<int> met{static_cast<int>(a)};
    for (int hit; (hit = movable_.first_collision(fp, at, met)) >= 0;) {
      met.push_back(hit);
      before[a].push_back(static_cast<size_t>(hit));
    }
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
