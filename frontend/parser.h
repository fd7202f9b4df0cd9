// The recursive-descent parser of .hpn files. Recursion is bounded: nesting
// deeper than 256 levels is reported where the limit is crossed and parsing of
// that file stops, so no input can overflow the stack. Syntax errors are
// reported and the parser resynchronises at the next clause or declaration.
#pragma once
#include <chrono>

#include "frontend/ast.h"
#include "frontend/diagnostics.h"
#include "frontend/lexer.h"
#include "ir/deadline.h"

namespace hpn::frontend {

constexpr int kMaxNesting = 256;

// Parses file `file` of `sm` (lexing it first). Past `deadline` (hpn
// solve's --timeout) it stops in a list of literals with E0811.
ast::File parse_file(
    const SourceManager& sm, uint32_t file, DiagEngine& diags,
    std::chrono::steady_clock::time_point deadline = std::chrono::steady_clock::time_point::max());

}  // namespace hpn::frontend
