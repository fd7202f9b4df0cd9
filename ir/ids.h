// Strong 32-bit integer ids for everything the front end names.
// After lowering, nothing compares names as strings: each kind of entity is
// referred to by its own id type, so a FluentId cannot be passed as an ObjectId.
#pragma once
#include <cstdint>
#include <functional>
#include <limits>

namespace hpn::ir {

template <class Tag>
struct Id {
  static constexpr uint32_t kInvalid = std::numeric_limits<uint32_t>::max();
  uint32_t value = kInvalid;

  constexpr Id() = default;
  constexpr explicit Id(uint32_t v) : value(v) {}
  constexpr bool valid() const { return value != kInvalid; }
  constexpr uint32_t index() const { return value; }
  friend constexpr bool operator==(Id a, Id b) { return a.value == b.value; }
  friend constexpr bool operator!=(Id a, Id b) { return a.value != b.value; }
  friend constexpr bool operator<(Id a, Id b) { return a.value < b.value; }
};

using SymbolId = Id<struct SymbolTag>;  // an interned name
using TypeId = Id<struct TypeTag>;      // an entity type (Object, Dish, ...)
using TypeRef = Id<struct TypeRefTag>;  // an interned value type (bool, set<Dish>, ...)
using FluentId = Id<struct FluentTag>;
using OperatorId = Id<struct OperatorTag>;
using ObjectId = Id<struct ObjectTag>;    // an entity declared by `object`
using RegionId = Id<struct RegionTag>;    // a named region of the problem's world
using BuiltinId = Id<struct BuiltinTag>;  // an entry of the stdlib registry
using SlotId = Id<struct SlotTag>;        // a variable of one operator or conflict

}  // namespace hpn::ir

template <class Tag>
struct std::hash<hpn::ir::Id<Tag>> {
  size_t operator()(hpn::ir::Id<Tag> id) const noexcept { return std::hash<uint32_t>()(id.value); }
};
