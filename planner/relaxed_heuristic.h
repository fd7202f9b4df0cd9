// h_max, h_add and h_FF on regressed goals (after Bonet and Geffner's HSPr
// and Hoffmann and Nebel's FF). A literal costs 0 if it holds in the start
// state, else the least, over the instances whose target it is, of the
// instance's cost plus the cost of its preconditions active at α (their max
// for h_max, their sum for h_add). Literals are priced lazily: the first
// estimate that meets a literal expands it and, transitively, every literal
// its achievers need (each set of needed literals is closed, so earlier
// prices never change), then a generalized Dijkstra settles the new part.
// h_FF counts the distinct instances of the relaxed plan read off the h_add
// choices; those that achieve a literal of the goal are its helpful operators.
#pragma once
#include <memory>

#include "planner/heuristic.h"

namespace hpn::planner {

enum class RelaxedKind { kMax, kAdd, kFF };

// At most this many instances are expanded in one PLAN call; literals met
// after that cost 1 each (as in goal count), so a huge or unbounded
// geometric closure cannot stall the search.
constexpr size_t kRelaxedInstanceBudget = 200000;

std::unique_ptr<Heuristic> make_relaxed_heuristic(RelaxedKind kind, Task& task, World& world,
                                                  const Levels& levels, const Goal& root,
                                                  InstanceCache& instances);

}  // namespace hpn::planner
