// Run-time values, interned: every value the planner handles (entities,
// numbers, regions, paths, sets, suggester sequences) is a ValueId, so
// literals are pairs of integers and equality is integer comparison.
// Sets are canonical (sorted by ValueId, and entities are interned in
// declaration order, so sets of entities iterate in declaration order).
#pragma once
#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

namespace hpn::planner {

using ValueId = uint32_t;
constexpr ValueId kNothing = 0;
constexpr ValueId kFalse = 1;
constexpr ValueId kTrue = 2;
constexpr ValueId kNoValue = 0xffffffffu;  // "unset" / "unbound"

enum class VKind : uint8_t {
  kNone,  // the value `nothing`
  kBool,
  kInt,
  kReal,
  kString,
  kEntity,
  kRegion,
  kPose,
  kPath,
  kSet,
  kSeq,
  kState,
  kGoal,
};

struct Value {
  VKind kind = VKind::kNone;
  int64_t i = 0;               // bool, int, entity (ObjectId)
  double r = 0;                // real
  uint32_t handle = 0;         // region/pose/path: the world's handle
  uint32_t label = 0;          // made region/path/pose: its number in region#N (0: named)
  std::string s;               // string; name of a named region
  std::vector<ValueId> elems;  // set (sorted, unique) or seq (ordered)

  static Value of(VKind k) {
    Value v;
    v.kind = k;
    return v;
  }
  bool operator==(const Value& o) const {
    return kind == o.kind && i == o.i && r == o.r && handle == o.handle && s == o.s && elems == o.elems;
  }
};

struct ValueHash {
  size_t operator()(const Value& v) const;
};

class ValueTable {
 public:
  ValueTable();
  ValueId intern(Value v);
  const Value& get(ValueId id) const { return values_[id]; }
  VKind kind(ValueId id) const { return kinds_[id]; }  // without touching the value
  size_t size() const { return values_.size(); }

  ValueId boolean(bool b) const { return b ? kTrue : kFalse; }
  ValueId integer(int64_t i);
  ValueId real(double r);
  ValueId string(const std::string& s);
  ValueId set(std::vector<ValueId> elems);  // sorts and deduplicates
  ValueId seq(std::vector<ValueId> elems);
  // The value of `start`: in a flat PLAN call the flat start state, a state
  // value of its own (Value::i = 1) that built-ins tell apart (eval.h).
  ValueId state(bool flat_start);
  bool is_flat_start(ValueId v) const { return kinds_[v] == VKind::kState && values_[v].i != 0; }
  // A value made by the world (a region, pose or path) gets the next label.
  ValueId made(VKind kind, uint32_t handle);
  ValueId named_region(uint32_t region_id, const std::string& name);

  bool is_numeric(ValueId v) const { return kinds_[v] == VKind::kInt || kinds_[v] == VKind::kReal; }
  double number(ValueId v) const;
  // Numbers compare by value (1 == 1.0); everything else by id.
  bool equal(ValueId a, ValueId b) const {
    return a == b || (is_numeric(a) && is_numeric(b) && equal_numbers(a, b));
  }
  // Printing: entity names come from `entity_names`.
  std::string print(ValueId v, const std::vector<std::string>& entity_names) const;

 private:
  bool equal_numbers(ValueId a, ValueId b) const { return number(a) == number(b); }

  std::vector<Value> values_;
  std::vector<VKind> kinds_;  // values_[i].kind, packed: the search asks it millions of times
  std::unordered_map<Value, ValueId, ValueHash> index_;
  uint32_t next_label_ = 1;
};

}  // namespace hpn::planner
