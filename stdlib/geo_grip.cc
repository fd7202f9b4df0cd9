// How the robot holds each body, and in what order bodies are moved. One
// grip per body, chosen from the start state and kept once a path uses it
// (so one path per body and target serves every state; before that, the
// paths suggester may hold a body from another side, geo_paths.cc). The robot stands over
// the body's centre when it can do so clear of the fixed obstacles and of
// every other body; where neighbours crowd it, it stands beside the body
// instead, on the side with the fewest bodies in its way (nearest the side
// facing home on a tie). Without this, two bodies standing close could never
// be picked: the robot over either would stand on the other. Chosen one body
// at a time, grips can still leave bodies each in the other's way (a cycle
// of "must move first"); untangle_grips then changes single grips until no
// cycle is left. The order (rank_bodies) is what suggest_paths keeps a path
// through clutter to: crossing only bodies ranked earlier.
#include "stdlib/geo_grip.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "stdlib/geo_blockers.h"

namespace hpn::stdlib {

namespace {

constexpr double kGripGap = 0.01;  // metres between the robot's front and the body
constexpr int kSides = 8;          // headings tried first, every 45 degrees
constexpr int kHalfSides = 8;      // then the headings halfway between them

// How far polygon p (about its own origin) reaches in direction u.
double support(const Polygon2& p, const Vec2& u) {
  double best = -1e300;
  for (const Vec2& v : p.pts) best = std::max(best, v.dot(u));
  return best;
}

// The bodies on cycles of "must move before" (a -> b for each b that a's
// chosen grip touches), by Tarjan's strongly connected components, kept
// iterative so that any number of bodies fits the stack.
size_t bodies_on_cycles(const std::vector<const std::vector<int>*>& edges) {
  size_t n = edges.size(), next = 0, on_cycles = 0;
  std::vector<size_t> index(n, SIZE_MAX), low(n, 0);
  std::vector<bool> on_stack(n, false);
  std::vector<size_t> stack;
  std::vector<std::pair<size_t, size_t>> frames;  // (node, next edge)
  for (size_t root = 0; root < n; ++root) {
    if (index[root] != SIZE_MAX) continue;
    frames.emplace_back(root, 0);
    while (!frames.empty()) {
      auto& [v, e] = frames.back();
      if (e == 0 && index[v] == SIZE_MAX) {
        index[v] = low[v] = next++;
        stack.push_back(v);
        on_stack[v] = true;
      }
      const std::vector<int>* out = edges[v];
      if (out && e < out->size()) {
        auto w = static_cast<size_t>((*out)[e++]);
        if (index[w] == SIZE_MAX) {
          frames.emplace_back(w, 0);
        } else if (on_stack[w]) {
          low[v] = std::min(low[v], index[w]);
        }
        continue;
      }
      size_t done = v;
      frames.pop_back();
      if (!frames.empty()) low[frames.back().first] = std::min(low[frames.back().first], low[done]);
      if (low[done] != index[done]) continue;
      size_t size = 0;
      for (size_t w = SIZE_MAX; w != done; ++size) {
        w = stack.back();
        stack.pop_back();
        on_stack[w] = false;
      }
      if (size > 1) on_cycles += size;
    }
  }
  return on_cycles;
}

}  // namespace

size_t untangle_grips(const std::vector<std::vector<GripOption>>& options, std::vector<size_t>* choice) {
  size_t n = options.size();
  std::vector<const std::vector<int>*> edges(n, nullptr);
  size_t touched = 0;
  for (size_t o = 0; o < n; ++o) {
    if (options[o].empty()) continue;
    edges[o] = &options[o][(*choice)[o]].met;
    touched += edges[o]->size();
  }
  std::pair<size_t, size_t> now{bodies_on_cycles(edges), touched};
  while (now.first > 0) {
    std::pair<size_t, size_t> best = now;
    size_t best_o = SIZE_MAX, best_i = 0;
    for (size_t o = 0; o < n; ++o) {
      const std::vector<int>* kept = edges[o];
      for (size_t i = 0; i < options[o].size(); ++i) {
        if (i == (*choice)[o]) continue;
        edges[o] = &options[o][i].met;
        std::pair<size_t, size_t> score{bodies_on_cycles(edges), touched - kept->size() + edges[o]->size()};
        if (score.first < now.first && score < best) best = score, best_o = o, best_i = i;
      }
      edges[o] = kept;
    }
    if (best_o == SIZE_MAX) break;  // no single change helps
    (*choice)[best_o] = best_i;
    edges[best_o] = &options[best_o][best_i].met;
    now = best;
  }
  return now.first;
}

std::vector<GripOption> grip_options(const Scene& s, size_t o) {
  const Body& b = s.bodies[o];
  Footprint robot = s.robot_footprint(-1, kReachMargin);
  std::vector<GripOption> out;
  // The robot standing at `at`, if clear of the fixed obstacles, with the
  // bodies it meets there.
  auto add = [&](const Pose2& at) {
    if (s.layout.fixed.collides(robot, at)) return;
    out.push_back({at, s.movable.collisions(robot, at, {static_cast<int>(o)})});
  };
  add(Pose2{b.pose.x, b.pose.y, s.layout.home.theta});
  if (!out.empty() && out[0].met.empty()) return out;  // over it, touching nothing
  Polygon2 body = geometry::transformed(b.shape, Pose2{0, 0, b.pose.theta});
  Polygon2 bare = geometry::transformed(s.layout.robot_shape, Pose2{0, 0, s.layout.home.theta});
  Vec2 centre = b.pose.position();
  Vec2 to_body = centre - s.layout.home.position();
  double facing = to_body.norm() > 1e-9 ? std::atan2(to_body.y(), to_body.x()) : 0.0;
  const size_t over = out.size();
  for (int k = 0; k < kSides + kHalfSides; ++k) {
    // k = 0 faces the body from home's side, then alternately either way;
    // then, unless one of those sides meets no body, the same from halfway
    // between (a body in a corner may be reached only at an angle that
    // keeps both the robot and, at home, its load clear of the walls).
    if (k == kSides && std::any_of(out.begin() + static_cast<std::ptrdiff_t>(over), out.end(),
                                   [](const GripOption& g) { return g.met.empty(); }))
      break;
    int j = k % kSides;
    int side = (j + 1) / 2 * (j % 2 == 1 ? 1 : -1);
    double step = side + (k < kSides ? 0.0 : 0.5);
    double phi = facing + step * (2 * M_PI / kSides);
    Vec2 u(std::cos(phi), std::sin(phi));
    double d = support(bare, u) + support(body, -u) + kGripGap;
    Pose2 at{centre.x() - d * u.x(), centre.y() - d * u.y(), s.layout.home.theta};
    // Beside it, the robot must also get home with the body held so.
    if (s.layout.fixed.collides(s.carrying_footprint(&b.shape, geometry::relative(b.pose, at), kReachMargin),
                                s.layout.home)) {
      continue;
    }
    add(at);
  }
  return out;
}

void choose_grips(Scene* scene) {
  Scene& s = *scene;
  // Nearest home first: a body farther in avoids standing on a nearer one
  // that would have to stand on it. Each body takes the option with the
  // fewest bodies in a mutual block (whose own grip, chosen already, touches
  // it: each would have to move before the other), then the fewest met;
  // the first on a tie (over the body, then the sides from home's).
  std::vector<size_t> order;
  for (size_t o = 0; o < s.bodies.size(); ++o) {
    if (s.bodies[o].present) order.push_back(o);
  }
  auto dist = [&](size_t o) { return (s.bodies[o].pose.position() - s.layout.home.position()).norm(); };
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return dist(a) < dist(b); });
  std::vector<std::vector<GripOption>> options(s.bodies.size());
  std::vector<size_t> choice(s.bodies.size(), 0);
  std::vector<const std::vector<int>*> touches(s.bodies.size(), nullptr);
  for (size_t o : order) {
    options[o] = grip_options(s, o);
    std::pair<size_t, size_t> best{SIZE_MAX, SIZE_MAX};
    for (size_t i = 0; i < options[o].size(); ++i) {
      size_t mutual = 0;
      for (int q : options[o][i].met) {
        const auto* t = touches[static_cast<size_t>(q)];
        if (t && std::find(t->begin(), t->end(), static_cast<int>(o)) != t->end()) ++mutual;
      }
      std::pair<size_t, size_t> score{mutual, options[o][i].met.size()};
      if (score < best) best = score, choice[o] = i;
    }
    if (!options[o].empty()) touches[o] = &options[o][choice[o]].met;
  }
  untangle_grips(options, &choice);
  for (size_t o : order) {
    // With no option (the fixed obstacles crowd it everywhere) the robot
    // stands over it and the motion planner will say where it cannot go.
    Pose2 at = options[o].empty() ? Pose2{s.bodies[o].pose.x, s.bodies[o].pose.y, s.layout.home.theta}
                                  : options[o][choice[o]].at;
    s.bodies[o].grip = geometry::relative(s.bodies[o].pose, at);
  }
}

