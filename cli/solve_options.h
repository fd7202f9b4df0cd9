// The options of `hpn solve`, defined once: the command line and the
// `# hpn-test: OPTIONS` lines of golden tests both parse them here, with the
// same ranges and defaults. Defaults that depend on the problem (the search
// and heuristic) are resolved by resolve_search_defaults().
#pragma once
#include <string>
#include <vector>

#include "cli/commands.h"
#include "ir/module.h"
#include "planner/hpn.h"

namespace CLI {
class App;
}

namespace hpn::cli {

// Adds every option of `solve` except the two positional files.
void add_solve_options(CLI::App& app, SolveOptions& o);

// Parses the options written in an hpn-test line into `o`; false with the
// parser's message when a word is unknown or a value out of range.
bool parse_solve_words(const std::string& text, SolveOptions* o, std::string* error);
// The same from words already split (a word may hold spaces).
bool parse_solve_args(std::vector<std::string> words, SolveOptions* o, std::string* error);

// The planner options of a solve, with the defaults for the problem's kind:
// `grounded` for a PDDL problem (every literal reachable through operator
// targets, no world), where weighted A* on h_FF is the measured best;
// `geometric` for a problem with a world, where the peephole is off unless
// asked for (measured: it shortened no plan there, and slips undid its flat
// plans; docs/planner.md).
planner::HpnOptions hpn_options(const SolveOptions& o, bool grounded, bool geometric);
// The same, the problem's kind read from its compiled module.
planner::HpnOptions hpn_options(const SolveOptions& o, const ir::Module& m);
// --memory-limit in MB, or half the machine's memory when not given.
uint64_t memory_limit_mb(const SolveOptions& o);

}  // namespace hpn::cli
