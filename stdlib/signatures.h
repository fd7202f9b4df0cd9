// The signatures of every named built-in the stdlib provides: tests,
// functions, suggesters and primitives, names and types only, no geometry.
// The type checker reads this table; the implementations (geo_world.cc for
// tests and functions, geo_suggest.cc for suggesters, geo_exec.cc for
// primitives) bind to the same names; docs/builtins.md is checked against it
// by a test.
#pragma once
#include <vector>

#include "ir/builtin.h"

namespace hpn::stdlib {

const std::vector<ir::BuiltinSig>& builtin_signatures();

}  // namespace hpn::stdlib
