// The belief's arithmetic: Bayes' rule over modes, Kalman updates, the
// confidence radius. See geo_belief.h.
#include "stdlib/geo_belief.h"

#include <algorithm>
#include <cmath>

namespace hpn::stdlib {

using geometry::Vec2;

size_t BodyBelief::most_likely() const {
  size_t best = 0;
  for (size_t i = 1; i < modes.size(); ++i) {
    if (modes[i].w > modes[best].w + 1e-9) best = i;
  }
  return best;
}

BodyBelief BodyBelief::at(const Vec2& p, double sigma) {
  BodyBelief b;
  b.modes.push_back(BeliefMode{p, sigma, 1});
  return b;
}

Belief::Belief(const ir::BeliefSpec& spec, uint64_t seed, double max_sigma)
    : spec_(spec),
      k_(spec.confidence >= 1 ? 1e9 : std::sqrt(-2 * std::log(1 - spec.confidence))),
      max_sigma_(max_sigma),
      rng_(seed * 0x9E3779B97F4A7C15ull + 0x5EED) {}

double Belief::normal() {
  // Box-Muller on two uniform draws; 1 - u keeps the logarithm finite.
  double u = 1 - uniform(), v = uniform();
  return std::sqrt(-2 * std::log(u)) * std::cos(2 * M_PI * v);
}

geometry::Vec2 Belief::grasp_aim(const BodyBelief& b, const Vec2& at) const {
  const BeliefMode* best = nullptr;
  for (const auto& m : b.modes) {
    if ((m.mean - at).norm() <= spec_.grasp_tolerance + 1e-9 && (!best || m.w > best->w + 1e-9)) best = &m;
  }
  return best ? best->mean : at;
}

double Belief::grasp_probability(const BodyBelief& b, const Vec2& at) const {
  const double t = spec_.grasp_tolerance;
  double p = 0;
  for (const auto& m : b.modes) {
    if ((m.mean - at).norm() > t + 1e-9) continue;
    p += m.sigma == 0 ? m.w : m.w * (1 - std::exp(-t * t / (2 * m.sigma * m.sigma)));
  }
  return p;
}

void Belief::normalise(BodyBelief* b) {
  double sum = 0;
  for (const auto& m : b->modes) sum += m.w;
  if (!(sum > 0)) {  // nothing is left likely: the callers keep what was believed
    b->modes.clear();
    return;
  }
  std::vector<BeliefMode> kept;
  for (auto m : b->modes) {
    m.w /= sum;
    if (m.w > 1e-12) kept.push_back(m);
  }
  b->modes = std::move(kept);
}

void Belief::detected(BodyBelief* b, const Vec2& z) const {
  const double n2 = spec_.noise * spec_.noise;
  BodyBelief before = *b;
  // Log-likelihoods first, so that far modes lose to near ones rather than
  // all underflowing to 0 together.
  std::vector<double> ll(b->modes.size());
  double best = -INFINITY;
  for (size_t i = 0; i < b->modes.size(); ++i) {
    const auto& m = b->modes[i];
    double var = m.sigma * m.sigma + n2;
    double d2 = (z - m.mean).squaredNorm();
    ll[i] = var > 0 ? -d2 / (2 * var) - std::log(var) : (d2 < 1e-12 ? 0 : -INFINITY);
    if (m.w > 0) ll[i] += std::log(m.w);
    best = std::max(best, ll[i]);
  }
  for (size_t i = 0; i < b->modes.size(); ++i) {
    auto& m = b->modes[i];
    m.w = std::isfinite(best) ? std::exp(ll[i] - best) : 0;
    double s2 = m.sigma * m.sigma;
    if (s2 > 0) {
      double gain = s2 / (s2 + n2);
      m.mean = m.mean + gain * (z - m.mean);
      m.sigma = std::sqrt(s2 * n2 / (s2 + n2));
    }
  }
  if (!std::isfinite(best)) {
    // No mode could have given z (a noiseless sensor, exact modes elsewhere):
    // the body is where it was seen.
    *b = BodyBelief::at(z, 0);
    return;
  }
  normalise(b);
  if (b->modes.empty()) *b = before;
}

void Belief::missed(BodyBelief* b, const std::vector<size_t>& looked) const {
  for (size_t i : looked) {
    if (i >= b->modes.size()) continue;
    auto& m = b->modes[i];
    m.w *= spec_.miss;
    if (m.sigma > 0) {
      // What is left of a spread mode: the body missed there, or lying
      // outside what was seen; both keep it, wider.
      m.w = std::max(m.w, 1e-3);
      m.sigma = std::min(2 * m.sigma, max_sigma_);
    }
  }
  BodyBelief before = *b;
  normalise(b);
  if (b->modes.empty()) *b = before;
}

void Belief::grasp_failed(BodyBelief* b, const Vec2& aim) const {
  const double t = spec_.grasp_tolerance;
  BodyBelief before = *b;
  for (auto& m : b->modes) {
    double d = (m.mean - aim).norm();
    if (m.sigma == 0) {
      if (d <= t + 1e-9) m.w = 0;
    } else if (d <= t + 3 * m.sigma) {
      m.sigma = std::min(std::max(2 * m.sigma, 2 * t), max_sigma_);
    }
  }
  normalise(b);
  if (b->modes.empty()) *b = before;
}

}  // namespace hpn::stdlib
