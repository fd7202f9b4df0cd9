// Where to look for a body whose pose is not known (BELIEF.md): regions
// about the modes of its belief, planned on seeing it there (suggest_looks)
// or on not seeing it (suggest_looks_away).
#include <algorithm>
#include <cmath>

#include "stdlib/geo_suggesters.h"

namespace hpn::stdlib {

namespace {
constexpr double kLookSpread = 3;  // a look region covers a mode's footprint grown by this many deviations
}  // namespace

bool Suggesters::may_look_for(int o) {
  const std::string name = s_.m.name(s_.m.problem.objects[static_cast<size_t>(o)].name);
  if (!bs_.belief() || !bs_.beliefs()[static_cast<size_t>(o)].uncertain()) {
    empty_reason_ = "the pose of '" + name + "' is known";
    return false;
  }
  if (s_.bodies[static_cast<size_t>(o)].held) {
    empty_reason_ = "'" + name + "' is held";
    return false;
  }
  return true;
}

std::vector<uint32_t> Suggesters::suggest_looks(int o, uint32_t region) {
  if (!may_look_for(o)) return {};
  const std::string name = s_.m.name(s_.m.problem.objects[static_cast<size_t>(o)].name);
  const BodyBelief& bb = bs_.beliefs()[static_cast<size_t>(o)];
  const RegionRec& r = s_.regions[region];
  const double theta = s_.bodies[static_cast<size_t>(o)].pose.theta;
  // A look is planned on the observation that o is where it is looked for:
  // at each of its modes inside the region (for a footprint of o: within
  // the grasp tolerance of its pose), the most likely first, then the
  // likeliest (ties: nearest home). After a miss the most likely mode moves
  // on, and so does the plan.
  std::vector<size_t> modes;
  size_t first = bs_.view_mode(o);
  for (size_t i = 0; i < bb.modes.size(); ++i) {
    const auto& m = bb.modes[i];
    Pose2 at{m.mean.x(), m.mean.y(), theta};
    bool fits = r.owner == o
                    ? (m.mean - r.pose.position()).norm() <= bs_.belief()->spec().grasp_tolerance + 1e-9
                    : s_.in_region_at(o, at, region);
    if (fits) modes.push_back(i);
  }
  std::stable_sort(modes.begin(), modes.end(), [&](size_t a, size_t b) {
    if ((a == first) != (b == first)) return a == first;
    if (std::fabs(bb.modes[a].w - bb.modes[b].w) > 1e-9) return bb.modes[a].w > bb.modes[b].w;
    return (bb.modes[a].mean - s_.layout.home.position()).norm() <
           (bb.modes[b].mean - s_.layout.home.position()).norm();
  });
  if (modes.size() > 3) modes.resize(3);
  return look_regions(o, modes, "no likely pose of '" + name + "' is there");
}

std::vector<uint32_t> Suggesters::suggest_looks_away(int o, uint32_t region) {
  if (!may_look_for(o)) return {};
  const std::string name = s_.m.name(s_.m.problem.objects[static_cast<size_t>(o)].name);
  // The modes that meet the region; a look at them is planned on its most
  // likely observation, that o is not there, so only while they are
  // together less likely than not.
  const BodyBelief& bb = bs_.beliefs()[static_cast<size_t>(o)];
  std::vector<size_t> modes;
  double w = 0;
  for (size_t i = 0; i < bb.modes.size(); ++i) {
    if (bs_.mode_counts(o, bb.modes[i], region, false)) {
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

std::vector<uint32_t> Suggesters::look_regions(int o, const std::vector<size_t>& modes,
                                               const std::string& none, bool away) {
  const BodyBelief& bb = bs_.beliefs()[static_cast<size_t>(o)];
  const double theta = s_.bodies[static_cast<size_t>(o)].pose.theta;
  std::vector<uint32_t> out;
  for (size_t i : modes) {
    const auto& m = bb.modes[i];
    Pose2 at{m.mean.x(), m.mean.y(), theta};
    double grow = kLookSpread * m.sigma + 1e-3;
    Region area = Region::from_polygon(geometry::transformed(s_.bodies[static_cast<size_t>(o)].shape, at))
                      .minkowski(tiny_square(grow));
    uint32_t h = s_.region_handle(std::move(area));
    s_.regions[h].looks_for = o;
    s_.regions[h].pose = at;
    s_.regions[h].look_p = away ? 1 - m.w : m.w;
    out.push_back(h);
  }
  if (out.empty()) empty_reason_ = none;
  return out;
}

}  // namespace hpn::stdlib
