// Mutex invariants of a PDDL domain (pddl_invariants.h): a simple
// monotonicity analysis, checked against the initial state.
#include "frontend/pddl_invariants.h"

#include <algorithm>
#include <set>

#include "frontend/pddl_ast.h"

namespace hpn::frontend::pddl {

std::map<std::string, size_t> predicate_index(const Domain& d) {
  std::map<std::string, size_t> out;
  for (size_t i = 0; i < d.predicates.size(); ++i) out[d.predicates[i].name] = i;
  return out;
}

std::vector<bool> static_predicates(const Domain& d, const std::map<std::string, size_t>& index) {
  std::vector<bool> out(d.predicates.size(), true);
  auto changes = [&](const Atom& a) {
    auto it = index.find(a.pred);
    if (it != index.end()) out[it->second] = false;
  };
  for (const auto& a : d.actions) {
    for (const auto& e : a.eff) changes(e.atom);
    for (const auto& c : a.cond_eff) changes(c.eff.atom);
  }
  for (const auto& r : d.derived) changes(r.head);  // its atoms follow the others
  return out;
}

Invariants::Invariants(const Domain& d)
    : d_(d), pred_index_(predicate_index(d)), static_(static_predicates(d, pred_index_)) {}

std::string Invariants::key_type(const Element& e) const {
  return e.key < 0 ? "" : d_.predicates[e.pred].params[static_cast<size_t>(e.key)].type;
}

// Which element of g an atom belongs to (by predicate), or null. An atom
// whose arity is not its predicate's (declared twice, or used wrongly: an
// error the lowering reports) belongs to none.
const Element* Invariants::member(const Group& g, const Atom& a) const {
  auto it = pred_index_.find(a.pred);
  if (it == pred_index_.end() || a.args.size() != d_.predicates[it->second].params.size()) return nullptr;
  for (const auto& e : g) {
    if (e.pred == it->second) return &e;
  }
  return nullptr;
}

std::string Invariants::key_of(const Element& e, const Atom& a) const {
  return e.key < 0 ? "" : a.args[static_cast<size_t>(e.key)].name;
}

bool Invariants::monotone(const Group& g) const {
  for (const auto& a : d_.actions) {
    // A conditional add is not balanced by this simple analysis.
    for (const auto& c : a.cond_eff) {
      if (!c.eff.negated && member(g, c.eff.atom)) return false;
    }
    std::set<std::string> added_keys;
    for (const auto& add : a.eff) {
      if (add.negated) continue;
      const Element* e = member(g, add.atom);
      if (!e) continue;
      std::string k = key_of(*e, add.atom);
      if (!added_keys.insert(k).second) return false;  // two atoms of one key added
      bool balanced = false;
      for (const auto& del : a.eff) {
        if (!del.negated) continue;
        const Element* f = member(g, del.atom);
        if (!f || key_of(*f, del.atom) != k || same_atom(del.atom, add.atom)) continue;
        for (const auto& pre : a.pre) {
          if (!pre.negated && !pre.equality && same_atom(pre.atom, del.atom)) balanced = true;
        }
      }
      if (!balanced) return false;
    }
  }
  return true;
}

// Every monotone group (maximality is decided after the init check).
std::vector<Group> Invariants::monotone_groups() const {
  std::vector<Element> elems;
  std::set<std::string> derived;  // no effect bounds a derived predicate's atoms
  for (const auto& r : d_.derived) derived.insert(r.head.pred);
  for (size_t p = 0; p < d_.predicates.size(); ++p) {
    if (static_[p] || derived.count(d_.predicates[p].name)) continue;
    int arity = static_cast<int>(d_.predicates[p].params.size());
    elems.push_back(Element{p, -1});
    for (int k = 0; k < arity; ++k) elems.push_back(Element{p, k});
  }
  if (elems.size() > 60) elems.resize(60);
  std::vector<Group> valid;
  auto consider = [&](Group g) {
    std::sort(g.begin(), g.end());
    for (size_t i = 1; i < g.size(); ++i) {
      if (g[i].pred == g[i - 1].pred) return;  // one key per predicate
    }
    bool keyless = g[0].key < 0;
    for (const auto& e : g) {
      if ((e.key < 0) != keyless) return;
      if (!keyless && key_type(e) != key_type(g[0])) return;
    }
    // A single element must be able to hold two distinct atoms with one key.
    if (g.size() == 1) {
      size_t arity = d_.predicates[g[0].pred].params.size();
      if ((keyless && arity == 0) || (!keyless && arity < 2)) return;
    }
    if (monotone(g)) valid.push_back(std::move(g));
  };
  for (size_t i = 0; i < elems.size(); ++i) {
    consider({elems[i]});
    for (size_t j = i + 1; j < elems.size(); ++j) {
      consider({elems[i], elems[j]});
      for (size_t k = j + 1; k < elems.size(); ++k) {
        consider({elems[i], elems[j], elems[k]});
        // Groups of four (a crate clear, under another, lifted or in a
        // truck) while the candidates are few enough to try them all.
        if (elems.size() > kMaxElementsForFour) continue;
        for (size_t l = k + 1; l < elems.size(); ++l) consider({elems[i], elems[j], elems[k], elems[l]});
      }
    }
  }
  return valid;
}

// The groups that no other group includes (applied after the check against
// the initial state: a larger group that init refutes must not hide a
// smaller one that holds).
std::vector<Group> Invariants::maximal(const std::vector<Group>& valid) {
  std::vector<Group> out;
  for (size_t i = 0; i < valid.size(); ++i) {
    bool sub = false;
    for (size_t j = 0; j < valid.size() && !sub; ++j) {
      if (i == j || valid[j].size() <= valid[i].size()) continue;
      sub = std::includes(valid[j].begin(), valid[j].end(), valid[i].begin(), valid[i].end());
    }
    if (!sub) out.push_back(valid[i]);
  }
  return out;
}

bool Invariants::holds_in(const Group& g, const std::vector<Atom>& init) const {
  std::set<std::string> keys;
  for (const auto& a : init) {
    const Element* e = member(g, a);
    if (!e || a.args.size() != d_.predicates[e->pred].params.size()) continue;
    if (!keys.insert(key_of(*e, a)).second) return false;
  }
  return true;
}

void Invariants::conflicts(const std::vector<Group>& groups, ast::Domain* out) const {
  std::set<std::string> seen;
  for (const auto& g : groups) {
    for (size_t i = 0; i < g.size(); ++i) {
      for (size_t j = i; j < g.size(); ++j) {
        if (i == j && d_.predicates[g[i].pred].params.size() < (g[i].key < 0 ? 1u : 2u)) continue;
        ast::ConflictDecl c;
        c.loc = d_.loc;
        int fresh = 0;
        std::string sig;
        for (size_t m : {i, j}) {
          const Predicate& p = d_.predicates[g[m].pred];
          Atom a;
          a.pred = p.name;
          a.loc = p.loc;
          for (size_t k = 0; k < p.params.size(); ++k) {
            bool key = static_cast<int>(k) == g[m].key;
            a.args.push_back(Term{key ? "K" : "V" + std::to_string(++fresh), true, p.loc});
          }
          sig += p.name + ":" + std::to_string(g[m].key) + ";";
          c.lits.push_back(to_literal(a, false));
        }
        if (seen.insert(sig).second) out->conflicts.push_back(std::move(c));
      }
    }
  }
}

}  // namespace hpn::frontend::pddl
