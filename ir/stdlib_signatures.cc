// The registry of the stdlib's built-in signatures, built from builtins.def.
#include "ir/stdlib_signatures.h"

namespace hpn::stdlib {

using ir::BuiltinKind;

const std::vector<ir::BuiltinSig>& builtin_signatures() {
  static const std::vector<ir::BuiltinSig> sigs = {
#define HPN_BUILTIN(id, name, kind, result, doc, ...) \
  {#name, BuiltinKind::kind, {__VA_ARGS__}, result, doc, {}},
#include "ir/builtins.def"
#undef HPN_BUILTIN
  };
  return sigs;
}

}  // namespace hpn::stdlib
