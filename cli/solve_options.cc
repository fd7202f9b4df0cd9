// Option definitions of `solve` (CLI11), shared by main.cc, cmd_test.cc and
// the Python module; every number is range-checked (numeric_option.h).
#include "cli/solve_options.h"

#include <CLI/CLI.hpp>
#include <cstdint>
#include <sstream>
#include <vector>

#include "cli/numeric_option.h"
#include "ir/memory.h"
#include "planner/names.h"

namespace hpn::cli {
namespace {

// An option whose word is one of an enum's names (planner/names.h), stored
// as that value; unset unless given. Its help starts with the names
// ("astar, wastar or gbfs"), then `help`.
template <class E, size_t N>
CLI::Option* add_choice(CLI::App& app, const char* name, std::optional<E>& out,
                        const planner::Named<E> (&table)[N], const std::string& help) {
  std::vector<std::string> names = planner::names_of(table);
  std::string listed;
  for (size_t i = 0; i < names.size(); ++i)
    listed += (i == 0 ? "" : i + 1 == names.size() ? " or " : ", ") + names[i];
  auto store = [&out, &table](const std::string& word) {
    E value{};
    if (planner::parse_name(table, word, &value)) out = value;
  };
  return app
      .add_option_function<std::string>(name, store, listed + (help.rfind(':', 0) == 0 ? "" : " ") + help)
      ->check(CLI::IsMember(names));
}

// An on/off switch, unset unless given.
CLI::Option* add_switch(CLI::App& app, const char* name, std::optional<bool>& out, const std::string& help) {
  return app
      .add_option_function<std::string>(
          name, [&out](const std::string& word) { out = word == "on"; }, help)
      ->check(CLI::IsMember({"on", "off"}));
}

}  // namespace

void add_solve_options(CLI::App& app, SolveOptions& o) {
  app.add_flag("--json", o.json, "machine output on stdout");
  app.add_option("--plugin", o.plugins,
                 "load built-ins from this shared library (repeatable; docs/extending.md)")
      ->allow_extra_args(false);
  app.add_flag("--tree", o.tree, "print the planning-and-execution tree");
  app.add_option("--tree-dot", o.tree_dot, "write the planning-and-execution tree as Graphviz DOT");
  add_integer_option(app, "--seed", o.seed, 0, kMaxInteger, "seed of every random choice (default 0)");
  add_number_option(app, "--fail-rate", o.fail_rate, 0, 1, "probability that a primitive fails (default 0)");
  add_number_option(app, "--slip", o.slip, 0, 1e6, "displace each placed body by up to D metres (default 0)");
  add_integer_option(app, "--max-expansions", o.max_expansions, 0, kMaxInteger,
                     "expansions per PLAN call (default 200000; none for PDDL)")
      ->each([&o](const std::string&) { o.max_expansions_given = true; });
  add_number_option(app, "--timeout", o.timeout, 0, 1e9, "seconds for the whole run (default 300)");
  add_integer_option(app, "--max-replans", o.max_replans, 0, kMaxInteger,
                     "replans over the whole run (default 100)");
  add_choice(app, "--search", o.search, planner::kSearchNames,
             "(default: for PDDL gbfs forward, wastar with weight 1.5 backward; for .hpn "
             "problems astar, then wastar on hadd for a PLAN call astar has not solved in 200 expansions)");
  add_choice(app, "--heuristic", o.heuristic, planner::kHeuristicNames,
             "(default: hff for PDDL, goal-count for .hpn problems)");
  add_number_option(
      app, "--weight", o.weight, 0, 1e6,
      "weight of h in f = g + w*h (default 1 for astar, 3 for wastar, 1.5 for PDDL's default wastar)");
  add_switch(
      app, "--preferred", o.preferred,
      "on or off: a second open list for the heuristic's helpful operators (default: on for PDDL forward, "
      "else off)");
  add_integer_option(app, "--memory-limit", o.memory_limit_mb, 1, uint64_t{1} << 40,
                     "megabytes of resident memory before the run ends with 'limit' (default half the "
                     "machine's)");
  app.add_flag("--peak-memory", o.peak_memory,
               "report the peak resident memory (peak_memory_mb) in the statistics");
  app.add_flag("--flat", o.flat, "every precondition at level 0: no hierarchy");
  add_switch(app, "--peephole", o.peephole,
             "on or off: try a flat plan, on a small budget, before refining an abstract one (default: "
             "on without a world, off with one)");
  add_switch(app, "--serialize", o.serialize,
             "on or off: reorder an abstract plan to finish what each step starts before refining it "
             "(default: on with a world, off without)");
  add_switch(app, "--partial", o.partial,
             "on or off: regress a goal's literals that hold now only when the search returns to it "
             "(default: on for .hpn problems, off for PDDL)");
  add_switch(app, "--dead-ends", o.dead_ends,
             "on or off: in a flat PLAN call, drop a goal with a literal that nothing achieves there "
             "(default: on)");
  add_switch(app, "--mutexes", o.mutexes,
             "on or off: prune regressed goals that no reachable state satisfies (h^2 mutexes, where the "
             "task grounds completely; default: on)");
  add_switch(app, "--eliminate", o.eliminate,
             "on or off: drop the steps of a concrete symbolic plan the rest reaches the goal without, "
             "and an abstract plan's repeated or unneeded steps (default: on)");
  add_choice(app, "--direction", o.direction, planner::kDirectionNames,
             ": search back from the goal, or forward from the state over the "
             "ground task where it grounds (default: progression for PDDL, regression for .hpn problems)");
  add_switch(app, "--lazy", o.lazy,
             "on or off: with progression, estimate a state when it is expanded, not when it is generated "
             "(default: on, but for astar)");
  add_switch(app, "--improve", o.improve,
             "on or off: with progression, once a plan is found early, spend what is left of a small budget "
             "on weighted A* for a shorter one (default: on, but for astar)");
  add_switch(app, "--landmarks", o.landmarks,
             "on or off: with progression's greedy search, when about 2 s have found no plan, start again "
             "with a second pair of open lists ordered by the landmark count, served in turn (as LAMA's; "
             "default: on for PDDL forward, else off)");
  app.add_flag("--quiet", o.quiet, "no progress output");
  app.add_option("--svg", o.svg, "draw the world and the executed plan to this SVG file");
  app.add_option("--html", o.html,
                 "write the run as one self-contained HTML page: the world with a timeline, the tree, the "
                 "statistics (docs/viewer.md)");
  app.add_option("--plan-out", o.plan_out, "write the executed primitives in the IPC plan format");
  app.add_option("--experience", o.experience,
                 "append every suggester call's candidates, their features and which one the executed plan "
                 "used to this JSON-lines file, for hpn train (docs/learning.md)");
  app.add_option("--suggester-model", o.suggester_model,
                 "order each suggester's candidates by this model of hpn train (docs/learning.md)");
}

bool parse_solve_words(const std::string& text, SolveOptions* o, std::string* error) {
  std::istringstream in(text);
  std::vector<std::string> words;
  for (std::string w; in >> w;) words.push_back(w);
  return parse_solve_args(words, o, error);
}

bool parse_solve_args(std::vector<std::string> words, SolveOptions* o, std::string* error) {
  std::reverse(words.begin(), words.end());  // CLI11 takes them last first
  CLI::App app{"hpn-test options", "hpn-test"};
  add_solve_options(app, *o);
  try {
    app.parse(words);
  } catch (const CLI::ParseError& e) {
    *error = e.what();
    return false;
  }
  return true;
}

constexpr uint64_t kFallbackAfter = 200;
constexpr uint64_t kFlatFallbackAfter = 5000;
// The improvement's budget in ForwardRelaxed::work units (about 0.3 s here):
// gripper prob20's 125 steps need 24 million after greedy search's 2.
constexpr uint64_t kImproveWork = 30000000;

planner::HpnOptions hpn_options(const SolveOptions& o, bool grounded, bool geometric) {
  planner::HpnOptions ho;
  // PDDL, as in Fast Downward: no expansion cap unless one is given; the
  // time and memory limits govern.
  ho.max_expansions = grounded && !o.max_expansions_given ? UINT64_MAX : o.max_expansions;
  ho.timeout_seconds = o.timeout;
  ho.max_replans = o.max_replans;
  ho.flat = o.flat;
  ho.fail_rate = o.fail_rate;
  ho.seed = o.seed;
  // Direction, measured on the shared IPC instances (docs/results.md):
  // progression over the ground task solves all 37 within lama-first's
  // time and 1.1x its plan lengths, regression 34. Progression only where
  // the task grounds (PDDL translations); elsewhere plan() regresses.
  bool forward = o.direction ? *o.direction == planner::Direction::kProgression : grounded;
  ho.direction = forward ? planner::Direction::kProgression : planner::Direction::kRegression;
  // PDDL forward: greedy best-first on h_FF with preferred actions and lazy
  // evaluation (as LAMA's first iteration), then weighted A* for a shorter
  // plan on what is left of a small budget. PDDL backward: weighted A*
  // (w = 1.5) on h_FF, where greedy search solved 36, 33 of them short.
  using planner::HeuristicKind;
  using planner::SearchKind;
  const bool pddl_default = grounded && !o.search;
  ho.search = o.search.value_or(!grounded ? SearchKind::kAstar
                                : forward ? SearchKind::kGbfs
                                          : SearchKind::kWastar);
  ho.heuristic = o.heuristic.value_or(grounded ? HeuristicKind::kHff : HeuristicKind::kGoalCount);
  ho.weight = o.weight >= 0 ? o.weight : (ho.search != SearchKind::kWastar ? 1.0 : pddl_default ? 1.5 : 3.0);
  // Lazy evaluation loses A*'s optimality (a node waits at its parent's h),
  // and A*'s first plan is already the shortest.
  const bool astar = ho.search == SearchKind::kAstar;
  ho.lazy_evaluation = o.lazy.value_or(!astar);
  ho.improve_work = o.improve.value_or(!astar) ? kImproveWork : 0;
  // Neither search nor heuristic chosen on a .hpn problem: A* on goal count,
  // then weighted A* on h_add for a PLAN call it has not solved within
  // kFallbackAfter expansions (measured in docs/results.md, "Cluttered
  // retrieval": goal count is fastest on the paper's domains, where no
  // call needs that many, and lost on the plateaus of clutter).
  if (!grounded && !o.search && !o.heuristic && o.weight < 0) {
    ho.fallback.after = kFallbackAfter;
    // And in a world, weighted A* on h_FF for a flat call those two have
    // not solved within kFlatFallbackAfter (docs/planner.md, "Flat plans in
    // a world": h_add solved 12 of 12 generated houses, h_FF 12 of 12
    // generated washing variants and the paper's wash and wash_all).
    if (geometric) ho.flat_fallback.after = kFlatFallbackAfter;
  }
  // Measured (docs/planner.md): preferred actions pay forward (LAMA's
  // boost), not for regression's helpful operators.
  ho.preferred = o.preferred.value_or(pddl_default && forward);
  ho.landmarks = o.landmarks.value_or(pddl_default && forward);
  ho.peephole = o.peephole.value_or(!geometric);
  ho.serialize = o.serialize.value_or(geometric);
  // Measured (docs/results.md): on .hpn problems the literals that hold now
  // are most of a refined subgoal (clutter: 170 of 180) and waiting with
  // them made every cluttered instance solvable; on the IPC instances it
  // slowed gripper and lengthened logistics plans.
  ho.partial_expansion = o.partial.value_or(!grounded);
  ho.dead_ends = o.dead_ends.value_or(true);
  ho.mutexes = o.mutexes.value_or(true);
  ho.eliminate = o.eliminate.value_or(true);
  ho.memory_limit_mb = memory_limit_mb(o);
  return ho;
}

uint64_t memory_limit_mb(const SolveOptions& o) {
  return o.memory_limit_mb ? o.memory_limit_mb : (ir::physical_memory_bytes() >> 20) / 2;
}

planner::HpnOptions hpn_options(const SolveOptions& o, const ir::Module& m) {
  bool geometric = m.problem.world.present;
  return hpn_options(o, m.effects_mirrored && !geometric, geometric);
}

}  // namespace hpn::cli
