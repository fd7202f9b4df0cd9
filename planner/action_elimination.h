// Greedy action elimination (after Fink and Yang, 1992, and Nakhost and
// Müller, 2010) on plans PLAN returns for symbolic problems: a step is
// dropped, with every later step whose preconditions then fail, when the
// rest still reaches the goal in simulation. Greedy search leaves such
// detours (a block picked up and put straight back); an optimal plan has
// none, so A* plans come back unchanged. The steps' goals g_i are then
// regressed anew from the top goal through the steps that remain.
#pragma once
#include <chrono>
#include <vector>

#include "planner/search.h"

namespace hpn::planner {

// Shortens `steps` (a plan for `goal` from the current state) in place when
// every step is concrete (`concrete`, by operator), the world symbolic and
// no side effect quantified; returns how many steps were dropped. Each
// trial simulates the plan, so a long plan costs its length squared: past
// `deadline` it stops with what it dropped so far.
size_t eliminate_redundant_steps(
    Task& task, World& world, const Goal& goal, const Levels& levels, const std::vector<bool>& concrete,
    std::vector<PlanStep>* steps,
    std::chrono::steady_clock::time_point deadline = std::chrono::steady_clock::time_point::max());

// Drops the steps of any plan (abstract steps too, in any world) that the
// rest needs not, judged as PLAN judged it: the goal regressed through the
// steps that remain (Instantiator::preimage) must meet no clobbered
// literal and no conflict, and what it asks of the start must hold now.
// Tried from the last step back, repeated while a pass drops one: weighted
// search in clutter returns abstract plans that clear one swept volume
// twice, for two steps of one body, where once serves both. Returns how
// many steps were dropped; the g_i are those of the plan that remains.
size_t drop_unneeded_steps(
    Task& task, World& world, const Goal& goal, const Levels& levels, std::vector<PlanStep>* steps,
    std::chrono::steady_clock::time_point deadline = std::chrono::steady_clock::time_point::max());

}  // namespace hpn::planner
