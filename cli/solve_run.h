// Running `solve` into strings, so that `hpn solve` prints them and
// `hpn test` compares them with golden files in-process.
#pragma once
#include <string>

#include "cli/commands.h"
#include "stdlib/pipeline.h"

namespace hpn::cli {

struct SolveOutput {
  std::string out;  // what goes to stdout
  std::string err;  // what goes to stderr
  int code = 0;
};

// What a caller outside the command line adds to a solve (the Python
// module): built-ins and a world of its own.
struct SolveHooks {
  const stdlib::Extensions* extensions = nullptr;  // used instead of loading o.plugins
  stdlib::WorldFactory world;                      // empty: hpn's own worlds
};

SolveOutput solve_to_strings(const Context& ctx, const SolveOptions& o, const SolveHooks& hooks = {});

// Loads o.plugins into `ext`; false with the diagnostics in *err.
bool load_plugins(const std::vector<std::string>& plugins, stdlib::Extensions* ext, std::string* err);

}  // namespace hpn::cli
