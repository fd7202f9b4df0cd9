// The belief state: the truth drawn from the problem's priors, the belief
// kept beside it, the view of each uncertain body (its most likely mode),
// the believed tests (a body inside a region with the confidence), and what
// the primitives' observations do to it (Bayes' rule, geo_belief.h).
#include "stdlib/geo_belief_state.h"

#include <algorithm>
#include <cmath>

#include "ir/stdlib_signatures.h"
#include "stdlib/geo_grip.h"

namespace hpn::stdlib {

namespace {
constexpr int kTruthDraws = 1000;  // redraws of a true pose that meets something, before giving up
}  // namespace

bool BeliefState::build(const WorldOptions& options, std::vector<WorldIssue>* issues) {
  const ir::WorldSpec& ws = s_.m.problem.world;
  truth_.assign(s_.bodies.size(), Pose2{});
  for (size_t o = 0; o < s_.bodies.size(); ++o) truth_[o] = s_.bodies[o].pose;
  if (!ws.uncertain()) return true;
  // No belief grows wider than the workspace (a miss doubles a deviation).
  geometry::Box2 box = s_.layout.workspace.bounds();
  const double box_size = std::max((box.hi - box.lo).norm(), 0.1);
  belief_ = std::make_unique<Belief>(ws.belief, options.seed, box_size);
  beliefs_.assign(s_.bodies.size(), BodyBelief{});
  auto name_of = [&](size_t o) { return s_.m.name(s_.m.problem.objects[o].name); };
  size_t before = issues->size();
  for (const auto& b : ws.bodies) {
    size_t o = b.object.index();
    BodyBelief& bb = beliefs_[o];
    if (b.prior.empty()) {
      bb = BodyBelief::at(s_.bodies[o].pose.position(), std::min(b.sigma, box_size));
      continue;
    }
    for (const auto& c : b.prior) {
      bb.modes.push_back(BeliefMode{Vec2(c.pose.x, c.pose.y), 0, c.p});
      Pose2 at{c.pose.x, c.pose.y, s_.bodies[o].pose.theta};
      Region fp = Region::from_polygon(geometry::transformed(s_.bodies[o].shape, at));
      if (!s_.layout.workspace.contains(fp)) {
        issues->push_back({c.loc, "a prior pose of body '" + name_of(o) + "' is not inside the workspace"});
      } else if (fp.overlaps(s_.layout.obstacles)) {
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
    if (!b.uncertain())
      truth_scene_.add(static_cast<int>(b.object.index()), s_.body_shape_at(b.object.index()));
  }
  for (const auto& b : ws.bodies) {
    if (!b.uncertain()) continue;
    size_t o = b.object.index();
    Footprint fp({s_.bodies[o].shape});
    bool found = false;
    for (int k = 0; k < kTruthDraws && !found; ++k) {
      Pose2 p = s_.bodies[o].pose;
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
      Region at = Region::from_polygon(geometry::transformed(s_.bodies[o].shape, p));
      if (!s_.layout.workspace.contains(at) || s_.layout.fixed.collides(fp, p) ||
          truth_scene_.collides(fp, p))
        continue;
      truth_[o] = p;
      found = true;
    }
    if (!found) {
      issues->push_back(
          {b.loc, "no pose drawn for body '" + name_of(o) + "' is clear of the obstacles and bodies"});
      return false;
    }
    truth_scene_.add(static_cast<int>(o), geometry::transformed(s_.bodies[o].shape, truth_[o]));
  }
  return true;
}

size_t BeliefState::view_mode(int o) const {
  const BodyBelief& bb = beliefs_[static_cast<size_t>(o)];
  // The most likely mode; of equally likely ones, the nearest home.
  size_t best = bb.most_likely();
  for (size_t i = 0; i < bb.modes.size(); ++i) {
    if (std::fabs(bb.modes[i].w - bb.modes[best].w) <= 1e-9 &&
        (bb.modes[i].mean - s_.layout.home.position()).norm() <
            (bb.modes[best].mean - s_.layout.home.position()).norm() - 1e-9)
      best = i;
  }
  return best;
}

void BeliefState::sync_view(int o) {
  Body& b = s_.bodies[static_cast<size_t>(o)];
  const BodyBelief& bb = beliefs_[static_cast<size_t>(o)];
  if (bb.modes.empty()) return;
  size_t best = view_mode(o);
  Vec2 p = bb.modes[best].mean;
  if (p.x() == b.pose.x && p.y() == b.pose.y) return;
  b.pose.x = p.x();
  b.pose.y = p.y();
  // (While the world is built, before the bodies enter the scene, only the pose.)
  if (!b.held && s_.movable.size() > 0) {
    s_.movable.remove(o);
    s_.movable.add(o, s_.body_shape_at(static_cast<size_t>(o)));
    regrip(o);
  }
}

Pose2 BeliefState::view_pose(int o, const Pose2& at) const {
  const Pose2 grasp = s_.grasp_pose(o, at);
  auto radius = [](const Polygon2& p) {
    double r = 0;
    for (const auto& v : p.pts) r = std::max(r, v.norm());
    return r;
  };
  const double body = radius(s_.bodies[static_cast<size_t>(o)].shape), robot = radius(s_.layout.robot_shape);
  Vec2 d = grasp.position() - at.position();
  Vec2 away = d.norm() > 1e-6 ? Vec2(d / d.norm()) : Vec2(s_.layout.home.position() - at.position());
  if (away.norm() < 1e-9) return grasp;
  away.normalize();
  // Far enough that neither the robot nor the body it would carry meets the place.
  const double back = (d.norm() > 1e-6 ? 2 * body : robot + 2 * body) + 0.05;
  const Footprint carrying = s_.robot_footprint(o, kPlanningMargin);
  const double range = s_.m.problem.world.belief.range;
  for (double turn : {0.0, M_PI / 4, -M_PI / 4, M_PI / 2, -M_PI / 2}) {
    Vec2 u(away.x() * std::cos(turn) - away.y() * std::sin(turn),
           away.x() * std::sin(turn) + away.y() * std::cos(turn));
    Pose2 p{grasp.x + back * u.x(), grasp.y + back * u.y(), grasp.theta};
    if ((p.position() - at.position()).norm() > range) continue;
    if (!s_.layout.fixed.collides(carrying, p)) return p;
  }
  return grasp;
}

void BeliefState::regrip(int o) {
  // The grip was chosen where the body was first believed to be; where it
  // is believed now, standing so may meet a wall. Then it takes the first
  // grip option clear there, and forgets the paths planned with the old one.
  Body& b = s_.bodies[static_cast<size_t>(o)];
  if (!s_.layout.fixed.collides(s_.robot_footprint(-1, kReachMargin), s_.grasp_pose(o, b.pose))) return;
  std::vector<GripOption> options = grip_options(s_, static_cast<size_t>(o));
  if (options.empty()) return;
  b.grip = geometry::relative(b.pose, options.front().at);
  for (auto it = s_.path_index.begin(); it != s_.path_index.end();) {
    it = it->first.first == o ? s_.path_index.erase(it) : std::next(it);
  }
  cache_.forget_failed_paths();
}

double BeliefState::probability(int o, uint32_t region, bool inside) const {
  const BodyBelief& bb = beliefs_[static_cast<size_t>(o)];
  const RegionRec& r = s_.regions[region];
  if (inside && r.owner == o) return belief_->grasp_probability(bb, r.pose.position());
  double p = 0;
  for (const auto& m : bb.modes) {
    if (mode_counts(o, m, region, inside)) p += m.w;
  }
  return p;
}

bool BeliefState::mode_counts(int o, const BeliefMode& m, uint32_t region, bool inside) const {
  // At the mean and at eight points of the mode's confidence circle: all
  // inside, or any meeting.
  const double theta = s_.bodies[static_cast<size_t>(o)].pose.theta;
  const double rho = belief_->radius(m.sigma);
  for (int k = 0; k < (rho > 0 ? 9 : 1); ++k) {
    double a = (k - 1) * M_PI / 4;
    Pose2 at{m.mean.x() + (k ? rho * std::cos(a) : 0), m.mean.y() + (k ? rho * std::sin(a) : 0), theta};
    bool v = inside ? s_.in_region_at(o, at, region) : s_.overlaps_at(o, at, region);
    if (v != inside) return !inside;
  }
  return inside;
}

bool BeliefState::in_region(int o, uint32_t region) const {
  const Body& b = s_.bodies[static_cast<size_t>(o)];
  if (!b.present || b.held) return false;
  if (belief_ && !truth_mode_ && beliefs_[static_cast<size_t>(o)].uncertain()) {
    // Inside a footprint of o: where a grasp aimed at it would find o.
    double bar = s_.regions[region].owner == o ? belief_->grasp_confidence() : belief_->spec().confidence;
    return probability(o, region, true) >= bar - 1e-12;
  }
  return s_.in_region_at(o, b.pose, region);
}

bool BeliefState::overlaps(int o, uint32_t region) const {
  const Body& b = s_.bodies[static_cast<size_t>(o)];
  if (!b.present || b.held) return false;
  if (belief_ && !truth_mode_ && beliefs_[static_cast<size_t>(o)].uncertain())
    return probability(o, region, false) > 1 - belief_->spec().confidence + 1e-12;
  return s_.overlaps_at(o, b.pose, region);
}

bool BeliefState::clear_except(uint32_t region, const std::vector<int>& except) const {
  for (size_t o = 0; o < s_.bodies.size(); ++o) {
    if (!s_.bodies[o].present || s_.bodies[o].held) continue;
    if (std::find(except.begin(), except.end(), static_cast<int>(o)) != except.end()) continue;
    if (overlaps(static_cast<int>(o), region)) return false;
  }
  return true;
}

double BeliefState::believed(ir::BuiltinId test, const std::vector<ValueId>& args,
                             const std::function<double()>& plain) const {
  // The probability that the test answers true: the truth's answer where
  // nothing it reads is uncertain.
  Builtin which = builtin_of(test);
  if (which == Builtin::kClearExcept) {
    uint32_t r = s_.region_of(args[0]);
    if (r == UINT32_MAX) return 0;
    std::vector<int> except;
    for (ValueId e : s_.task.values.get(args[1]).elems) except.push_back(s_.object_of(e));
    double p = 1;
    for (size_t q = 0; q < s_.bodies.size(); ++q) {
      if (!s_.bodies[q].present || s_.bodies[q].held) continue;
      if (std::find(except.begin(), except.end(), static_cast<int>(q)) != except.end()) continue;
      p *= beliefs_[q].uncertain() ? 1 - probability(static_cast<int>(q), r, false)
                                   : (s_.overlaps_at(static_cast<int>(q), s_.bodies[q].pose, r) ? 0 : 1);
    }
    return p;
  }
  if (which != Builtin::kInRegion && which != Builtin::kOverlaps) return plain();
  int o = s_.object_of(args[0]);
  uint32_t r = s_.region_of(args[1]);
  if (o < 0 || r == UINT32_MAX || s_.bodies[static_cast<size_t>(o)].held ||
      !beliefs_[static_cast<size_t>(o)].uncertain())
    return plain();
  return probability(o, r, which == Builtin::kInRegion);
}

std::vector<planner::Sighting> BeliefState::sightings() const {
  std::vector<planner::Sighting> out;
  for (const auto& d : last_detections_)
    out.push_back({s_.m.name(s_.m.problem.objects[static_cast<size_t>(d.body)].name), d.at.x(), d.at.y()});
  return out;
}

void BeliefState::observe_contact(int q) {
  if (!belief_ || q < 0 || q >= static_cast<int>(s_.bodies.size())) return;
  BodyBelief& bb = beliefs_[static_cast<size_t>(q)];
  if (!bb.uncertain()) return;
  const double n = belief_->spec().noise;
  Vec2 z = truth_[static_cast<size_t>(q)].position() + Vec2(n * belief_->normal(), n * belief_->normal());
  belief_->detected(&bb, z);
  sync_view(q);
  ++s_.version;
}

ValueId BeliefState::with_truth(const std::function<ValueId()>& plain) {
  std::vector<Body>& bodies = s_.bodies;
  std::vector<Pose2> view(bodies.size());
  for (size_t o = 0; o < bodies.size(); ++o) {
    view[o] = bodies[o].pose;
    if (!bodies[o].held) bodies[o].pose = truth_[o];
  }
  truth_mode_ = true;
  ValueId v = plain();
  truth_mode_ = false;
  for (size_t o = 0; o < bodies.size(); ++o) bodies[o].pose = view[o];
  return v;
}

void BeliefState::picked(int o) {
  if (belief_) truth_scene_.remove(o);
}

void BeliefState::placed(int o, const Pose2& placement, double slip) {
  if (!belief_) return;
  // Where it came to rest is known to within the place's own accuracy:
  // exactly without slips, else about the placement, half the slip wide.
  Body& b = s_.bodies[static_cast<size_t>(o)];
  const Pose2 rest = b.pose;
  truth_[static_cast<size_t>(o)] = rest;
  truth_scene_.add(o, s_.body_shape_at(static_cast<size_t>(o)));
  beliefs_[static_cast<size_t>(o)] =
      slip > 0 ? BodyBelief::at(placement.position(), slip / 2) : BodyBelief::at(rest.position());
  b.pose = slip > 0 ? placement : rest;
}

void BeliefState::grasp_missed(int o, const Vec2& aim) {
  belief_->grasp_failed(&beliefs_[static_cast<size_t>(o)], aim);
  sync_view(o);
}

void BeliefState::look_from(const Vec2& from, const Region& seen) {
  const ir::BeliefSpec& spec = s_.m.problem.world.belief;
  for (size_t q = 0; q < s_.bodies.size(); ++q) {
    const Body& b = s_.bodies[q];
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
  for (size_t q = 0; q < s_.bodies.size() && belief_; ++q) sync_view(static_cast<int>(q));
}

}  // namespace hpn::stdlib
