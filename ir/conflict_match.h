// The one matcher of `conflict` declarations, shared by the front end (a
// problem's goal and an operator's preconditions, as written) and the
// planner (regressed goals, as values): each literal of the conflict is
// given, in order, a distinct candidate literal that it matches,
// backtracking over the choices. What matching one literal means (how its
// arguments bind and compare) belongs to the caller's `Side`:
//   candidates(k)  the candidate indices worth trying for conflict literal k
//                  (a range of size_t, e.g. a std::span)
//   match(k, i)    matches literal k to candidate i, binding its variables
//   mark(), undo(m) take back the bindings made since mark() returned m
//   done()         all literals matched: does the rest (a `when`) hold?
// On a match, `used` lists the candidates, in the conflict's order.
#pragma once
#include <algorithm>
#include <cstddef>
#include <vector>

namespace hpn::ir {

template <class Side>
bool match_conflict(Side& side, size_t literals, std::vector<size_t>* used, size_t k = 0) {
  if (k == literals) return side.done();
  for (size_t i : side.candidates(k)) {
    if (std::find(used->begin(), used->end(), i) != used->end()) continue;
    size_t mark = side.mark();
    if (side.match(k, i)) {
      used->push_back(i);
      if (match_conflict(side, literals, used, k + 1)) return true;
      used->pop_back();
    }
    side.undo(mark);
  }
  return false;
}

}  // namespace hpn::ir
