// Derived fluents: fixpoints and explanations (axioms.h).
#include "planner/axioms.h"

#include <functional>
#include <unordered_set>

#include "planner/values.h"

namespace hpn::planner {

void Axioms::add(GroundAxiom a) {
  auto [it, fresh] = by_head_.try_emplace(a.head);
  if (fresh) heads_.push_back(a.head);
  it->second.push_back(static_cast<uint32_t>(rules_.size()));
  rules_.push_back(std::move(a));
}

const std::vector<uint32_t>& Axioms::of(AtomId head) const {
  static const std::vector<uint32_t> none;
  auto it = by_head_.find(head);
  return it == by_head_.end() ? none : it->second;
}

bool Axioms::holds(const Store& s, Lit l) {
  ValueId v = s.get(l.atom);
  return (v == kNoValue ? kFalse : v) == l.value;
}

void Axioms::derive(Store& s) const { derive(s, nullptr); }

void Axioms::derive(Store& s, std::unordered_map<AtomId, uint32_t>* support) const {
  for (AtomId h : heads_) s.set(h, kFalse);
  for (size_t begin = 0; begin < rules_.size();) {
    size_t end = begin;
    while (end < rules_.size() && rules_[end].stratum == rules_[begin].stratum) ++end;
    for (bool changed = true; changed;) {
      changed = false;
      for (size_t r = begin; r < end; ++r) {
        const GroundAxiom& a = rules_[r];
        if (s.get(a.head) == kTrue) continue;
        bool all = true;
        for (Lit b : a.body) all = all && holds(s, b);
        if (!all) continue;
        s.set(a.head, kTrue);
        if (support) (*support)[a.head] = static_cast<uint32_t>(r);
        changed = true;
      }
    }
    begin = end;
  }
}

void Axioms::explain(Lit x, const Store& s, std::vector<Lit>* out) const {
  Store copy = s;
  std::unordered_map<AtomId, uint32_t> support;
  derive(copy, &support);
  std::unordered_set<uint64_t> seen;
  std::function<void(Lit)> expand = [&](Lit l) {
    if (!seen.insert(l.packed()).second) return;
    if (!derived(l.atom)) return out->push_back(l);
    if (l.value == kTrue) {
      auto it = support.find(l.atom);
      if (it == support.end()) return;  // it does not hold: nothing explains it
      for (Lit b : rules_[it->second].body) expand(b);
      return;
    }
    // Not derived: every rule for it has a literal that fails in s.
    for (uint32_t r : of(l.atom)) {
      for (Lit b : rules_[r].body) {
        if (holds(copy, b)) continue;
        expand(Lit{b.atom, b.value == kTrue ? kFalse : kTrue});
        break;
      }
    }
  };
  expand(x);
}

}  // namespace hpn::planner
