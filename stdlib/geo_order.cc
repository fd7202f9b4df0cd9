// Suggesters::plan_in_moving_order: the pick paths of every body that is
// down, planned together in one order of moving them (peeling the clutter
// from outside in), so that each path crosses only bodies moved before its
// own and no two bodies each stand in the other's way.
#include <algorithm>
#include <optional>

#include "geometry/motion.h"
#include "stdlib/geo_blockers.h"
#include "stdlib/geo_grip.h"
#include "stdlib/geo_suggesters.h"

namespace hpn::stdlib {

namespace {
constexpr double kPeelTime = 0.05;  // per path tried (1,000 planner iterations)
}  // namespace

std::optional<Path2> Suggesters::crossing_fewest(geometry::MotionRequest req, size_t q, const Pose2& grip,
                                                 const std::vector<bool>& left) const {
  // Past every other body if it can be; else past those left, then also
  // past the bodies moved before q that each new path crosses, a few at a
  // time, while a path is found.
  std::vector<int> ignore{static_cast<int>(q)};
  req.avoid = {{&s_.layout.fixed, {}}, {&s_.movable, ignore}};
  req.time_limit = kPeelTime;
  if (std::optional<Path2> path = geometry::plan_motion(req)) return path;
  std::vector<int> gone;
  for (size_t p = 0; p < s_.bodies.size(); ++p) {
    if (!left[p] && p != q) gone.push_back(static_cast<int>(p));
  }
  req.avoid.back().ignore = gone;
  req.avoid.back().ignore.push_back(static_cast<int>(q));
  std::optional<Path2> path = geometry::plan_motion(req);
  if (!path) return std::nullopt;
  const Footprint crossing = s_.carrying_footprint(&s_.bodies[q].shape, grip, kCrossMargin);
  for (int round = 0; round < kAroundRounds; ++round) {
    std::vector<int> skip = {static_cast<int>(q)};
    for (size_t p = 0; p < s_.bodies.size(); ++p) {
      if (left[p]) skip.push_back(static_cast<int>(p));  // not crossed: planned past
    }
    std::vector<int> crossed = bodies_crossed(*path, crossing, skip);
    std::vector<int>& free = req.avoid.back().ignore;
    const size_t before = free.size();
    free.erase(
        std::remove_if(free.begin(), free.end(),
                       [&](int p) { return std::find(crossed.begin(), crossed.end(), p) != crossed.end(); }),
        free.end());
    if (free.size() == before) break;
    std::optional<Path2> around = geometry::plan_motion(req);
    if (!around) break;
    path = std::move(around);
  }
  return path;
}

std::vector<int> Suggesters::plan_in_moving_order() {
  if (peeled_version_ == s_.version) return {};
  peeled_version_ = s_.version;
  const size_t n = s_.bodies.size();
  std::vector<bool> left(n, false);  // down, not yet in the order
  std::vector<size_t> order;
  for (size_t q = 0; q < n; ++q) {
    if (s_.bodies[q].present && !s_.bodies[q].held) {
      left[q] = true;
      order.push_back(q);
    }
  }
  std::stable_sort(order.begin(), order.end(),
                   [&](size_t a, size_t b) { return s_.bodies[a].rank < s_.bodies[b].rank; });
  // A body no other path is planned for (but its pick from where it is) may
  // be held from another side, when the robot standing to grasp it meets a
  // body not yet in the order.
  auto regrippable = [&](size_t q) { return !grip_in_use(static_cast<int>(q), s_.footprint_here(q)); };
  // Each body's other grips, found once (the bodies do not move in a call).
  std::vector<std::optional<std::vector<GripOption>>> options(n);
  auto options_of = [&](size_t q) -> const std::vector<GripOption>& {
    if (!options[q]) options[q] = grip_options(s_, q);
    return *options[q];
  };
  DiscRoom room(s_);
  struct Planned {
    size_t body;
    Pose2 grip;
    Path2 path;
  };
  std::vector<Planned> planned;
  // One round: each body left, at its grip and then at the others that meet
  // no body left, where home's part of the disc's room reaches (without
  // `filter`: at its grip alone, untested), planned past the fixed
  // obstacles and the bodies left.
  auto round = [&](bool filter) {
    room.update(left);
    bool any = false;
    for (size_t q : order) {
      if (!left[q]) continue;
      const Body& b = s_.bodies[q];
      std::vector<Pose2> grips{b.grip};
      if (filter && regrippable(q)) {
        for (const GripOption& g : options_of(q)) {
          const bool clear =
              std::none_of(g.met.begin(), g.met.end(), [&](int p) { return left[static_cast<size_t>(p)]; });
          const Pose2 grip = geometry::relative(b.pose, g.at);
          if (clear && (grip.x != b.grip.x || grip.y != b.grip.y || grip.theta != b.grip.theta))
            grips.push_back(grip);
        }
      }
      for (const Pose2& grip : grips) {
        geometry::MotionRequest req = s_.from_home(
            s_.carrying_footprint(&b.shape, grip, kPlanningMargin, true), Scene::grasp_pose(b.pose, grip));
        if (filter && !room.reaches(req.to.position(), q)) continue;
        std::optional<Path2> path = crossing_fewest(req, q, grip, left);
        if (!path) continue;
        planned.push_back({q, grip, std::move(*path)});
        left[q] = false;
        any = true;
        break;
      }
    }
    return any;
  };
  // Rounds while they plan something; a round that plans nothing is tried
  // once more without the room's test (which may miss a narrow way in).
  for (bool filter = true;;) {
    if (round(filter)) {
      filter = true;
    } else if (filter) {
      filter = false;
    } else {
      break;
    }
  }
  std::vector<int> out;
  for (Planned& p : planned) {
    out.push_back(static_cast<int>(p.body));
    s_.bodies[p.body].grip = p.grip;
    PathRec rec;
    rec.path = std::move(p.path);
    rec.object = static_cast<int>(p.body);
    s_.paths.push_back(std::move(rec));
    const uint32_t region = s_.footprint_handle(static_cast<int>(p.body), s_.bodies[p.body].pose);
    s_.path_index.insert_or_assign(std::make_pair(static_cast<int>(p.body), region),
                                   static_cast<uint32_t>(s_.paths.size() - 1));
  }
  return out;
}

}  // namespace hpn::stdlib
