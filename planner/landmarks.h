// Fact landmarks of a ground task and LAMA's landmark-count heuristic over
// them (Richter and Westphal, JAIR 2010). The landmarks come from Zhu and
// Givan's label propagation over the relaxed task: a fact's label is the
// set of facts every relaxed path to it passes through, so the labels of
// the goal's facts are landmarks of every plan, and a fact in another
// landmark's label is ordered before it (naturally). A landmark is reached
// on a path once it holds in a state whose parent had reached every
// landmark ordered before it; the count is the landmarks not reached plus
// the goal's reached ones that do not hold now. Only an estimate for the
// search's order: it never declares a dead end.
#pragma once
#include <chrono>
#include <cstdint>
#include <vector>

#include "planner/grounding.h"

namespace hpn::planner {

class Landmarks {
 public:
  // The landmarks of t's goal from its start state; none when the goal is
  // relaxed-unreachable, the propagation would take more than `max_work`
  // label entries, or it runs past `deadline` (then estimate() is 0 everywhere).
  Landmarks(const GroundTask& t, uint64_t max_work,
            std::chrono::steady_clock::time_point deadline = std::chrono::steady_clock::time_point::max());

  size_t size() const { return fact_.size(); }
  // Words of a reached set (at least one).
  size_t words() const { return words_; }
  // The landmarks that hold in the start state.
  void initial(const uint64_t* state, uint64_t* reached) const;
  // A successor's reached set, from its parent's and its own state.
  void progress(const uint64_t* parent_reached, const uint64_t* state, uint64_t* reached) const;
  // The landmark count of a state with its reached set.
  double estimate(const uint64_t* state, const uint64_t* reached) const;
  // The label entries computed (a deterministic measure of the work).
  uint64_t work() const { return work_; }

 private:
  static bool has(const uint64_t* bits, uint32_t i) { return (bits[i / 64] >> (i % 64)) & 1; }
  void propagate(const GroundTask& t, uint64_t max_work, std::chrono::steady_clock::time_point deadline,
                 std::vector<std::vector<uint32_t>>* label, std::vector<bool>* labelled);

  std::vector<uint32_t> fact_;                 // by landmark: its fact
  std::vector<bool> goal_;                     // by landmark: a fact of the goal
  std::vector<std::vector<uint32_t>> before_;  // by landmark: the landmarks ordered before it
  size_t words_ = 1;
  uint64_t work_ = 0;
};

}  // namespace hpn::planner
