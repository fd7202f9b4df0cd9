// Value types of the .hpn language, interned in a TypeTable so that a type is
// one TypeRef (an integer) everywhere after the front end.
//
//   bool int real string region pose path state goal   -- scalars
//   entity(T)        an entity type declared with `type`
//   any_entity       the `entity` of built-in signatures: any entity type
//   set<T> seq<T> T? -- composites
//   nothing          the type of the literal `nothing`
//   unknown          a type not known yet (a name the problem will supply); never an error
#pragma once
#include <string>
#include <vector>

#include "ir/ids.h"

namespace hpn::ir {

enum class TypeKind : uint8_t {
  kUnknown,
  kBool,
  kInt,
  kReal,
  kString,
  kRegion,
  kPose,
  kPath,
  kState,
  kGoal,
  kNothing,
  kEntity,
  kAnyEntity,
  kSet,
  kSeq,
  kOptional,
};

struct TypeNode {
  TypeKind kind = TypeKind::kUnknown;
  TypeId entity;  // for kEntity
  TypeRef elem;   // for kSet, kSeq, kOptional
  friend bool operator==(const TypeNode&, const TypeNode&) = default;
};

struct EntityType;

class TypeTable {
 public:
  TypeTable();
  TypeRef get(TypeKind kind);
  TypeRef entity(TypeId t);
  TypeRef set_of(TypeRef elem);
  TypeRef seq_of(TypeRef elem);
  TypeRef optional_of(TypeRef inner);
  const TypeNode& node(TypeRef t) const { return nodes_[t.index()]; }
  TypeKind kind(TypeRef t) const { return nodes_[t.index()].kind; }
  size_t size() const { return nodes_.size(); }

  TypeRef unknown() const { return TypeRef(0); }

 private:
  TypeRef intern(const TypeNode& n);
  std::vector<TypeNode> nodes_;
};

// The entity-type hierarchy, needed to decide assignability.
struct TypeHierarchy {
  std::vector<TypeId> parent;  // parent[t] or invalid
  bool is_subtype(TypeId sub, TypeId super) const;
};

// Can a value of type `from` stand where `to` is expected? Lenient where the
// language is: int widens to real, T to T?, T? to T (checked at run time),
// nothing to T?, a sequence to a set, a subtype to its parent, anything to or
// from unknown.
bool assignable(const TypeTable& tt, const TypeHierarchy& th, TypeRef from, TypeRef to);
bool comparable(const TypeTable& tt, const TypeHierarchy& th, TypeRef a, TypeRef b);
bool is_numeric(const TypeTable& tt, TypeRef t);
bool is_collection(const TypeTable& tt, TypeRef t);
// Strip one level of `?`.
TypeRef strip_optional(const TypeTable& tt, TypeRef t);

// `set<Dish>`, `Object?`, ... ; entity names come from `entity_name`.
std::string type_to_string(const TypeTable& tt, TypeRef t, const std::vector<std::string>& entity_names);

}  // namespace hpn::ir
