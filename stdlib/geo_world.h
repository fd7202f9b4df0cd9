// The geometric world (docs/builtins.md): a planner::World over geometry/,
// the thin join of five parts, each in a header of its own:
//   the scene (geo_scene.h): the layout, the bodies, what is held, the
//     arenas of the regions and paths handed out as values, the version;
//   the cache (geo_cache.h): what is kept between calls, by version;
//   grips and the order of moving bodies (geo_grip.h), chosen at build;
//   the suggesters (geo_suggesters.h);
//   the executor of primitives (geo_executor.h);
// and, for a problem that leaves some pose uncertain (BELIEF.md), the
// belief state (geo_belief_state.h): the truth beside the belief, and the
// tests as believed. This class builds them from the IR's world block
// (checking the start state), dispatches the built-ins to them by id, and
// answers the planner's questions (version, fingerprint, home).
//
// Modelling choices (docs/builtins.md): one grip per body, chosen from the
// start state (the robot over the body where it stands clear there, else
// beside it), a pose in the body's frame, so the robot carries the body
// rigidly, turning with it; after every primitive it returns home.
#pragma once
#include <memory>
#include <vector>

#include "ir/module.h"
#include "planner/task.h"
#include "planner/world.h"
#include "stdlib/geo_belief_state.h"
#include "stdlib/geo_cache.h"
#include "stdlib/geo_executor.h"
#include "stdlib/geo_grip.h"
#include "stdlib/geo_scene.h"
#include "stdlib/geo_suggesters.h"
#include "stdlib/world_options.h"

namespace hpn::stdlib {

class GeometricWorld : public planner::World {
 public:
  // Null when the geometry is unusable; `issues` says why, with locations.
  static std::unique_ptr<GeometricWorld> create(const ir::Module& m, planner::Task& task,
                                                const WorldOptions& options, std::vector<WorldIssue>* issues);

  bool geometric() const override { return true; }
  uint64_t version() const override { return scene_.version | (scene_.memo_epoch << 40); }
  ValueId test(ir::BuiltinId test, const std::vector<ValueId>& args) override;
  planner::CallResult call(ir::BuiltinId fn, const std::vector<ValueId>& args) override;
  planner::ExecResult execute(const planner::StepInstance& step) override;
  ValueId home() override { return scene_.home_value; }
  uint64_t fingerprint() const override;  // the bodies' poses to the micrometre, what is held
  bool partially_observed() const override { return belief_state_.belief() != nullptr; }
  std::vector<planner::Sighting> sightings() const override { return belief_state_.sightings(); }
  ValueId test_true(ir::BuiltinId test, const std::vector<ValueId>& args) override;
  double believed(ir::BuiltinId test, const std::vector<ValueId>& args) override;
  int move_order(ValueId v) const override;
  bool offer_alternatives() override;

  // The parts, for drawing, exporting and tests.
  const Scene& scene() const { return scene_; }
  const BeliefState& belief_state() const { return belief_state_; }
  const Executor& executor() const { return executor_; }
  Executor& executor() { return executor_; }
  Suggesters& suggesters() { return suggesters_; }
  // Forgets the kept Minkowski sums, disc spaces and per-body paths, so that
  // the next suggester call computes everything: for benchmarks only (a run
  // relies on keeping one path per body and target).
  void forget_kept();

 private:
  GeometricWorld(const ir::Module& m, planner::Task& task, const WorldOptions& options);
  // The layout, the named regions and the bodies; then the start state checked.
  bool build(const WorldOptions& options, std::vector<WorldIssue>* issues);
  void build_layout();
  void check_start(std::vector<WorldIssue>* issues);
  // The interface methods without the guard that turns a geometry library's
  // exception into a refusal (a failed call).
  ValueId test_unguarded(ir::BuiltinId test, const std::vector<ValueId>& args);
  planner::CallResult call_unguarded(ir::BuiltinId fn, const std::vector<ValueId>& args);
  // The functions on regions and paths, and the suggesters (false: `fn` is
  // not one of them).
  bool call_function(ir::BuiltinId fn, const std::vector<ValueId>& args, planner::CallResult* r);
  bool call_suggester(ir::BuiltinId fn, const std::vector<ValueId>& args, planner::CallResult* r);

  Scene scene_;
  GeoCache cache_;
  BeliefState belief_state_;
  Suggesters suggesters_;
  // offer_alternatives' calls in the scene version it was last called in.
  uint64_t alternatives_version_ = UINT64_MAX;
  int alternatives_ = 0;
  Executor executor_;
  CandidateScorer ranker_;              // orders suggesters' candidates, if given
  std::vector<SuggestionCall>* calls_;  // logs every suggester call, if given
};

}  // namespace hpn::stdlib