void rank_bodies(Scene* scene) {
  Scene& s = *scene;
  // before[a]: the bodies the robot touches standing to grasp a.
  std::vector<std::vector<size_t>> before(s.bodies.size());
  std::vector<double> dist(s.bodies.size(), 0);
  std::vector<size_t> present;
  for (size_t a = 0; a < s.bodies.size(); ++a) {
    if (!s.bodies[a].present) continue;
    present.push_back(a);
    dist[a] = (s.bodies[a].pose.position() - s.layout.home.position()).norm();
    Footprint fp = s.robot_footprint(-1, kPlanningMargin);  // the robot, not its load
    Pose2 at = s.grasp_pose(static_cast<int>(a), s.bodies[a].pose);
    for (int hit : s.movable.collisions(fp, at, {static_cast<int>(a)}))
      before[a].push_back(static_cast<size_t>(hit));
  }
  // And the bodies on every way there: a box in the only doorway to a room
  // comes before the boxes in the room.
  std::vector<std::vector<size_t>> blockers = path_blockers(s);
  for (size_t a : present) {
    for (size_t b : blockers[a]) {
      if (std::find(before[a].begin(), before[a].end(), b) == before[a].end()) before[a].push_back(b);
    }
  }
  // Repeatedly the nearest body whose predecessors are all ranked; when
  // a cycle leaves none, the nearest body left.
  std::vector<bool> ranked(s.bodies.size(), false);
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
    s.bodies[pick].rank = r;
  }
}

}  // namespace hpn::stdlib
