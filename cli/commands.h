// The `hpn` subcommands. Each takes the parsed options and returns the
// process exit code of docs/cli.md (0 ok, 1 input errors, 2 usage, 3 no-plan,
// 4 failed, 5 limit).
#pragma once
#include <chrono>
#include <optional>
#include <string>
#include <vector>

#include "planner/search.h"

namespace hpn::cli {

constexpr int kExitOk = 0;
constexpr int kExitInputError = 1;
constexpr int kExitUsage = 2;
constexpr int kExitNoPlan = 3;
constexpr int kExitFailed = 4;
constexpr int kExitLimit = 5;

struct Context {
  std::string argv0;
  std::string stdlib_dir;
  // When main() began: `hpn solve`'s --timeout counts from here.
  std::chrono::steady_clock::time_point started = std::chrono::steady_clock::now();
};

struct LintOptions {
  std::vector<std::string> files;
  std::vector<std::string> plugins;  // --plugin: shared libraries of built-ins (docs/extending.md)
  bool json = false;
  bool werror = false;
};
int run_lint(const Context& ctx, const LintOptions& o);

struct IrOptions {
  std::vector<std::string> files;
};
int run_ir(const Context& ctx, const IrOptions& o);

struct FmtOptions {
  std::vector<std::string> files;
  bool check = false;
};
int run_fmt(const Context& ctx, const FmtOptions& o);

struct SolveOptions {
  std::string domain, problem;
  bool json = false, tree = false, flat = false, quiet = false, peak_memory = false;
  uint64_t seed = 0;
  double fail_rate = 0, slip = 0;
  uint64_t max_expansions = planner::kDefaultMaxExpansions;
  bool max_expansions_given = false;  // unsaid, PDDL has no cap: time and memory govern
  double timeout = planner::kDefaultTimeoutSeconds;
  uint64_t max_replans = planner::kDefaultMaxReplans;
  double weight = -1;  // < 0: the search's default
  // Unset: the default for the problem's kind (hpn_options, solve_options.h).
  std::optional<planner::SearchKind> search;
  std::optional<planner::HeuristicKind> heuristic;
  std::optional<planner::Direction> direction;
  // The on/off switches, each unset unless the command line names it.
  std::optional<bool> preferred, peephole, serialize, partial, dead_ends, mutexes, eliminate, lazy, improve,
      landmarks;
  uint64_t memory_limit_mb = 0;  // 0: half the machine's memory
  std::string svg, tree_dot, plan_out, html;
  // docs/learning.md: append every suggester call's candidates to this file;
  // order suggesters' candidates by this model (`hpn train`'s).
  std::string experience, suggester_model;
  std::vector<std::string> plugins;  // --plugin: shared libraries of built-ins (docs/extending.md)
};
int run_solve(const Context& ctx, const SolveOptions& o);

struct TestOptions {
  std::vector<std::string> paths;
  bool update = false;
};
int run_test(const Context& ctx, const TestOptions& o);

struct ValidateOptions {
  std::string domain, problem, plan;
};
int run_validate(const Context& ctx, const ValidateOptions& o);

struct ExportOptions {
  std::string domain, problem, dir = ".";
};
int run_export(const Context& ctx, const ExportOptions& o);

struct RenderOptions {
  std::string domain, problem, out, html;  // at least one of out (SVG) and html
  bool plan = false;
  uint64_t seed = 0;
};
int run_render(const Context& ctx, const RenderOptions& o);

struct RecordOptions {
  std::string domain, problem, out;  // out empty or "-": stdout
  uint64_t steps = 200, seed = 0;
  uint64_t refusals = 4;  // refused steps recorded per transition, at most
};
int run_record(const Context& ctx, const RecordOptions& o);

struct LearnOptions {
  std::vector<std::string> files;
  std::string out, name;  // out empty or "-": stdout; name empty: the recorded domain's + "_learned"
  uint64_t holdout = 5;   // every Nth transition is held out to prune preconditions (0: none)
  bool levels = false;    // propose abstraction levels
};
int run_learn(const Context& ctx, const LearnOptions& o);

struct TrainOptions {
  std::vector<std::string> files;
  std::string out;
  uint64_t seed = 0, rounds = 60;
};
int run_train(const Context& ctx, const TrainOptions& o);

// `hpn lsp`: the language server over stdio (lsp/server.h).
int run_lsp(const Context& ctx);

}  // namespace hpn::cli
