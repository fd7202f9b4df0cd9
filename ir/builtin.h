// The shape of a built-in's signature as the stdlib registry declares it.
// Types are written in .hpn syntax ("entity", "set<region>", "seq<path>") so a
// signature reads like the documentation; the front end turns them into TypeRefs.
#pragma once
#include <string>
#include <vector>

#include "ir/source_loc.h"

namespace hpn::ir {

enum class BuiltinKind : uint8_t { kTest, kFunction, kSuggester, kPrimitive };

const char* builtin_kind_name(BuiltinKind k);
// The kind a word names ("test", "function", "suggester", "primitive"); false for any other word.
bool builtin_kind_of(const std::string& word, BuiltinKind* k);

struct BuiltinParam {
  std::string name;
  std::string type;
};

struct BuiltinSig {
  std::string name;
  BuiltinKind kind = BuiltinKind::kFunction;
  std::vector<BuiltinParam> params;
  std::string result;  // empty for primitives
  std::string doc;     // one line: what it returns or does
  SourceLoc loc;       // a `builtin` declaration in a domain: its name (invalid for the stdlib's)
  bool declared() const { return loc.valid; }
};

}  // namespace hpn::ir
