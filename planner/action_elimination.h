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

}  // namespace hpn::planner
