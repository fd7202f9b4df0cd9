// Running `solve` into strings, so that `hpn solve` prints them and
// `hpn test` compares them with golden files in-process.
#pragma once
#include <string>

#include "cli/commands.h"

namespace hpn::cli {

struct SolveOutput {
  std::string out;  // what goes to stdout
  std::string err;  // what goes to stderr
  int code = 0;
};

SolveOutput solve_to_strings(const Context& ctx, const SolveOptions& o);

}  // namespace hpn::cli
