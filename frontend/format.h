// `hpn fmt`: the canonical layout of a .hpn file. It works on the token
// stream, changing only white space, so a formatted file always has the same
// tokens (and so the same IR) as the original; comments are kept where they
// were, and formatting twice changes nothing.
#pragma once
#include <string>

#include "frontend/diagnostics.h"
#include "frontend/source.h"

namespace hpn::frontend {

// Returns false (with diagnostics) when the file does not lex cleanly.
bool format_source(const SourceManager& sm, uint32_t file, DiagEngine& diags, std::string* out);

}  // namespace hpn::frontend
