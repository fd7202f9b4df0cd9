// Mutex pairs by h^2 reachability (Haslum and Geffner, 2000) for pruning
// regressed goals that no state reachable from the start satisfies: a block
// on two blocks, a crate at one place but on a pallet fixed at another.
//
// Computed once per PLAN call over the ground task of its goal (grounding.h),
// so only where that is complete. Pairs are kept as bitset rows; the
// fixpoint ANDs the rows of an instance's preconditions to find the literals
// that may persist beside it.
#pragma once
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "planner/grounding.h"

namespace hpn::planner {

class MutexPairs {
 public:
  // `enable`: false leaves it disabled (--mutexes off).
  MutexPairs(Task& task, World& world, const Levels& levels, const Goal& root, InstanceCache& instances,
             bool enable = true);

  bool enabled() const { return enabled_; }
  // Does g hold a literal no reachable state has, or a pair of literals no
  // reachable state has together, one of them among `fresh` (sorted)?
  bool violated(const Goal& g, const std::vector<uint64_t>& fresh) const;
  // How many unordered pairs of reachable literals are mutex.
  uint64_t count() const;

 private:
  bool reach2(uint32_t a, uint32_t b) const { return (rows_[a * words_ + b / 64] >> (b % 64)) & 1; }
  void fixpoint();

  bool enabled_ = false;
  GroundTask t_;
  size_t words_ = 0;            // per row
  std::vector<uint64_t> rows_;  // [fact * words_ + word]: reachable together
  std::vector<bool> reach1_;
  mutable std::vector<uint32_t> ids_;  // scratch of violated(): the goal's facts
};

}  // namespace hpn::planner
