// Executing HPN's concrete steps: the injected fault, the world's verdict,
// the store's update (the one place a run changes it), the record of
// executed primitives, and the repeating cycles the run's states reveal.
// Owned by one run (hpn.cc), which asks it after each step whether a cycle
// is its frame's to handle.
#pragma once
#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

#include "planner/hpn.h"
#include "planner/instantiate.h"

namespace hpn::planner {

class Executor {
 public:
  Executor(Task& task, World& world, const HpnOptions& opt, RunResult& result);

  // Remembers the start state, the first of the states a cycle may return to.
  void start();
  // Runs a concrete step planned at refinement depth `depth`: a definitional
  // one is achieved once its preconditions hold; a primitive may fail
  // (--fail-rate) or be refused by the world, and is then recorded as such.
  // True when a primitive ran and the world accepted it.
  bool execute(const StepInstance& s, int depth);

  // Primitives the world has accepted so far (a frame's steps begin here).
  size_t position() const { return history_.size(); }
  // Why the last primitive did not work out ("" when it did), for the
  // deviation it causes; a frame also puts a subgoal's failure here.
  std::string& last_failure() { return last_failure_; }
  // A cycle found and not yet handled by the frame that owns it.
  bool cycle_pending() const { return cycle_.pending; }
  // Handles a pending cycle that lies within a frame whose steps began at
  // `start`: charges each of its steps in `penalties`, says what it was in
  // `deviation`, and whether the state came back too often (`stuck`). False
  // when there is none, or it began before the frame (its caller's).
  bool own_cycle(size_t start, Penalties& penalties, std::string* deviation, bool* stuck);

  // The store (unset and false alike) and the world's own state, hashed.
  uint64_t state_fingerprint() const;

  // A state reached this many times is a cycle that repeats; this many, no
  // progress (docs/planner.md, "Cycles").
  static constexpr size_t kRepeatVisits = 3;
  static constexpr size_t kMaxVisits = 5;

 private:
  bool all_pres_hold(const StepInstance& s);

  Task& task_;
  World& world_;
  const HpnOptions& opt_;
  RunResult& result_;
  Instantiator inst_;
  std::string last_failure_;
  struct Done {
    StepInstance inst;
    std::string printed;
  };
  std::vector<Done> history_;  // the primitives the world accepted, in order
  // State fingerprint -> the history positions at which the run was in it.
  std::unordered_map<uint64_t, std::vector<size_t>> seen_;
  struct Cycle {
    bool pending = false;
    size_t from = 0, to = 0;  // history_[from, to) led back to the state at `from`
    size_t visits = 0;        // how many times that state has now been reached
  };
  Cycle cycle_;
};

}  // namespace hpn::planner
