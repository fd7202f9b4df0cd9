// Lowering: name resolution, type checking and translation of the AST into
// ir::Module, in one visible pipeline (declarations, problem names, conflicts,
// operators, problem contents). Errors are reported and lowering carries on,
// substituting `unknown` types so that one mistake does not cascade.
#pragma once
#include <chrono>
#include <string>
#include <vector>

#include "frontend/ast.h"
#include "frontend/diagnostics.h"
#include "ir/module.h"

namespace hpn::frontend {

struct LowerInput {
  std::vector<const ast::Domain*> domain_parts;  // imports first, the main domain last
  const ast::Domain* main_domain = nullptr;
  const ast::Problem* problem = nullptr;  // may be null: a domain alone
  const SourceManager* sources = nullptr;
  bool builtins = true;  // false for PDDL input: no world, so its names may be anything
  // `builtin` declarations registered from outside (a plugin, Python): used
  // for the names the domain does not declare itself.
  std::vector<const ast::Domain*> registered;
  // Past it (hpn solve's --timeout), lowering stops between operators (E0811).
  std::chrono::steady_clock::time_point deadline = std::chrono::steady_clock::time_point::max();
};

// A name that is a variable where nothing declares it: a capital first letter or '?'.
bool looks_like_variable(const std::string& name);

// Fills `out`. Returns false when errors were reported.
bool lower(const LowerInput& in, DiagEngine& diags, ir::Module* out);

}  // namespace hpn::frontend
