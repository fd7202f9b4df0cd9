// The paths suggester: a path from home to where the robot stands to grasp
// a body at a placement (or to look for it), planned with OMPL past the
// fixed obstacles and, where it can be, past the bodies, and kept: one
// path per body and target serves every state. Where it must cross bodies,
// it keeps off those ranked later and those that need its own body moved
// first (their grasp or their path meets it), so that no two bodies each
// stand in the other's way.
#include <algorithm>

#include "geometry/motion.h"
#include "stdlib/geo_grip.h"
#include "stdlib/geo_suggesters.h"

namespace hpn::stdlib {

std::vector<uint32_t> Suggesters::suggest_paths(int o, uint32_t to) {
  uint32_t target_region = to;
  // A look for o (a region suggest_looks made) stands back from where it
  // looks, so that what may be there does not stand in its way.
  const bool look = s_.regions[to].owner != o && s_.regions[to].looks_for == o;
  if (!look && s_.regions[to].owner != o) {
    std::vector<uint32_t> c = suggest_placements(o, to);
    if (c.empty()) return {};  // with suggest_placements' reason
    target_region = c.front();
  }
  empty_reason_.clear();
  // Paths avoid the fixed obstacles alone, which never move: one path per
  // body and target serves every state, so the path a step was planned with
  // at one level is the path it is refined with at the next.
  auto known = s_.path_index.find({o, target_region});
  if (known != s_.path_index.end()) return {known->second};
  // A path that could not be planned in this state is not sought again in
  // it: parking calls plan the paths of the bodies leaving with theirs
  // (plan_leaving_paths), outside the Task's memo of built-in calls.
  if (const std::string* failed = cache_.failed_path(o, target_region)) {
    empty_reason_ = *failed;
    return {};
  }
  geometry::MotionRequest req = s_.from_home(
      s_.robot_footprint(o, kPlanningMargin),
      look ? bs_.view_pose(o, s_.regions[to].pose) : s_.grasp_pose(o, s_.regions[target_region].pose));
  // Around the bodies that are down if that can be done (a path that stands
  // clear of them needs nothing moved), else through them; and when that
  // path crosses bodies after o in the order of moving them (Body::rank),
  // or bodies that need o moved first (their grasp or their path meets o),
  // around those where it can be done. The last tries keep clutter
  // solvable: when no path crosses a body that needs its own moved first,
  // no two bodies each stand in the other's way, so some order of moving
  // them exists. Paths are planned one at a time, as the search asks, so
  // the rank orders the first ones and what is planned so far the rest.
  // A search that cannot succeed spends its whole budget: it is skipped when
  // even the robot's inscribed disc cannot get there.
  req.avoid = {{&s_.layout.fixed, {}}, {&s_.movable, {o}}};
  req.time_limit = 0.2;
  std::optional<Path2> path;
  if (cache_.disc_may_pass(req.from.position(), req.to.position(), true, o))
    path = geometry::plan_motion(req);
  if (!path) {
    req.avoid.pop_back();  // the fixed obstacles alone
    req.time_limit = 2.0;
    if (cache_.disc_may_pass(req.from.position(), req.to.position(), false, o))
      path = geometry::plan_motion(req);
    if (path) around_later_bodies(o, req, &*path);
  }
  if (!path) {
    std::string name = s_.m.name(s_.m.problem.objects[static_cast<size_t>(o)].name);
    Footprint carrying = s_.robot_footprint(o, kPlanningMargin);
    auto what_at = [&](const Pose2& q) {
      return s_.layout.fixed.first_collision(carrying, q) == kBoundaryOwner
                 ? "comes within 1 cm of the workspace's edge"
                 : "comes within 1 cm of a fixed obstacle";
    };
    const RegionRec& target = s_.regions[target_region];
    const Body& body = s_.bodies[static_cast<size_t>(o)];
    const bool where_it_stands = target.owner == o && !body.held && target.pose.x == body.pose.x &&
                                 target.pose.y == body.pose.y && target.pose.theta == body.pose.theta;
    if (s_.layout.fixed.collides(carrying, req.from)) {
      empty_reason_ = std::string("the robot carrying ") + name + " " + what_at(req.from) +
                      " at home (paths keep 1 cm clear)";
    } else if (s_.layout.fixed.collides(carrying, req.to) && where_it_stands) {
      empty_reason_ = name + " cannot be picked up where it stands: the robot carrying it " +
                      what_at(req.to) + " where it would stand to grasp it (paths keep 1 cm clear)";
    } else if (s_.layout.fixed.collides(carrying, req.to)) {
      empty_reason_ = "the robot carrying " + name + " " + what_at(req.to) +
                      " where it would stand to reach " + s_.region_label(target_region) +
                      " (paths keep 1 cm clear)";
    } else if (!cache_.disc_may_pass(req.from.position(), req.to.position(), false, o)) {
      empty_reason_ = "no way from home to " + s_.region_label(target_region) + " past the fixed obstacles";
    } else {
      empty_reason_ = "the motion planner found no path from home to " + s_.region_label(target_region) +
                      " for the robot carrying " + name;
    }
    cache_.path_failed(o, target_region, empty_reason_);
    return {};
  }
  PathRec rec;
  rec.path = std::move(*path);
  rec.object = o;
  s_.paths.push_back(std::move(rec));
  uint32_t handle = static_cast<uint32_t>(s_.paths.size() - 1);
  s_.path_index.emplace(std::make_pair(o, target_region), handle);
  return {handle};
}

std::vector<int> Suggesters::needs_first(size_t q) {
  // Where the robot stands to grasp q, and along the path planned to there.
  const Body& b = s_.bodies[q];
  std::vector<int> out =
      s_.movable.collisions(s_.robot_footprint(-1, kPlanningMargin),
                            s_.grasp_pose(static_cast<int>(q), b.pose), {static_cast<int>(q)});
  const uint32_t* known = s_.known_path_handle(q);
  if (!known) return out;
  auto& [version, crossed] = crossed_[*known];
  if (version != s_.version + 1) {
    crossed = bodies_crossed(s_.paths[*known].path, static_cast<int>(q));
    version = s_.version + 1;
  }
  for (int c : crossed) {
    if (std::find(out.begin(), out.end(), c) == out.end()) out.push_back(c);
  }
  return out;
}

bool Suggesters::break_cycles() {
  bool any = false;
  for (size_t q = 0; q < s_.bodies.size(); ++q) {
    const Body& b = s_.bodies[q];
    uint32_t* handle = s_.known_path_handle(q);
    if (!b.present || b.held || !handle) continue;
    // q's path crosses a body that needs q moved first: round every body
    // that does, else round that one alone.
    const std::vector<bool> needs_q = needing(static_cast<int>(q));
    std::vector<int> cycle;
    for (int p : bodies_crossed(s_.paths[*handle].path, static_cast<int>(q)))
      if (needs_q[static_cast<size_t>(p)]) cycle.push_back(p);
    if (cycle.empty()) continue;
    geometry::MotionRequest req = s_.from_home(s_.robot_footprint(static_cast<int>(q), kPlanningMargin),
                                               s_.grasp_pose(static_cast<int>(q), b.pose));
    req.time_limit = 0.2;
    std::optional<Path2> round;
    for (bool all : {true, false}) {
      std::vector<int> crossed_freely;
      for (size_t k = 0; k < s_.bodies.size(); ++k) {
        const bool avoid = all ? needs_q[k] : static_cast<int>(k) == cycle.front();
        if (!avoid) crossed_freely.push_back(static_cast<int>(k));
      }
      req.avoid = {{&s_.layout.fixed, {}}, {&s_.movable, crossed_freely}};
      round = geometry::plan_motion(req);
      if (round) break;
    }
    if (!round) continue;
    PathRec rec;
    rec.path = std::move(*round);
    rec.object = static_cast<int>(q);
    s_.paths.push_back(std::move(rec));
    *handle = static_cast<uint32_t>(s_.paths.size() - 1);
    any = true;
  }
  return any;
}

bool Suggesters::grip_in_use(int q, const uint32_t* but) const {
  for (const auto& [key, handle] : s_.path_index) {
    if (key.first == q && (!but || key.second != *but)) return true;
  }
  return false;
}

bool Suggesters::regrip(int q, int o) {
  if (grip_in_use(q)) return false;
  const Body& b = s_.bodies[static_cast<size_t>(q)];
  const Pose2 now = s_.grasp_pose(q, b.pose);
  std::vector<int> met_now = s_.movable.collisions(s_.robot_footprint(-1, kPlanningMargin), now, {q});
  if (std::find(met_now.begin(), met_now.end(), o) == met_now.end()) return false;
  const GripOption* best = nullptr;
  std::vector<GripOption> options = grip_options(s_, static_cast<size_t>(q));
  for (const GripOption& g : options) {
    if (std::find(g.met.begin(), g.met.end(), o) != g.met.end()) continue;
    if (!best || g.met.size() < best->met.size()) best = &g;
  }
  if (!best) return false;
  s_.bodies[static_cast<size_t>(q)].grip = geometry::relative(b.pose, best->at);
  return true;
}

std::vector<int> Suggesters::bodies_crossed(const Path2& path, int carried, std::vector<int> skip) const {
  skip.push_back(carried);
  return bodies_crossed(path, s_.robot_footprint(carried, kCrossMargin), std::move(skip));
}

std::vector<int> Suggesters::bodies_crossed(const Path2& path, const Footprint& fp,
                                            std::vector<int> skip) const {
  std::vector<int> out;
  for (const Pose2& q : geometry::densify(path, 0.01, 0.02).poses) {
    for (int hit : s_.movable.collisions(fp, q, skip)) {
      out.push_back(hit);
      skip.push_back(hit);
    }
  }
  return out;
}

std::vector<bool> Suggesters::needing(int o, std::vector<int>* through) {
  // Backwards from o over "q needs p moved first": every q that needs o,
  // directly or through others.
  const size_t n = s_.bodies.size();
  std::vector<std::vector<int>> needed_by(n);
  for (size_t q = 0; q < n; ++q) {
    if (static_cast<int>(q) == o || !s_.bodies[q].present || s_.bodies[q].held) continue;
    for (int p : needs_first(q)) needed_by[static_cast<size_t>(p)].push_back(static_cast<int>(q));
  }
  std::vector<bool> out(n, false);
  if (through) through->assign(n, -1);
  std::vector<int> stack{o};
  while (!stack.empty()) {
    int p = stack.back();
    stack.pop_back();
    for (int q : needed_by[static_cast<size_t>(p)]) {
      if (out[static_cast<size_t>(q)]) continue;
      out[static_cast<size_t>(q)] = true;
      if (through) (*through)[static_cast<size_t>(q)] = p;
      stack.push_back(q);
    }
  }
  return out;
}

void Suggesters::around_later_bodies(int o, geometry::MotionRequest req, Path2* path) {
  // Bodies ranked before o, and those the robot touches where it stands
  // at the end (in the way whatever the path), may be crossed; but not a
  // body that needs o moved first (its grasp or its path meets o, or a body
  // that needs o), which would leave each in the other's way.
  std::vector<int> through;
  const std::vector<bool> needs_o = needing(o, &through);
  std::vector<int> crossable{o};
  for (size_t q = 0; q < s_.bodies.size(); ++q) {
    if (static_cast<int>(q) == o || !s_.bodies[q].present || s_.bodies[q].held) continue;
    if (s_.bodies[q].rank < s_.bodies[static_cast<size_t>(o)].rank && !needs_o[q])
      crossable.push_back(static_cast<int>(q));
  }
  for (const Pose2& end : {req.to, req.from}) {
    for (int hit : s_.movable.collisions(req.footprint, end, crossable)) crossable.push_back(hit);
  }
  // Later bodies the path crosses are then avoided a few at a time: those
  // this path crosses, then also those the new path crosses, and so on
  // (fewer obstacles than all the later bodies at once, so a way around
  // is found more often; each try has a quarter of the first one's budget).
  auto crossed_later = [&](const Path2& p) { return bodies_crossed(p, o, crossable); };
  std::vector<int> avoided;
  for (int round = 0; round < kAroundRounds; ++round) {
    std::vector<int> more = crossed_later(*path);
    if (more.empty()) break;
    avoided.insert(avoided.end(), more.begin(), more.end());
    std::vector<int> others;  // every body but the avoided
    for (size_t q = 0; q < s_.bodies.size(); ++q) {
      if (std::find(avoided.begin(), avoided.end(), static_cast<int>(q)) == avoided.end()) {
        others.push_back(static_cast<int>(q));
      }
    }
    req.avoid = {{&s_.layout.fixed, {}}, {&s_.movable, others}};
    req.time_limit = 0.05;
    auto around = geometry::plan_motion(req);
    if (!around) break;
    *path = std::move(*around);
  }
  // Still across a body that needs o first: round those alone, if that can
  // be done, whatever else it crosses.
  std::vector<int> cycle;
  for (int q : crossed_later(*path)) {
    if (needs_o[static_cast<size_t>(q)]) cycle.push_back(q);
  }
  if (cycle.empty()) return;
  // Along the chain by which such a body needs o (q needs p needs ... o),
  // the first body that needs the next only because the robot, standing to
  // grasp it, meets that one, and whose grip no path uses yet, is held from
  // another side that does not meet it, where it has one.
  bool regripped = false;
  for (int x : cycle) {
    for (int q = x; q != o && q >= 0; q = through[static_cast<size_t>(q)]) {
      if (regrip(q, through[static_cast<size_t>(q)])) {
        regripped = true;
        break;
      }
    }
  }
  if (regripped) {
    const std::vector<bool> still = needing(o);
    cycle.erase(
        std::remove_if(cycle.begin(), cycle.end(), [&](int q) { return !still[static_cast<size_t>(q)]; }),
        cycle.end());
    if (cycle.empty()) return;
  }
  std::vector<int> others;  // all but the bodies that need o first
  for (size_t q = 0; q < s_.bodies.size(); ++q) {
    if (!needs_o[q] || std::find(crossable.begin(), crossable.end(), static_cast<int>(q)) != crossable.end())
      others.push_back(static_cast<int>(q));
  }
  req.avoid = {{&s_.layout.fixed, {}}, {&s_.movable, others}};
  req.time_limit = 0.2;
  if (auto around = geometry::plan_motion(req)) *path = std::move(*around);
}

}  // namespace hpn::stdlib
