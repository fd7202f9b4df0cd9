// Random walks in a symbolic world, for `hpn record` (docs/learning.md):
// from the current state, every distinct primitive step (a primitive's name
// and arguments) that some operator's instance gives, split into those whose
// every precondition holds (applicable) and the others (refused); one step
// applies a uniformly drawn applicable one, as execution would, and returns
// the stored literals that held before and after it.
#pragma once
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "planner/instantiate.h"
#include "planner/task.h"
#include "planner/world.h"

namespace hpn::planner {

// A primitive step by name and arguments, with the first operator instance
// that gives it (its effects are the step's).
struct PrimitiveOption {
  std::string prim;
  std::vector<ValueId> args;
  StepInstance inst;
};

struct WalkStep {
  std::string prim;
  std::vector<ValueId> args;
  std::vector<Lit> before, after;  // the literals that hold (holding()), in atom order
  // Steps the world refused in `before`: instantiable, some precondition false.
  std::vector<PrimitiveOption> refused;
};

class RandomWalk {
 public:
  RandomWalk(Task& task, World& world, uint64_t seed);

  // The distinct primitive steps of the current state, in operator order,
  // then by target literal: applicable ones into `ok`, the others into `refused`.
  void options(std::vector<PrimitiveOption>* ok, std::vector<PrimitiveOption>* refused);
  // Applies a random applicable step and records it with up to `refusals`
  // random refused ones; false (nothing changed) at a dead end.
  bool step(size_t refusals, WalkStep* out);
  // The literals that hold now: true bools and every other set value, of
  // stored atoms and of computed ones over the objects and named regions.
  std::vector<Lit> holding();

 private:
  void candidate_targets(ir::FluentId f, std::vector<Lit>* out);
  size_t draw(size_t n) { return static_cast<size_t>(rng_() % n); }

  Task& task_;
  World& world_;
  Instantiator inst_;
  std::mt19937_64 rng_;
};

}  // namespace hpn::planner
