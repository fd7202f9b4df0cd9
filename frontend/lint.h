// Authoring checks (`hpn lint`): warnings over a lowered, error-free module
// about things that compile but are probably mistakes — fluents needed but
// never achieved, contradictory preconditions, unused variables, level gaps,
// fluents never initialised, operators no goal can use, repeated
// preconditions, variables hiding problem names.
#pragma once
#include "frontend/diagnostics.h"
#include "ir/module.h"

namespace hpn::frontend {

void lint_module(const ir::Module& m, DiagEngine& diags);

}  // namespace hpn::frontend
