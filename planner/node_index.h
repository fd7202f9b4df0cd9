// The index of both searches' nodes (eager_search.cc, forward_search.cc):
// from a node's key (a regressed goal, a ground state) to its id, by open
// addressing with linear probing over (32 bits of hash, node id) pairs, 8
// bytes a slot, so a probe touches one array and keys are compared only when
// the hashes agree. The keys live in the nodes; the caller says how to
// compare one with a node and how to hash a node's key again when the table
// grows. Never erased: a cheaper path to a key overwrites its slot's id.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

namespace hpn::planner {

class NodeIndex {
 public:
  static constexpr uint32_t kEmpty = UINT32_MAX;
  struct Slot {
    uint32_t tag = 0;  // the hash's low 32 bits
    uint32_t id = kEmpty;
  };
  explicit NodeIndex(unsigned bits) : bits_(bits), slots_(size_t{1} << bits) {}

  // The slot holding the node whose key has `hash` and that `same(id)`
  // accepts, or the empty slot where it would go.
  template <class Same>
  Slot& slot(uint64_t hash, const Same& same) {
    size_t mask = slots_.size() - 1;
    for (size_t i = start(hash);; i = (i + 1) & mask) {
      Slot& s = slots_[i];
      if (s.id == kEmpty || (s.tag == static_cast<uint32_t>(hash) && same(s.id))) return s;
    }
  }
  // Fills an empty slot that slot() returned; may grow, which invalidates
  // slots and asks `hash_of(id)` of every node indexed.
  template <class HashOf>
  void fill(Slot& s, uint64_t hash, uint32_t id, const HashOf& hash_of) {
    s.tag = static_cast<uint32_t>(hash);
    s.id = id;
    if (++count_ * 2 > slots_.size()) grow(hash_of);
  }
  size_t size() const { return count_; }

 private:
  size_t start(uint64_t h) const { return static_cast<size_t>((h * 0x9E3779B97F4A7C15ull) >> (64 - bits_)); }
  template <class HashOf>
  void grow(const HashOf& hash_of) {
    std::vector<Slot> old(size_t{1} << ++bits_);
    old.swap(slots_);
    size_t mask = slots_.size() - 1;
    for (const Slot& s : old) {
      if (s.id == kEmpty) continue;
      size_t i = start(hash_of(s.id));
      while (slots_[i].id != kEmpty) i = (i + 1) & mask;
      slots_[i] = s;
    }
  }

  unsigned bits_;
  std::vector<Slot> slots_;
  size_t count_ = 0;
};

}  // namespace hpn::planner
