// Candidate features (geo_features.h).
#include "stdlib/geo_features.h"

#include <algorithm>
#include <cmath>
#include <functional>

namespace hpn::stdlib {
namespace {

double dist(const Vec2& a, const Vec2& b) { return std::hypot(a.x() - b.x(), a.y() - b.y()); }

Vec2 at(const Pose2& p) { return Vec2(p.x, p.y); }

// The candidate's point: a footprint's pose, else its region's box centre.
Vec2 point_of(const RegionRec& r) {
  if (r.owner >= 0) return at(r.pose);
  geometry::Box2 b = r.area.bounds();
  return Vec2((b.lo.x() + b.hi.x()) / 2, (b.lo.y() + b.hi.y()) / 2);
}

}  // namespace

const std::vector<std::string>& feature_names() {
  static const std::vector<std::string> names{
      "suggester",     // the suggester, by its Builtin number
      "rank",          // the hand-written order's place, 0 first
      "candidates",    // how many the call gave
      "from_body",     // m from the body's place now (path: its length)
      "from_home",     // m from the robot's home (path: from its end)
      "to_wall",       // m to the workspace's bounding box (path: 0)
      "nearest_body",  // m to the nearest other body that is down (capped at 5)
      "bodies_near",   // other bodies down within 0.6 m (path: bodies its swept volume meets)
  };
  return names;
}

std::vector<float> candidate_features(const Scene& s, Builtin which, int o, uint32_t handle, bool path,
                                      size_t rank, size_t n) {
  std::vector<float> f{static_cast<float>(static_cast<int>(which)), static_cast<float>(rank),
                       static_cast<float>(n)};
  const Body* body = o >= 0 && static_cast<size_t>(o) < s.bodies.size() ? &s.bodies[o] : nullptr;
  if (path) {
    const PathRec& p = s.paths[handle];
    double length = geometry::path_length(p.path);
    Vec2 end = p.path.poses.empty() ? at(s.layout.home) : at(p.path.poses.back());
    double crossed = 0;
    if (p.swept) {
      for (size_t q = 0; q < s.bodies.size(); ++q) {
        if (static_cast<int>(q) != p.object && s.bodies[q].present && !s.bodies[q].held &&
            p.swept->overlaps(s.footprint_region(static_cast<int>(q))))
          ++crossed;
      }
    }
    f.insert(f.end(), {static_cast<float>(length), static_cast<float>(dist(end, at(s.layout.home))), 0.0f,
                       0.0f, static_cast<float>(crossed)});
    return f;
  }
  const RegionRec& r = s.regions[handle];
  Vec2 c = point_of(r);
  geometry::Box2 ws = s.layout.bounds;
  double wall = std::min({c.x() - ws.lo.x(), ws.hi.x() - c.x(), c.y() - ws.lo.y(), ws.hi.y() - c.y()});
  double nearest = 5;
  int near = 0;
  for (size_t q = 0; q < s.bodies.size(); ++q) {
    const Body& b = s.bodies[q];
    if (static_cast<int>(q) == o || !b.present || b.held) continue;
    double d = dist(c, at(b.pose));
    nearest = std::min(nearest, d);
    near += d < 0.6;
  }
  f.insert(f.end(), {static_cast<float>(body ? dist(c, at(body->pose)) : 0),
                     static_cast<float>(dist(c, at(s.layout.home))), static_cast<float>(wall),
                     static_cast<float>(nearest), static_cast<float>(near)});
  return f;
}

void rank_candidates(Scene& s, Builtin which, int o, std::vector<uint32_t>* handles, bool paths,
                     const CandidateScorer& ranker, std::vector<SuggestionCall>* calls) {
  if (!ranker && !calls) return;
  const size_t n = handles->size();
  std::vector<std::vector<float>> features;
  features.reserve(n);
  for (size_t i = 0; i < n; ++i)
    features.push_back(candidate_features(s, which, o, (*handles)[i], paths, i, n));
  if (ranker && n > 1) {
    std::vector<double> score = ranker(features);
    std::vector<size_t> order(n);
    for (size_t i = 0; i < n; ++i) order[i] = i;
    std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return score[a] > score[b]; });
    std::vector<uint32_t> h;
    std::vector<std::vector<float>> f;
    for (size_t i : order) {
      h.push_back((*handles)[i]);
      f.push_back(std::move(features[i]));
    }
    *handles = std::move(h);
    features = std::move(f);
  }
  if (!calls) return;
  SuggestionCall c;
  c.suggester = builtin_signatures()[static_cast<size_t>(which)].name;
  c.body = o >= 0 ? s.name(o) : "";
  for (uint32_t h : *handles) c.candidates.push_back(paths ? s.path_value(h) : s.region_value(h));
  c.features = std::move(features);
  calls->push_back(std::move(c));
}

}  // namespace hpn::stdlib
