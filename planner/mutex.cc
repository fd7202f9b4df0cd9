// h^2 reachability over the goal's closure, and the mutex test of a goal.
#include "planner/mutex.h"

#include <algorithm>

namespace hpn::planner {

MutexPairs::MutexPairs(Task& task, World& world, const Levels& levels, const Goal& root,
                       InstanceCache& instances, bool enable) {
  if (!enable || !grounds_completely(task, world)) return;
  if (!ground(task, world, levels, root, instances, &t_)) return;
  // The fixpoint below reads an action's adds as certain: not so for
  // conditional effects, so such a task gets no pairs (nothing is pruned).
  if (t_.conditional || !t_.rules.empty()) return;  // (nor derived facts)
  fixpoint();
  enabled_ = true;
}

void MutexPairs::fixpoint() {
  const size_t n = t_.facts.size();
  words_ = (n + 63) / 64;
  rows_.assign(n * words_, 0);
  reach1_.assign(n, false);
  auto set2 = [&](uint32_t a, uint32_t b) {
    uint64_t& w = rows_[a * words_ + b / 64];
    uint64_t bit = uint64_t{1} << (b % 64);
    if (w & bit) return false;
    w |= bit;
    rows_[b * words_ + a / 64] |= uint64_t{1} << (a % 64);
    return true;
  };
  for (uint32_t a = 0; a < n; ++a) {
    if (!t_.initial[a]) continue;
    reach1_[a] = true;
    for (uint32_t b = 0; b < n; ++b) {
      if (t_.initial[b]) set2(a, b);
    }
  }
  std::vector<uint64_t> mask(words_);
  for (bool changed = true; changed;) {
    changed = false;
    for (const GroundAction& act : t_.actions) {
      bool applicable = true;
      for (size_t i = 0; i < act.pre.size() && applicable; ++i) {
        applicable = reach1_[act.pre[i]];
        for (size_t j = i + 1; j < act.pre.size() && applicable; ++j)
          applicable = reach2(act.pre[i], act.pre[j]);
      }
      if (!applicable) continue;
      for (uint32_t e : act.add) {
        if (!reach1_[e]) {
          reach1_[e] = true;
          changed = true;
        }
        for (uint32_t e2 : act.add) changed = set2(e, e2) || changed;
      }
      // The facts that may hold beside all preconditions and that the action
      // leaves alone hold beside each of its effects afterwards.
      std::fill(mask.begin(), mask.end(), ~uint64_t{0});
      if (n % 64) mask.back() = (uint64_t{1} << (n % 64)) - 1;
      for (uint32_t p : act.pre) {
        const uint64_t* row = &rows_[p * words_];
        for (size_t w = 0; w < words_; ++w) mask[w] &= row[w];
      }
      if (act.pre.empty()) {
        for (uint32_t f = 0; f < n; ++f) {
          if (!reach1_[f]) mask[f / 64] &= ~(uint64_t{1} << (f % 64));
        }
      }
      for (uint32_t c : act.changed) mask[c / 64] &= ~(uint64_t{1} << (c % 64));
      for (size_t w = 0; w < words_; ++w) {
        for (uint64_t bits = mask[w]; bits; bits &= bits - 1) {
          uint32_t f = static_cast<uint32_t>(w * 64 + static_cast<size_t>(__builtin_ctzll(bits)));
          for (uint32_t e : act.add) changed = set2(e, f) || changed;
        }
      }
    }
  }
}

bool MutexPairs::violated(const Goal& g, const std::vector<uint64_t>& fresh) const {
  if (!enabled_) return false;
  ids_.clear();
  for (uint64_t y : g.lits()) {
    int32_t b = t_.id(y);
    if (b >= 0) ids_.push_back(static_cast<uint32_t>(b));
  }
  for (uint64_t x : fresh) {
    int32_t a = t_.id(x);
    if (a < 0) continue;
    if (!reach1_[static_cast<size_t>(a)]) return true;
    for (uint32_t b : ids_) {
      if (b != static_cast<uint32_t>(a) && !reach2(static_cast<uint32_t>(a), b)) return true;
    }
  }
  return false;
}

uint64_t MutexPairs::count() const {
  uint64_t n = 0;
  for (uint32_t a = 0; a < t_.facts.size(); ++a) {
    for (uint32_t b = a + 1; b < t_.facts.size(); ++b) n += reach1_[a] && reach1_[b] && !reach2(a, b);
  }
  return n;
}

}  // namespace hpn::planner
