// Atom interning and goal canonicalisation.
#include "planner/state.h"

#include <algorithm>

namespace hpn::planner {

size_t AtomHash::operator()(const AtomView& a) const {
  uint64_t h = a.fluent.value * 0x9E3779B97F4A7C15ull;
  for (size_t i = 0; i < a.n; ++i) h ^= a.args[i] + 0x9E3779B97F4A7C15ull + (h << 6) + (h >> 2);
  return static_cast<size_t>(h);
}

AtomId AtomTable::intern(ir::FluentId f, const ValueId* args, size_t n) {
  auto it = index_.find(AtomView{f, args, n});
  if (it != index_.end()) return it->second;
  return intern(f, std::vector<ValueId>(args, args + n));
}

AtomId AtomTable::intern(ir::FluentId f, std::vector<ValueId> args) {
  auto it = index_.find(AtomView{f, args.data(), args.size()});
  if (it != index_.end()) return it->second;
  Atom key{f, std::move(args)};
  AtomId id = static_cast<AtomId>(atoms_.size());
  index_.emplace(key, id);
  atoms_.push_back(std::move(key));
  fluents_.push_back(f);
  if (f.index() >= by_fluent_.size()) by_fluent_.resize(f.index() + 1);
  by_fluent_[f.index()].push_back(id);
  const auto& a = atoms_.back().args;
  for (size_t pos = 0; pos < a.size() && pos < kIndexedArgs; ++pos)
    by_arg_[arg_key(f, pos, a[pos])].push_back(id);
  return id;
}

const std::vector<AtomId>& AtomTable::with_arg(ir::FluentId f, size_t pos, ValueId v) const {
  static const std::vector<AtomId> kEmpty;
  auto it = by_arg_.find(arg_key(f, pos, v));
  return it == by_arg_.end() ? kEmpty : it->second;
}

const std::vector<AtomId>& AtomTable::of_fluent(ir::FluentId f) const {
  static const std::vector<AtomId> kEmpty;
  return f.index() < by_fluent_.size() ? by_fluent_[f.index()] : kEmpty;
}

Goal::Goal(std::vector<uint64_t> lits) : lits_(std::move(lits)) { canonicalise(); }

void Goal::assign_merged(const std::vector<uint64_t>& a, const std::vector<uint64_t>& b) {
  lits_.resize(a.size() + b.size());
  size_t i = 0, j = 0, n = 0;
  while (i < a.size() || j < b.size()) {
    uint64_t x = j == b.size() || (i < a.size() && a[i] < b[j]) ? a[i++] : b[j++];
    if (n == 0 || lits_[n - 1] != x) lits_[n++] = x;
  }
  lits_.resize(n);
  rehash();
}

void Goal::canonicalise() {
  std::sort(lits_.begin(), lits_.end());
  lits_.erase(std::unique(lits_.begin(), lits_.end()), lits_.end());
  rehash();
}

void Goal::rehash() {
  uint64_t h = 1469598103934665603ull;
  for (uint64_t l : lits_) {
    h ^= l;
    h *= 1099511628211ull;
    h ^= h >> 29;
  }
  hash_ = static_cast<size_t>(h);
}

bool Goal::has_builtin_conflict() const {
  for (size_t i = 1; i < lits_.size(); ++i) {
    if ((lits_[i] >> 32) == (lits_[i - 1] >> 32)) return true;
  }
  return false;
}

}  // namespace hpn::planner
