// Penalties of instances that missed their goal; the search is eager_search.cc.
#include "planner/search.h"

namespace hpn::planner {

std::vector<ValueId> Penalties::key(const StepInstance& s) {
  std::vector<ValueId> k{s.op.value};
  k.insert(k.end(), s.env.begin(), s.env.end());
  return k;
}

void Penalties::add(const StepInstance& s) { ++counts_[key(s)]; }

double Penalties::of(const StepInstance& s) const {
  auto it = counts_.find(key(s));
  return it == counts_.end() ? 0.0 : per * it->second;
}

}  // namespace hpn::planner
