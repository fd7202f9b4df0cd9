// Mutex invariants of a PDDL domain, as `conflict`s (docs/pddl.md): groups
// of up to four (predicate, key argument) pairs such that every action that
// adds an atom of a group deletes, and requires, another with the same key,
// and the initial state has at most one atom of the group per key.
#pragma once
#include <map>
#include <string>
#include <vector>

#include "frontend/ast.h"
#include "frontend/pddl.h"

namespace hpn::frontend::pddl {

inline bool same_atom(const Atom& a, const Atom& b) {
  if (a.pred != b.pred || a.args.size() != b.args.size()) return false;
  for (size_t i = 0; i < a.args.size(); ++i) {
    if (a.args[i].name != b.args[i].name) return false;
  }
  return true;
}

// One member of an invariant group: a predicate and the position of its key
// argument (-1: the group has no key).
struct Element {
  size_t pred;
  int key;
  bool operator<(const Element& o) const { return pred < o.pred || (pred == o.pred && key < o.key); }
  bool operator==(const Element& o) const { return pred == o.pred && key == o.key; }
};
using Group = std::vector<Element>;

// The index of each predicate by name, and which predicates no action changes.
std::map<std::string, size_t> predicate_index(const Domain& d);
std::vector<bool> static_predicates(const Domain& d, const std::map<std::string, size_t>& index);

// Candidate elements up to which groups of four are tried (C(30, 4) = 27,405).
inline constexpr size_t kMaxElementsForFour = 30;

class Invariants {
 public:
  explicit Invariants(const Domain& d);

  // Every monotone group (maximality is decided after the init check).
  std::vector<Group> monotone_groups() const;
  // Whether the initial state has at most one atom of the group per key.
  bool holds_in(const Group& g, const std::vector<Atom>& init) const;
  // The groups that no other group includes.
  static std::vector<Group> maximal(const std::vector<Group>& valid);
  // Each pair of members of each group as a conflict.
  void conflicts(const std::vector<Group>& groups, ast::Domain* out) const;

 private:
  std::string key_type(const Element& e) const;
  const Element* member(const Group& g, const Atom& a) const;
  std::string key_of(const Element& e, const Atom& a) const;
  bool monotone(const Group& g) const;

  const Domain& d_;
  std::map<std::string, size_t> pred_index_;
  std::vector<bool> static_;
};

}  // namespace hpn::frontend::pddl
