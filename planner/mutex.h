// Mutex pairs by h^2 reachability (Haslum and Geffner, 2000) for pruning
// regressed goals that no state reachable from the start satisfies: a block
// on two blocks, a crate at one place but on a pallet fixed at another.
//
// Computed once per PLAN call over the literals relevant to its goal: the
// goal's literals, and transitively every literal that an instance achieving
// one of them needs or changes. That closure is complete only when every side
// effect is some operator's target (ir::Module::effects_mirrored, as in PDDL
// translations) and the world is symbolic, so only then is it enabled. Pairs
// are kept as bitset rows; the fixpoint ANDs the rows of an instance's
// preconditions to find the literals that may persist beside it.
#pragma once
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "planner/instance_cache.h"

namespace hpn::planner {

// At most this many instances or literals; a larger closure disables the pruning.
constexpr size_t kMutexMaxInstances = 60000;
constexpr size_t kMutexMaxFacts = 12000;

class MutexPairs {
 public:
  MutexPairs(Task& task, World& world, const Levels& levels, const Goal& root, InstanceCache& instances);

  bool enabled() const { return enabled_; }
  // Does g hold a literal no reachable state has, or a pair of literals no
  // reachable state has together, one of them among `fresh` (sorted)?
  bool violated(const Goal& g, const std::vector<uint64_t>& fresh) const;
  // How many unordered pairs of reachable literals are mutex.
  uint64_t count() const;

 private:
  struct Action {
    std::vector<uint32_t> pre, add, changed;  // facts; `changed`: facts of the atoms it sets
  };
  int32_t id(uint64_t lit) const {
    auto it = index_.find(lit);
    return it == index_.end() ? -1 : static_cast<int32_t>(it->second);
  }
  bool reach2(uint32_t a, uint32_t b) const { return (rows_[a * words_ + b / 64] >> (b % 64)) & 1; }
  bool build(Task& task, World& world, const Levels& levels, const Goal& root, InstanceCache& instances);
  void fixpoint();

  bool enabled_ = false;
  std::unordered_map<uint64_t, uint32_t> index_;  // literal -> fact
  std::vector<uint64_t> facts_;
  std::vector<bool> initial_;  // holds in the start state
  std::vector<Action> actions_;
  size_t words_ = 0;            // per row
  std::vector<uint64_t> rows_;  // [fact * words_ + word]: reachable together
  std::vector<bool> reach1_;
  mutable std::vector<uint32_t> ids_;  // scratch of violated(): the goal's facts
};

}  // namespace hpn::planner
