// Interning and assignability of value types.
#include "ir/types.h"

namespace hpn::ir {

TypeTable::TypeTable() {
  intern(TypeNode{TypeKind::kUnknown, {}, {}});  // TypeRef(0) is unknown
}

TypeRef TypeTable::intern(const TypeNode& n) {
  for (size_t i = 0; i < nodes_.size(); ++i) {
    if (nodes_[i] == n) return TypeRef(static_cast<uint32_t>(i));
  }
  nodes_.push_back(n);
  return TypeRef(static_cast<uint32_t>(nodes_.size() - 1));
}

TypeRef TypeTable::get(TypeKind kind) { return intern(TypeNode{kind, {}, {}}); }
TypeRef TypeTable::entity(TypeId t) { return intern(TypeNode{TypeKind::kEntity, t, {}}); }
TypeRef TypeTable::set_of(TypeRef e) { return intern(TypeNode{TypeKind::kSet, {}, e}); }
TypeRef TypeTable::seq_of(TypeRef e) { return intern(TypeNode{TypeKind::kSeq, {}, e}); }
TypeRef TypeTable::optional_of(TypeRef e) {
  if (node(e).kind == TypeKind::kOptional || node(e).kind == TypeKind::kNothing) return e;
  return intern(TypeNode{TypeKind::kOptional, {}, e});
}

bool TypeHierarchy::is_subtype(TypeId sub, TypeId super) const {
  for (int guard = 0; sub.valid() && guard < 100000; ++guard) {
    if (sub == super) return true;
    if (sub.index() >= parent.size()) return false;
    sub = parent[sub.index()];
  }
  return false;
}

bool is_numeric(const TypeTable& tt, TypeRef t) {
  auto k = tt.kind(t);
  return k == TypeKind::kInt || k == TypeKind::kReal || k == TypeKind::kUnknown;
}

bool is_collection(const TypeTable& tt, TypeRef t) {
  auto k = tt.kind(t);
  return k == TypeKind::kSet || k == TypeKind::kSeq || k == TypeKind::kUnknown;
}

TypeRef strip_optional(const TypeTable& tt, TypeRef t) {
  return tt.kind(t) == TypeKind::kOptional ? tt.node(t).elem : t;
}

bool assignable(const TypeTable& tt, const TypeHierarchy& th, TypeRef from, TypeRef to) {
  if (from == to) return true;
  const TypeNode& f = tt.node(from);
  const TypeNode& t = tt.node(to);
  if (f.kind == TypeKind::kUnknown || t.kind == TypeKind::kUnknown) return true;
  if (f.kind == TypeKind::kOptional) return assignable(tt, th, f.elem, to);
  if (t.kind == TypeKind::kOptional) {
    return f.kind == TypeKind::kNothing || assignable(tt, th, from, t.elem);
  }
  switch (t.kind) {
    case TypeKind::kReal: return f.kind == TypeKind::kInt;
    case TypeKind::kEntity:
      if (f.kind == TypeKind::kEntity) return th.is_subtype(f.entity, t.entity);
      return f.kind == TypeKind::kAnyEntity;
    case TypeKind::kAnyEntity: return f.kind == TypeKind::kEntity;
    case TypeKind::kSet:
    case TypeKind::kSeq:
      return (f.kind == TypeKind::kSet || f.kind == TypeKind::kSeq) && assignable(tt, th, f.elem, t.elem);
    default: return false;
  }
}

bool comparable(const TypeTable& tt, const TypeHierarchy& th, TypeRef a, TypeRef b) {
  if (assignable(tt, th, a, b) || assignable(tt, th, b, a)) return true;
  // Two entity types with a common ancestor may hold the same object.
  const TypeNode& x = tt.node(a);
  const TypeNode& y = tt.node(b);
  if (x.kind == TypeKind::kNothing || y.kind == TypeKind::kNothing) return true;
  if (x.kind == TypeKind::kEntity && y.kind == TypeKind::kEntity) return true;
  return false;
}

std::string type_to_string(const TypeTable& tt, TypeRef t, const std::vector<std::string>& entity_names) {
  const TypeNode& n = tt.node(t);
  switch (n.kind) {
    case TypeKind::kUnknown: return "unknown";
    case TypeKind::kBool: return "bool";
    case TypeKind::kInt: return "int";
    case TypeKind::kReal: return "real";
    case TypeKind::kString: return "string";
    case TypeKind::kRegion: return "region";
    case TypeKind::kPose: return "pose";
    case TypeKind::kPath: return "path";
    case TypeKind::kState: return "state";
    case TypeKind::kGoal: return "goal";
    case TypeKind::kNothing: return "nothing";
    case TypeKind::kAnyEntity: return "entity";
    case TypeKind::kEntity:
      return n.entity.index() < entity_names.size() ? entity_names[n.entity.index()] : "?";
    case TypeKind::kSet: return "set<" + type_to_string(tt, n.elem, entity_names) + ">";
    case TypeKind::kSeq: return "seq<" + type_to_string(tt, n.elem, entity_names) + ">";
    case TypeKind::kOptional: return type_to_string(tt, n.elem, entity_names) + "?";
  }
  return "?";
}

}  // namespace hpn::ir
