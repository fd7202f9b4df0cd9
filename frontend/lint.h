// Authoring checks (`hpn lint`): warnings over a lowered, error-free module
// about things that compile but are probably mistakes — fluents needed but
// never achieved, contradictory preconditions, unused variables, level gaps,
// fluents never initialised, operators no goal can use, repeated
// preconditions, variables hiding problem names.
#pragma once
#include "frontend/diagnostics.h"
#include "ir/module.h"

namespace hpn::frontend {

struct LintOptions {
  // The module is a domain alone, and the same run lints problems of it
  // (`hpn lint domain.hpn problem.hpn`): whether init sets a fluent that no
  // operator achieves is left to those problems' lints, which know their init.
  bool problems_follow = false;
};

void lint_module(const ir::Module& m, DiagEngine& diags, const LintOptions& options = {});

}  // namespace hpn::frontend
