// Penalties of instances that missed their goal; the search is eager_search.cc.
#include "planner/search.h"

namespace hpn::planner {

std::vector<ValueId> Penalties::key(const StepInstance& s) const {
  std::vector<ValueId> k{s.op.value};
  size_t n = params_of.empty() ? s.env.size() : std::min<size_t>(s.env.size(), params_of[s.op.index()]);
  k.insert(k.end(), s.env.begin(), s.env.begin() + static_cast<std::ptrdiff_t>(n));
  return k;
}

void Penalties::add(const StepInstance& s) { ++counts_[key(s)]; }

double Penalties::of(const StepInstance& s) const {
  auto it = counts_.find(key(s));
  return it == counts_.end() ? 0.0 : per * it->second;
}

}  // namespace hpn::planner
