// Small helpers of the Module and the names of IR enums.
#include "ir/module.h"

namespace hpn::ir {

const char* builtin_kind_name(BuiltinKind k) {
  switch (k) {
    case BuiltinKind::kTest: return "test";
    case BuiltinKind::kFunction: return "function";
    case BuiltinKind::kSuggester: return "suggester";
    case BuiltinKind::kPrimitive: return "primitive";
  }
  return "?";
}

bool builtin_kind_of(const std::string& word, BuiltinKind* k) {
  for (auto kind :
       {BuiltinKind::kTest, BuiltinKind::kFunction, BuiltinKind::kSuggester, BuiltinKind::kPrimitive}) {
    if (word == builtin_kind_name(kind)) {
      *k = kind;
      return true;
    }
  }
  return false;
}

const char* expr_kind_name(ExprKind k) {
  switch (k) {
    case ExprKind::kVar: return "var";
    case ExprKind::kBool: return "bool";
    case ExprKind::kInt: return "int";
    case ExprKind::kReal: return "real";
    case ExprKind::kString: return "string";
    case ExprKind::kNothing: return "nothing";
    case ExprKind::kObject: return "object";
    case ExprKind::kRegion: return "region";
    case ExprKind::kUnresolved: return "unresolved";
    case ExprKind::kStart: return "start";
    case ExprKind::kGoal: return "goal";
    case ExprKind::kHome: return "home";
    case ExprKind::kCall: return "call";
    case ExprKind::kObjects: return "objects";
    case ExprKind::kSetLit: return "set";
    case ExprKind::kCandidates: return "candidates";
    case ExprKind::kCompr: return "compr";
    case ExprKind::kBind: return "bind";
    case ExprKind::kUnion: return "union";
    case ExprKind::kDiff: return "diff";
    case ExprKind::kIn: return "in";
    case ExprKind::kNotIn: return "not-in";
    case ExprKind::kAnd: return "and";
    case ExprKind::kOr: return "or";
    case ExprKind::kNot: return "not";
    case ExprKind::kEq: return "==";
    case ExprKind::kNe: return "!=";
    case ExprKind::kLt: return "<";
    case ExprKind::kLe: return "<=";
    case ExprKind::kGt: return ">";
    case ExprKind::kGe: return ">=";
    case ExprKind::kAdd: return "+";
    case ExprKind::kSub: return "-";
    case ExprKind::kMul: return "*";
    case ExprKind::kDiv: return "/";
    case ExprKind::kNeg: return "neg";
  }
  return "?";
}

TypeHierarchy Module::hierarchy() const {
  TypeHierarchy h;
  h.parent.reserve(entity_types.size());
  for (const auto& t : entity_types) h.parent.push_back(t.parent);
  return h;
}

std::vector<std::string> Module::entity_names() const {
  std::vector<std::string> out;
  out.reserve(entity_types.size());
  for (const auto& t : entity_types) out.push_back(symbols.name(t.name));
  return out;
}

std::string Module::type_name(TypeRef t) const { return type_to_string(types, t, entity_names()); }

}  // namespace hpn::ir
