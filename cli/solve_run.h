// Running `solve` into strings, so that `hpn solve` prints them and
// `hpn test` compares them with golden files in-process.
#pragma once
#include <optional>
#include <string>

#include "cli/commands.h"
#include "driver/pipeline.h"
#include "frontend/diagnostics.h"

namespace hpn::cli {

struct SolveOutput {
  std::string out;  // what goes to stdout
  std::string err;  // what goes to stderr
  int code = 0;
  std::vector<frontend::DiagView> diagnostics;  // the diagnostics in err, as data
};

// What a caller outside the command line adds to a solve (the Python
// module): built-ins and a world of its own.
struct SolveHooks {
  const driver::Extensions* extensions = nullptr;  // used instead of loading o.plugins
  driver::WorldFactory world;                      // empty: hpn's own worlds
  bool texts = false;                              // o.domain and o.problem are source text, not paths
  std::function<void(const ir::Module&, planner::Task&)> on_task;  // once the task is made
  // The process ends right after: what the run built is left for the
  // system to reclaim, not freed piece by piece (which takes a tenth of a
  // large grounding's time, past --timeout), as clang leaves its ASTs.
  bool keep_at_exit = false;
  // Where --timeout counts from; unset: the start of the call.
  std::optional<std::chrono::steady_clock::time_point> started;
};

SolveOutput solve_to_strings(const Context& ctx, const SolveOptions& o, const SolveHooks& hooks = {});

// `hpn lint`'s diagnostics of the files (each printed once) with the
// registrations' signatures of `ext` visible; counts errors and warnings.
std::vector<frontend::DiagView> lint_files(const Context& ctx, const std::vector<std::string>& files,
                                           const driver::Extensions& ext, std::string* text, int* errors,
                                           int* warnings);

// Loads o.plugins into `ext`; false with the diagnostics in *err.
bool load_plugins(const std::vector<std::string>& plugins, driver::Extensions* ext, std::string* err);

}  // namespace hpn::cli
