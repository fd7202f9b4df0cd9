// Ground atoms, literals, goals and the symbolic store.
//
// An atom is a fluent applied to argument values, interned to an AtomId. A
// literal is (atom, value), packed into one 64-bit word. A goal is a sorted,
// duplicate-free vector of literals with a precomputed hash, so duplicate
// detection in search is one hash lookup. The store holds the value of every
// stored atom in a dense array indexed by AtomId.
#pragma once
#include <algorithm>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "ir/ids.h"
#include "planner/values.h"

namespace hpn::planner {

using AtomId = uint32_t;

struct Atom {
  ir::FluentId fluent;
  std::vector<ValueId> args;
  bool operator==(const Atom& o) const { return fluent == o.fluent && args == o.args; }
};

// A borrowed view of an atom, for lookups that allocate nothing.
struct AtomView {
  ir::FluentId fluent;
  const ValueId* args;
  size_t n;
};

struct AtomHash {
  using is_transparent = void;
  size_t operator()(const Atom& a) const { return (*this)(AtomView{a.fluent, a.args.data(), a.args.size()}); }
  size_t operator()(const AtomView& a) const;
};

struct AtomEq {
  using is_transparent = void;
  bool operator()(const Atom& a, const Atom& b) const { return a == b; }
  bool operator()(const AtomView& a, const Atom& b) const {
    return a.fluent == b.fluent && a.n == b.args.size() && std::equal(a.args, a.args + a.n, b.args.begin());
  }
  bool operator()(const Atom& a, const AtomView& b) const { return (*this)(b, a); }
};

class AtomTable {
 public:
  AtomId intern(ir::FluentId f, std::vector<ValueId> args);
  AtomId intern(ir::FluentId f, const ValueId* args, size_t n);
  const Atom& get(AtomId a) const { return atoms_[a]; }
  ir::FluentId fluent(AtomId a) const { return fluents_[a]; }  // get(a).fluent, packed
  size_t size() const { return atoms_.size(); }
  // Atoms of one fluent, in interning order.
  const std::vector<AtomId>& of_fluent(ir::FluentId f) const;
  // Those whose argument `pos` is v (for pos < kIndexedArgs), likewise.
  static constexpr size_t kIndexedArgs = 255;
  const std::vector<AtomId>& with_arg(ir::FluentId f, size_t pos, ValueId v) const;

 private:
  std::vector<Atom> atoms_;
  std::vector<ir::FluentId> fluents_;
  std::unordered_map<Atom, AtomId, AtomHash, AtomEq> index_;
  std::vector<std::vector<AtomId>> by_fluent_;
  std::unordered_map<uint64_t, std::vector<AtomId>> by_arg_;  // by (fluent, pos, value)
  static uint64_t arg_key(ir::FluentId f, size_t pos, ValueId v) {
    return (static_cast<uint64_t>(f.index()) << 40) | (static_cast<uint64_t>(pos) << 32) | v;
  }
};

struct Lit {
  AtomId atom = 0;
  ValueId value = 0;
  uint64_t packed() const { return (static_cast<uint64_t>(atom) << 32) | value; }
  static Lit unpack(uint64_t p) { return Lit{static_cast<AtomId>(p >> 32), static_cast<ValueId>(p)}; }
  friend bool operator==(Lit a, Lit b) { return a.atom == b.atom && a.value == b.value; }
};

class Goal {
 public:
  Goal() = default;
  explicit Goal(std::vector<uint64_t> lits);  // sorts, deduplicates, hashes
  // Literals already canonical, with their hash (a stored goal's copy); the
  // assign_ calls reuse this goal's storage, so a scratch goal allocates once.
  void assign_canonical(const uint64_t* lits, size_t n, size_t hash) {
    lits_.assign(lits, lits + n);
    hash_ = hash;
  }
  // Replaces the literals by the union of two sorted vectors, merged (not sorted).
  void assign_merged(const std::vector<uint64_t>& a, const std::vector<uint64_t>& b);
  const std::vector<uint64_t>& lits() const { return lits_; }
  size_t size() const { return lits_.size(); }
  Lit at(size_t i) const { return Lit::unpack(lits_[i]); }
  size_t hash() const { return hash_; }
  bool operator==(const Goal& o) const { return hash_ == o.hash_ && lits_ == o.lits_; }
  // Two literals on one atom with different values: inconsistent.
  bool has_builtin_conflict() const;

 private:
  void canonicalise();  // sort, deduplicate, hash
  void rehash();

  std::vector<uint64_t> lits_;
  size_t hash_ = 0;
};

struct GoalHash {
  size_t operator()(const Goal& g) const { return g.hash(); }
};

// Values of stored atoms. Unset bool atoms read as false; other unset atoms as kNoValue.
class Store {
 public:
  ValueId get(AtomId a) const { return a < values_.size() ? values_[a] : kNoValue; }
  void set(AtomId a, ValueId v) {
    if (a >= values_.size()) values_.resize(a + 1, kNoValue);
    values_[a] = v;
  }
  const std::vector<ValueId>& raw() const { return values_; }
  bool operator==(const Store& o) const { return values_ == o.values_; }

 private:
  std::vector<ValueId> values_;
};

}  // namespace hpn::planner
