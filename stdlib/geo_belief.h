// What the robot believes of the poses it does not know (BELIEF.md,
// docs/belief.md): per body a mixture of modes, each a mean position with a
// standard deviation in x and y (0: exactly there) and a weight. A Gaussian
// pose is one mode; a discrete prior one mode per pose, of standard deviation
// 0. The updates are Bayes' rule: a detection weighs each mode by how likely
// it makes the reported position and Kalman-updates it; a miss keeps the
// miss probability of each mode looked at; a failed grasp rules out the modes
// it was aimed at. Orientation is always known. Geometry-free: the world
// (geo_world.h) says which modes a look saw and where a body is truly.
#pragma once
#include <algorithm>
#include <cstdint>
#include <random>
#include <vector>

#include "geometry/types.h"
#include "ir/module.h"

namespace hpn::stdlib {

struct BeliefMode {
  geometry::Vec2 mean;
  double sigma = 0;
  double w = 1;
};

struct BodyBelief {
  std::vector<BeliefMode> modes;  // weights sum to 1
  // More than one mode, or one with a spread: the body's pose is not known.
  bool uncertain() const { return modes.size() > 1 || (modes.size() == 1 && modes[0].sigma > 0); }
  // The mode the planner assumes: the most likely, and of those equally
  // likely within 1e-9 the first.
  size_t most_likely() const;
  // The body known to be at p, within sigma.
  static BodyBelief at(const geometry::Vec2& p, double sigma = 0);
};

// One body seen by a look: its name's index and the reported position.
struct Detection {
  int body = -1;
  geometry::Vec2 at;
};

class Belief {
 public:
  // `max_sigma`: no deviation grows beyond it (the workspace's size).
  Belief(const ir::BeliefSpec& spec, uint64_t seed, double max_sigma = 1e3);

  const ir::BeliefSpec& spec() const { return spec_; }
  // A draw in [0, 1) and a standard normal draw, the same on every platform.
  double uniform() { return static_cast<double>(rng_() >> 11) * 0x1.0p-53; }
  double normal();

  // How far, in standard deviations, a mode must stay inside a region (or
  // clear of it) to be counted as inside (clear) with the confidence:
  // sqrt(-2 ln(1 - C)), the radius a 2-D isotropic Gaussian stays within
  // with probability C.
  double radius(double sigma) const { return sigma * k_; }
  // The probability with which a grasp is tried: kGraspConfidence, or the
  // problem's confidence where it is lower. A grasp that misses costs a step
  // and a look, fewer in expectation than the looks it takes to be surer.
  static constexpr double kGraspConfidence = 0.8;
  double grasp_confidence() const { return std::min(kGraspConfidence, spec_.confidence); }
  // A grasp planned at `at` closes where the body is believed to be, when
  // that is within the grasp tolerance of `at`: the mean of the likeliest
  // mode there (`at` itself when none is). It succeeds when the body truly
  // lies within the tolerance of that aim.
  geometry::Vec2 grasp_aim(const BodyBelief& b, const geometry::Vec2& at) const;
  // The probability that it does: the weight of each mode within the
  // tolerance of `at` times the probability that a 2-D Gaussian about its
  // mean stays within the tolerance of it.
  double grasp_probability(const BodyBelief& b, const geometry::Vec2& at) const;

  // A detection at z with the sensor's noise: Bayes' rule over the modes
  // (each weighed by the likelihood of z), then each mode's Kalman update.
  void detected(BodyBelief* b, const geometry::Vec2& z) const;
  // A look that saw modes `looked` (indices) and not the body: each keeps
  // `miss` times its weight; a spread mode also widens (it may lie outside
  // what was seen), doubling its deviation. Then the weights are normalised.
  void missed(BodyBelief* b, const std::vector<size_t>& looked) const;
  // A grasp aimed at `aim` that found nothing within the tolerance: exact
  // modes within the tolerance of it are ruled out, spread modes near it
  // widen to at least twice the tolerance.
  void grasp_failed(BodyBelief* b, const geometry::Vec2& aim) const;

 private:
  static void normalise(BodyBelief* b);
  ir::BeliefSpec spec_;
  double k_;
  double max_sigma_;
  std::mt19937_64 rng_;
};

}  // namespace hpn::stdlib
