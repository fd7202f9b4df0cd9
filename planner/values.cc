// Interning and printing of run-time values.
#include "planner/values.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>

#include "ir/dump.h"

namespace hpn::planner {

size_t ValueHash::operator()(const Value& v) const {
  uint64_t h = static_cast<uint64_t>(v.kind) * 0x9E3779B97F4A7C15ull;
  auto mix = [&h](uint64_t x) { h ^= x + 0x9E3779B97F4A7C15ull + (h << 6) + (h >> 2); };
  mix(static_cast<uint64_t>(v.i));
  uint64_t rb;
  std::memcpy(&rb, &v.r, sizeof rb);
  mix(rb);
  mix(v.handle);
  mix(std::hash<std::string>()(v.s));
  for (ValueId e : v.elems) mix(e);
  return static_cast<size_t>(h);
}

ValueTable::ValueTable() {
  intern(Value::of(VKind::kNone));
  Value f = Value::of(VKind::kBool);
  f.i = 0;
  intern(f);
  Value t = Value::of(VKind::kBool);
  t.i = 1;
  intern(t);
}

ValueId ValueTable::intern(Value v) {
  auto it = index_.find(v);
  if (it != index_.end()) return it->second;
  ValueId id = static_cast<ValueId>(values_.size());
  index_.emplace(v, id);
  kinds_.push_back(v.kind);
  values_.push_back(std::move(v));
  return id;
}

ValueId ValueTable::integer(int64_t i) {
  Value v = Value::of(VKind::kInt);
  v.i = i;
  return intern(std::move(v));
}

ValueId ValueTable::real(double r) {
  Value v = Value::of(VKind::kReal);
  v.r = r == 0 ? 0.0 : r;  // one zero
  return intern(std::move(v));
}

ValueId ValueTable::string(const std::string& s) {
  Value v = Value::of(VKind::kString);
  v.s = s;
  return intern(std::move(v));
}

ValueId ValueTable::set(std::vector<ValueId> elems) {
  std::sort(elems.begin(), elems.end());
  elems.erase(std::unique(elems.begin(), elems.end()), elems.end());
  Value v = Value::of(VKind::kSet);
  v.elems = std::move(elems);
  return intern(std::move(v));
}

ValueId ValueTable::state(bool flat_start) {
  Value v = Value::of(VKind::kState);
  v.i = flat_start ? 1 : 0;
  return intern(std::move(v));
}

ValueId ValueTable::seq(std::vector<ValueId> elems) {
  Value v = Value::of(VKind::kSeq);
  v.elems = std::move(elems);
  return intern(std::move(v));
}

ValueId ValueTable::made(VKind kind, uint32_t handle) {
  Value v = Value::of(kind);
  v.handle = handle;
  auto it = index_.find(v);
  if (it != index_.end()) return it->second;
  v.label = next_label_++;
  return intern(std::move(v));
}

ValueId ValueTable::named_region(uint32_t region_id, const std::string& name) {
  Value v = Value::of(VKind::kRegion);
  v.handle = region_id;
  v.s = name;
  return intern(std::move(v));
}

double ValueTable::number(ValueId v) const {
  const Value& x = values_[v];
  return x.kind == VKind::kInt ? static_cast<double>(x.i) : x.r;
}

std::string ValueTable::print(ValueId id, const std::vector<std::string>& names) const {
  if (id == kNoValue) return "?";
  const Value& v = values_[id];
  switch (v.kind) {
    case VKind::kNone: return "nothing";
    case VKind::kBool: return v.i ? "true" : "false";
    case VKind::kInt: return std::to_string(v.i);
    case VKind::kReal: return ir::format_number(v.r);
    case VKind::kString: return ir::quote_string(v.s);
    case VKind::kEntity:
      return static_cast<size_t>(v.i) < names.size() ? names[static_cast<size_t>(v.i)] : "?";
    case VKind::kRegion: return v.label ? "region#" + std::to_string(v.label) : v.s;
    case VKind::kPose: return v.label ? "pose#" + std::to_string(v.label) : "home";
    case VKind::kPath: return "path#" + std::to_string(v.label);
    case VKind::kState: return "start";
    case VKind::kGoal: return "goal";
    case VKind::kSet:
    case VKind::kSeq: {
      std::string s = v.kind == VKind::kSet ? "{" : "[";
      for (size_t i = 0; i < v.elems.size(); ++i) s += (i ? ", " : "") + print(v.elems[i], names);
      return s + (v.kind == VKind::kSet ? "}" : "]");
    }
  }
  return "?";
}

}  // namespace hpn::planner
