// The signatures of every named built-in the stdlib provides: tests,
// functions, suggesters and primitives, names and types only, no geometry,
// from builtins.def. The type checker reads this table; the implementations
// (geo_world.cc for tests and functions, geo_suggest.cc and geo_place.cc for
// suggesters, geo_exec.cc for primitives) switch on the Builtin enum of the
// same rows; docs/builtins.md is checked against it by a test.
//
// It lives in ir/, below the front end, so that no folder depends on one
// above it; its namespace stays the stdlib's, whose built-ins it names.
#pragma once
#include <cstdint>
#include <vector>

#include "ir/builtin.h"
#include "ir/ids.h"

namespace hpn::stdlib {

// One enumerator per row of builtins.def, in its order: a module's
// BuiltinId indexes the same table (the lowering copies it whole).
enum class Builtin : uint16_t {
#define HPN_BUILTIN(id, ...) id,
#include "ir/builtins.def"
#undef HPN_BUILTIN
  kCount
};

const std::vector<ir::BuiltinSig>& builtin_signatures();

inline Builtin builtin_of(ir::BuiltinId b) { return static_cast<Builtin>(b.index()); }

}  // namespace hpn::stdlib
