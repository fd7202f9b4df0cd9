// The belief state of a partially observed geometric world (BELIEF.md,
// docs/belief.md; geo_belief_state.cc): per body the belief of its pose
// (geo_belief.h), the truth the primitives run against beside it, and the
// tests as the planner sees them, believed with the problem's confidence.
// The scene's pose of an uncertain body is its most likely mode (the view
// the planner plans in); sync_view moves it there after each observation.
// A world whose poses are all known has no belief: belief() is null, the
// truth is the scene's poses and the tests are plain geometry.
#pragma once
#include <functional>
#include <memory>
#include <vector>

#include "planner/world.h"
#include "stdlib/geo_belief.h"
#include "stdlib/geo_cache.h"
#include "stdlib/geo_scene.h"
#include "stdlib/world_options.h"

namespace hpn::stdlib {

class BeliefState {
 public:
  BeliefState(Scene& scene, GeoCache& cache) : s_(scene), cache_(cache) {}

  // Sets up the belief from the problem's priors and draws the truth (no
  // belief in a world without uncertain poses); false with issues when a
  // prior is unusable.
  bool build(const WorldOptions& options, std::vector<WorldIssue>* issues);

  const Belief* belief() const { return belief_.get(); }
  const std::vector<BodyBelief>& beliefs() const { return beliefs_; }
  const std::vector<Pose2>& truth() const { return truth_; }
  const std::vector<Detection>& detections() const { return last_detections_; }  // of the last look
  void clear_detections() { last_detections_.clear(); }
  std::vector<planner::Sighting> sightings() const;
  bool uncertain(int o) const { return belief_ && beliefs_[static_cast<size_t>(o)].uncertain(); }
  // The scene the primitives' motions are checked against: the bodies where
  // they truly are.
  const geometry::CollisionScene& true_scene() const { return belief_ ? truth_scene_ : s_.movable; }

  // The tests as believed: an uncertain body counts as inside a region (or
  // meeting it) with the problem's confidence; a known one by geometry.
  bool in_region(int o, uint32_t region) const;
  bool overlaps(int o, uint32_t region) const;
  bool clear_except(uint32_t region, const std::vector<int>& except) const;
  // `plain` with the scene's bodies at their true poses and the tests plain.
  ValueId with_truth(const std::function<ValueId()>& plain);
  // The probability that `test` answers true; `plain` where nothing it
  // reads is uncertain (its answer on the truth).
  double believed(ir::BuiltinId test, const std::vector<ValueId>& args,
                  const std::function<double()>& plain) const;
  // The probability that body o's footprint lies inside (`inside`) or meets a region.
  double probability(int o, uint32_t region, bool inside) const;
  // Does mode m of body o count as inside (or as meeting) the region, all
  // over its confidence circle (or anywhere on it)?
  bool mode_counts(int o, const BeliefMode& m, uint32_t region, bool inside) const;
  size_t view_mode(int o) const;  // the mode of o's belief the planner assumes
  // Where the robot stands to look for o at `at`: back from where it would
  // grasp it there, away from the place (clear of the fixed obstacles, in
  // the sensor's range), else where it would grasp it.
  Pose2 view_pose(int o, const Pose2& at) const;

  // What the primitives tell it (geo_executor.h): o was picked up; o came
  // to rest at its scene pose after a `place` at `placement` with slips of
  // up to `slip`; a grasp aimed at `aim` closed on nothing; a motion met
  // body q's true footprint; a look from `from` saw `seen`.
  void picked(int o);
  void placed(int o, const Pose2& placement, double slip);
  void grasp_missed(int o, const Vec2& aim);
  void observe_contact(int q);
  void look_from(const Vec2& from, const Region& seen);

 private:
  // The scene pose of body o set to its most likely mode (regripped there).
  void sync_view(int o);
  void regrip(int o);

  Scene& s_;
  GeoCache& cache_;
  std::unique_ptr<Belief> belief_;  // null and the rest empty when every pose is known
  std::vector<BodyBelief> beliefs_;
  std::vector<Pose2> truth_;
  geometry::CollisionScene truth_scene_;
  std::vector<Detection> last_detections_;
  bool truth_mode_ = false;  // with_truth() at work: the scene holds the true poses, tests are plain
};

}  // namespace hpn::stdlib
