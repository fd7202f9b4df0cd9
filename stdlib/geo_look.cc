// The partially observed geometric world (BELIEF.md, docs/belief.md): the
// truth drawn from the problem's priors, the belief kept beside it, the
// believed tests (a body inside a region with the confidence), the `look`
// primitive, and where to look (suggest_looks). What the planner sees of an
// uncertain body is its most likely mode (bodies_[o].pose); the primitives
// are checked against the true poses (truth_scene_).
#include <algorithm>
#include <cmath>

#include "ir/stdlib_signatures.h"
#include "stdlib/geo_world.h"

namespace hpn::stdlib {

using planner::ExecResult;

namespace {
constexpr int kTruthDraws = 1000;  // redraws of a true pose that meets something, before giving up
constexpr double kLookSpread = 3;  // a look region covers a mode's footprint grown by this many deviations
}  // namespace

bool GeometricWorld::build_belief(const WorldOptions& options, std::vector<WorldIssue>* issues) {
  const ir::WorldSpec& ws = m_.problem.world;
  truth_.assign(bodies_.size(), Pose2{});
  for (size_t o = 0; o < bodies_.size(); ++o) truth_[o] = bodies_[o].pose;
  if (!ws.uncertain()) return true;
  // No belief grows wider than the workspace (a miss doubles a deviation).
  geometry::Box2 box = workspace_.bounds();
  const double box_size = std::max((box.hi - box.lo).norm(), 0.1);
  belief_ = std::make_unique<Belief>(ws.belief, options.seed, box_size);
  beliefs_.assign(bodies_.size(), BodyBelief{});
  auto name_of = [&](size_t o) { return m_.name(m_.problem.objects[o].name); };
  size_t before = issues->size();
  for (const auto& b : ws.bodies) {
    size_t o = b.object.index();
    BodyBelief& bb = beliefs_[o];
    if (b.prior.empty()) {
      bb = BodyBelief::at(bodies_[o].pose.position(), std::min(b.sigma, box_size));
      continue;
    }
    for (const auto& c : b.prior) {
      bb.modes.push_back(BeliefMode{Vec2(c.pose.x, c.pose.y), 0, c.p});
      Pose2 at{c.pose.x, c.pose.y, bodies_[o].pose.theta};
      Region fp = Region::from_polygon(geometry::transformed(bodies_[o].shape, at));
      if (!workspace_.contains(fp)) {
        issues->push_back({c.loc, "a prior pose of body '" + name_of(o) + "' is not inside the workspace"});
      } else if (fp.overlaps(obstacle_region_)) {
        issues->push_back({c.loc, "a prior pose of body '" + name_of(o) + "' lies in a fixed obstacle"});
      }
    }
    sync_view(static_cast<int>(o));
  }
  if (issues->size() != before) return false;
  // The truth: known bodies where they are, then each uncertain one drawn
  // (seeded), drawn again while it would meet an obstacle, the boundary or
  // a body drawn before it.
  for (const auto& b : ws.bodies) {
    if (!b.uncertain()) truth_scene_.add(static_cast<int>(b.object.index()), body_shape_at(b.object.index()));
  }
  for (const auto& b : ws.bodies) {
    if (!b.uncertain()) continue;
    size_t o = b.object.index();
    Footprint fp({bodies_[o].shape});
    bool found = false;
    for (int k = 0; k < kTruthDraws && !found; ++k) {
      Pose2 p = bodies_[o].pose;
      if (!b.prior.empty()) {
        double u = belief_->uniform(), acc = 0;
        size_t pick = b.prior.size() - 1;
        for (size_t i = 0; i < b.prior.size(); ++i) {
          acc += b.prior[i].p;
          if (u < acc) {
            pick = i;
            break;
          }
        }
        p.x = b.prior[pick].pose.x, p.y = b.prior[pick].pose.y;
      } else {
        p.x = b.pose.x + b.sigma * belief_->normal();
        p.y = b.pose.y + b.sigma * belief_->normal();
      }
      Region at = Region::from_polygon(geometry::transformed(bodies_[o].shape, p));
      if (!workspace_.contains(at) || fixed_.collides(fp, p) || truth_scene_.collides(fp, p)) continue;
      truth_[o] = p;
      found = true;
    }
    if (!found) {
      issues->push_back(
          {b.loc, "no pose drawn for body '" + name_of(o) + "' is clear of the obstacles and bodies"});
      return false;
    }
    truth_scene_.add(static_cast<int>(o), geometry::transformed(bodies_[o].shape, truth_[o]));
  }
  return true;
}

size_t GeometricWorld::view_mode(int o) const {
  const BodyBelief& bb = beliefs_[static_cast<size_t>(o)];
  // The most likely mode; of equally likely ones, the nearest home.
  size_t best = bb.most_likely();
  for (size_t i = 0; i < bb.modes.size(); ++i) {
    if (std::fabs(bb.modes[i].w - bb.modes[best].w) <= 1e-9 &&
        (bb.modes[i].mean - home_.position()).norm() < (bb.modes[best].mean - home_.position()).norm() - 1e-9)
      best = i;
  }
  return best;
}

void GeometricWorld::sync_view(int o) {
  Body& b = bodies_[static_cast<size_t>(o)];
  const BodyBelief& bb = beliefs_[static_cast<size_t>(o)];
  if (bb.modes.empty()) return;
  size_t best = view_mode(o);
  Vec2 p = bb.modes[best].mean;
  if (p.x() == b.pose.x && p.y() == b.pose.y) return;
  b.pose.x = p.x();
  b.pose.y = p.y();
  // (While the world is built, before the bodies enter the scene, only the pose.)
  if (!b.held && movable_.size() > 0) {
    movable_.remove(o);
    movable_.add(o, body_shape_at(static_cast<size_t>(o)));
    regrip(o);
  }
}

Pose2 GeometricWorld::view_pose(int o, const Pose2& at) const {
  const Pose2 grasp = grasp_pose(o, at);
  auto radius = [](const Polygon2& p) {
    double r = 0;
    for (const auto& v : p.pts) r = std::max(r, v.norm());
    return r;
  };
  const double body = radius(bodies_[static_cast<size_t>(o)].shape), robot = radius(robot_shape_);
  Vec2 d = grasp.position() - at.position();
  Vec2 away = d.norm() > 1e-6 ? Vec2(d / d.norm()) : Vec2(home_.position() - at.position());
  if (away.norm() < 1e-9) return grasp;
  away.normalize();
  // Far enough that neither the robot nor the body it would carry meets the place.
  const double back = (d.norm() > 1e-6 ? 2 * body : robot + 2 * body) + 0.05;
  const Footprint carrying = robot_footprint(o, kPlanningMargin);
  const double range = m_.problem.world.belief.range;
  for (double turn : {0.0, M_PI / 4, -M_PI / 4, M_PI / 2, -M_PI / 2}) {
    Vec2 u(away.x() * std::cos(turn) - away.y() * std::sin(turn),
           away.x() * std::sin(turn) + away.y() * std::cos(turn));
    Pose2 p{grasp.x + back * u.x(), grasp.y + back * u.y(), grasp.theta};
    if ((p.position() - at.position()).norm() > range) continue;
    if (!fixed_.collides(carrying, p)) return p;
  }
  return grasp;
}

void GeometricWorld::regrip(int o) {
  // The grip was chosen where the body was first believed to be; where it
  // is believed now, standing so may meet a wall. Then it takes the first
  // grip option clear there, and forgets the paths planned with the old one.
  Body& b = bodies_[static_cast<size_t>(o)];
  if (!fixed_.collides(robot_footprint(-1, kReachMargin), grasp_pose(o, b.pose))) return;
  std::vector<GripOption> options = grip_options(static_cast<size_t>(o));
  if (options.empty()) return;
  b.grip = geometry::relative(b.pose, options.front().at);
  for (auto it = path_index_.begin(); it != path_index_.end();) {
    it = it->first.first == o ? path_index_.erase(it) : std::next(it);
  }
  failed_paths_.clear();
}

double GeometricWorld::probability(int o, uint32_t region, bool inside) const {
  const BodyBelief& bb = beliefs_[static_cast<size_t>(o)];
  const RegionRec& r = regions_[region];
  if (inside && r.owner == o) return belief_->grasp_probability(bb, r.pose.position());
  double p = 0;
  for (const auto& m : bb.modes) {
    if (mode_counts(o, m, region, inside)) p += m.w;
  }
  return p;
}

bool GeometricWorld::mode_counts(int o, const BeliefMode& m, uint32_t region, bool inside) const {
  // At the mean and at eight points of the mode's confidence circle: all
  // inside, or any meeting.
  const double theta = bodies_[static_cast<size_t>(o)].pose.theta;
  const double rho = belief_->radius(m.sigma);
  for (int k = 0; k < (rho > 0 ? 9 : 1); ++k) {
    double a = (k - 1) * M_PI / 4;
    Pose2 at{m.mean.x() + (k ? rho * std::cos(a) : 0), m.mean.y() + (k ? rho * std::sin(a) : 0), theta};
    bool v = inside ? in_region_at(o, at, region) : overlaps_at(o, at, region);
    if (v != inside) return !inside;
  }
  return inside;
}

bool GeometricWorld::may_look_for(int o) {
  const std::string name = m_.name(m_.problem.objects[static_cast<size_t>(o)].name);
  if (!belief_ || !beliefs_[static_cast<size_t>(o)].uncertain()) {
    empty_reason_ = "the pose of '" + name + "' is known";
    return false;
  }
  if (bodies_[static_cast<size_t>(o)].held) {
    empty_reason_ = "'" + name + "' is held";
    return false;
  }
  return true;
}

ValueId GeometricWorld::test_true(ir::BuiltinId test, const std::vector<ValueId>& args) {
  if (!belief_) return this->test(test, args);
  std::vector<Pose2> view(bodies_.size());
  for (size_t o = 0; o < bodies_.size(); ++o) {
    view[o] = bodies_[o].pose;
    if (!bodies_[o].held) bodies_[o].pose = truth_[o];
  }
  truth_mode_ = true;
  ValueId v = this->test(test, args);
  truth_mode_ = false;
  for (size_t o = 0; o < bodies_.size(); ++o) bodies_[o].pose = view[o];
  return v;
}

double GeometricWorld::believed(ir::BuiltinId test, const std::vector<ValueId>& args) {
  // The probability that the test answers true: the truth's answer where
  // nothing it reads is uncertain.
  if (!belief_) return this->test(test, args) == planner::kTrue ? 1 : 0;
  Builtin which = builtin_of(test);
  auto plain = [&] { return test_true(test, args) == planner::kTrue ? 1.0 : 0.0; };
  if (which == Builtin::kClearExcept) {
    uint32_t r = region_of(args[0]);
    if (r == UINT32_MAX) return 0;
    std::vector<int> except;
    for (ValueId e : task_.values.get(args[1]).elems) except.push_back(object_of(e));
    double p = 1;
    for (size_t q = 0; q < bodies_.size(); ++q) {
      if (!bodies_[q].present || bodies_[q].held) continue;
      if (std::find(except.begin(), except.end(), static_cast<int>(q)) != except.end()) continue;
      p *= beliefs_[q].uncertain() ? 1 - probability(static_cast<int>(q), r, false)
                                   : (overlaps_at(static_cast<int>(q), bodies_[q].pose, r) ? 0 : 1);
    }
    return p;
  }
  if (which != Builtin::kInRegion && which != Builtin::kOverlaps) return plain();
  int o = object_of(args[0]);
  uint32_t r = region_of(args[1]);
  if (o < 0 || r == UINT32_MAX || bodies_[static_cast<size_t>(o)].held ||
      !beliefs_[static_cast<size_t>(o)].uncertain())
    return plain();
  return probability(o, r, which == Builtin::kInRegion);
}

std::vector<uint32_t> GeometricWorld::suggest_looks(int o, uint32_t region) {
  if (!may_look_for(o)) return {};
  const std::string name = m_.name(m_.problem.objects[static_cast<size_t>(o)].name);
  const BodyBelief& bb = beliefs_[static_cast<size_t>(o)];
  const RegionRec& r = regions_[region];
  const double theta = bodies_[static_cast<size_t>(o)].pose.theta;
  // A look is planned on the observation that o is where it is looked for:
  // at each of its modes inside the region (for a footprint of o: within
  // the grasp tolerance of its pose), the most likely first, then the
  // likeliest (ties: nearest home). After a miss the most likely mode moves
  // on, and so does the plan.
  std::vector<size_t> modes;
  size_t first = view_mode(o);
  for (size_t i = 0; i < bb.modes.size(); ++i) {
    const auto& m = bb.modes[i];
    Pose2 at{m.mean.x(), m.mean.y(), theta};
    bool fits = r.owner == o ? (m.mean - r.pose.position()).norm() <= belief_->spec().grasp_tolerance + 1e-9
                             : in_region_at(o, at, region);
    if (fits) modes.push_back(i);
  }
  std::stable_sort(modes.begin(), modes.end(), [&](size_t a, size_t b) {
    if ((a == first) != (b == first)) return a == first;
    if (std::fabs(bb.modes[a].w - bb.modes[b].w) > 1e-9) return bb.modes[a].w > bb.modes[b].w;
    return (bb.modes[a].mean - home_.position()).norm() < (bb.modes[b].mean - home_.position()).norm();
  });
  if (modes.size() > 3) modes.resize(3);
  return look_regions(o, modes, "no likely pose of '" + name + "' is there");
}

std::vector<uint32_t> GeometricWorld::suggest_looks_away(int o, uint32_t region) {
  if (!may_look_for(o)) return {};
  const std::string name = m_.name(m_.problem.objects[static_cast<size_t>(o)].name);
  // The modes that meet the region; a look at them is planned on its most
  // likely observation, that o is not there, so only while they are
  // together less likely than not.
  const BodyBelief& bb = beliefs_[static_cast<size_t>(o)];
  std::vector<size_t> modes;
  double w = 0;
  for (size_t i = 0; i < bb.modes.size(); ++i) {
    if (mode_counts(o, bb.modes[i], region, false)) {
      modes.push_back(i);
      w += bb.modes[i].w;
    }
  }
  if (w >= 0.5) {
    empty_reason_ = "'" + name + "' is more likely there than not";
    return {};
  }
  std::stable_sort(modes.begin(), modes.end(),
                   [&](size_t a, size_t b) { return bb.modes[a].w > bb.modes[b].w + 1e-9; });
  if (modes.size() > 3) modes.resize(3);
  return look_regions(o, modes, "no likely pose of '" + name + "' meets it", true);
}

std::vector<uint32_t> GeometricWorld::look_regions(int o, const std::vector<size_t>& modes,
                                                   const std::string& none, bool away) {
  const BodyBelief& bb = beliefs_[static_cast<size_t>(o)];
  const double theta = bodies_[static_cast<size_t>(o)].pose.theta;
  std::vector<uint32_t> out;
  for (size_t i : modes) {
    const auto& m = bb.modes[i];
    Pose2 at{m.mean.x(), m.mean.y(), theta};
    double grow = kLookSpread * m.sigma + 1e-3;
    Region area = Region::from_polygon(geometry::transformed(bodies_[static_cast<size_t>(o)].shape, at))
                      .minkowski(tiny_square(grow));
    uint32_t h = region_handle(std::move(area));
    regions_[h].looks_for = o;
    regions_[h].pose = at;
    regions_[h].look_p = away ? 1 - m.w : m.w;
    out.push_back(h);
  }
  if (out.empty()) empty_reason_ = none;
  return out;
}

std::vector<planner::Sighting> GeometricWorld::sightings() const {
  std::vector<planner::Sighting> out;
  for (const auto& d : last_detections_)
    out.push_back({m_.name(m_.problem.objects[static_cast<size_t>(d.body)].name), d.at.x(), d.at.y()});
  return out;
}

void GeometricWorld::observe_contact() {
  int q = last_hit_;
  last_hit_ = -1;
  if (!belief_ || q < 0 || q >= static_cast<int>(bodies_.size())) return;
  BodyBelief& bb = beliefs_[static_cast<size_t>(q)];
  if (!bb.uncertain()) return;
  const double n = belief_->spec().noise;
  Vec2 z = truth_[static_cast<size_t>(q)].position() + Vec2(n * belief_->normal(), n * belief_->normal());
  belief_->detected(&bb, z);
  sync_view(q);
  ++version_;
}

ExecResult GeometricWorld::look(uint32_t at, uint32_t path) {
  const PathRec& p = paths_[path];
  std::string why;
  Path2 back = p.path;
  std::reverse(back.poses.begin(), back.poses.end());
  // The robot stands where it would grasp the body it looks for, over it
  // or beside it, as a pick's motion does: that body is no obstacle when it
  // is truly there; elsewhere it is one like any other.
  const Region& seen_area = regions_[at].area;
  int excused = -1;
  if (p.object >= 0 && p.object < static_cast<int>(bodies_.size()) &&
      !bodies_[static_cast<size_t>(p.object)].held &&
      Region::from_polygon(geometry::transformed(bodies_[static_cast<size_t>(p.object)].shape,
                                                 truth_[static_cast<size_t>(p.object)]))
          .overlaps(seen_area))
    excused = p.object;
  if (!motion_clear(p.path, held_, excused, &why) || !motion_clear(back, held_, excused, &why)) {
    observe_contact();
    return {false, why + " on the way to look"};
  }
  executed_.push_back({p.path, held_, true});
  executed_.push_back({back, held_, true});
  const Vec2 from = p.path.poses.back().position();
  const Region& seen = regions_[at].area;
  const ir::BeliefSpec& spec = m_.problem.world.belief;
  for (size_t q = 0; q < bodies_.size(); ++q) {
    const Body& b = bodies_[q];
    if (!b.present || b.held) continue;
    bool there = (truth_[q].position() - from).norm() <= spec.range &&
                 Region::from_polygon(geometry::transformed(b.shape, truth_[q])).overlaps(seen);
    bool detected = false;
    if (there && belief_ && belief_->uniform() >= spec.miss) {
      detected = true;
      Vec2 z = truth_[q].position() + Vec2(spec.noise * belief_->normal(), spec.noise * belief_->normal());
      last_detections_.push_back({static_cast<int>(q), z});
      if (beliefs_[q].uncertain()) belief_->detected(&beliefs_[q], z);
    }
    if (!belief_ || detected || !beliefs_[q].uncertain()) continue;
    // Not seen: every mode that lay in view keeps the miss probability.
    std::vector<size_t> looked;
    for (size_t i = 0; i < beliefs_[q].modes.size(); ++i) {
      const auto& m = beliefs_[q].modes[i];
      Pose2 mp{m.mean.x(), m.mean.y(), b.pose.theta};
      if ((m.mean - from).norm() <= spec.range &&
          Region::from_polygon(geometry::transformed(b.shape, mp)).overlaps(seen))
        looked.push_back(i);
    }
    if (!looked.empty()) belief_->missed(&beliefs_[q], looked);
  }
  // Every body seen or missed moves to its most likely mode (one just
  // found is no longer uncertain, and must move too).
  for (size_t q = 0; q < bodies_.size() && belief_; ++q) sync_view(static_cast<int>(q));
  ++version_;
  return {true, ""};
}

}  // namespace hpn::stdlib
