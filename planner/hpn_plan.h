// PLAN as HPN calls it for one frame: the run's search and its fallback
// stages (HpnOptions::fallback, flat_fallback); after a repeating cycle, a
// flat try on a bounded budget before the frame's own level; and a
// top-level no-plan at abstract levels confirmed by a flat search.
#pragma once
#include "planner/hpn.h"
#include "planner/search.h"

namespace hpn::planner {

class FramePlanner {
 public:
  FramePlanner(Task& task, World& world, const HpnOptions& opt, RunStats& stats)
      : task_(task), world_(world), opt_(opt), stats_(stats) {}

  // PLAN with the run's search; with a fallback, the first search stops
  // after `after` expansions and the fallback's gets the rest of the budget.
  PlanResult search(const Goal& goal, const Levels& levels, const SearchLimits& limits);

  // The plan of a frame at `alpha` and refinement depth `depth`, and in
  // `*planned` the levels it is for. `*go_flat` (a cycle was found) asks for
  // the bounded flat try; it is cleared when that finds nothing and the
  // frame plans at its own level. Expansions of a try that was given up
  // are added to the run's statistics here; the result's are the caller's.
  PlanResult plan(const Goal& goal, const Levels& alpha, int depth, const SearchLimits& limits, bool* go_flat,
                  Levels* planned);

  // The bounded flat try after a cycle: where flat planning is out of reach
  // (a large geometric problem), the frame plans at its own level as before.
  static constexpr uint64_t kCycleFlatExpansions = 20000;
  static constexpr uint64_t kCycleFlatWorldCalls = 200;
  // A search whose root the relaxed heuristic finds unreachable stops after
  // this many expansions to ask the world for other candidates
  // (World::offer_alternatives), at most this many times.
  static constexpr uint64_t kUnreachableExpansions = 100;
  static constexpr int kAlternativeRounds = 8;

 private:
  Task& task_;
  World& world_;
  const HpnOptions& opt_;
  RunStats& stats_;
};

}  // namespace hpn::planner
