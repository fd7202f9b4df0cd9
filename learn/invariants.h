// Invariants of a learned domain, written as `conflict`s so that regression
// prunes the goals no state can satisfy (docs/learning.md). A candidate is
// a pair of lifted literals sharing variables (at most one variable of the
// second free); it is kept when no recorded state has both, and when every
// learned operator keeps it: an operator that makes one literal hold either
// makes the other fail, or has a precondition that conflicts with the other
// (by a kept candidate, or by giving its atom another value). The last is a
// greatest fixpoint, as in invariant synthesis for classical planning. It
// takes the variables of one operator for distinct objects, as they are in
// every recorded transition.
#pragma once
#include <map>
#include <string>
#include <vector>

#include "learn/learner.h"
#include "learn/records.h"
#include "learn/types.h"

namespace hpn::learn {

std::vector<LearnedConflict> learn_conflicts(const Records& r,
                                             const std::map<std::string, Signature>& fluents,
                                             const std::vector<LearnedOperator>& ops, const Types& types);

}  // namespace hpn::learn
