// Derived fluents (PDDL's :derived): the ground rules of a problem, and the
// two things the planner does with them. derive() recomputes every derived
// atom of a store from the others, the rules applied to a fixpoint stratum by
// stratum; explain() gives literals of the other fluents whose holding in a
// state makes a derived literal hold there, so that a plan's step goals can
// be regressed through steps that change what the rules derive.
#pragma once
#include <unordered_map>
#include <vector>

#include "planner/state.h"

namespace hpn::planner {

struct GroundAxiom {
  AtomId head;            // a bool atom: it holds where every literal of body does
  std::vector<Lit> body;  // bool literals
  uint32_t stratum = 0;
};

class Axioms {
 public:
  // Rules are added in ascending order of stratum.
  void add(GroundAxiom a);
  bool empty() const { return rules_.empty(); }
  const std::vector<GroundAxiom>& rules() const { return rules_; }
  // The rules of a derived atom (empty for any other atom).
  const std::vector<uint32_t>& of(AtomId head) const;
  bool derived(AtomId atom) const { return by_head_.count(atom) > 0; }

  void derive(Store& s) const;
  // Appends to `out` literals of underived fluents that hold in `s` and
  // make `x` (which holds in `s`) hold.
  void explain(Lit x, const Store& s, std::vector<Lit>* out) const;

 private:
  static bool holds(const Store& s, Lit l);
  // derive(), recording the rule that first derived each atom.
  void derive(Store& s, std::unordered_map<AtomId, uint32_t>* support) const;

  std::vector<GroundAxiom> rules_;
  std::vector<AtomId> heads_;  // each derived atom once
  std::unordered_map<AtomId, std::vector<uint32_t>> by_head_;
};

}  // namespace hpn::planner
