// The IR verifier: structural invariants every lowered Module must satisfy
// (ids in range, slots bound before use, comprehension shapes, sorted levels).
// The front end runs it after lowering; a failure is a compiler bug, reported
// as text rather than by crashing.
#pragma once
#include <string>
#include <vector>

#include "ir/module.h"

namespace hpn::ir {

std::vector<std::string> verify_module(const Module& m);

}  // namespace hpn::ir
