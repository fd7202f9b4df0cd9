// The open lists of both searches: binary heaps of entries (OpenEntry,
// smallest first), one for every node and one for the successors through helpful or
// preferred operators, served in turn; each time the best h improves the
// second gets kBoost turns ahead (LAMA's boost; measured forward: a boost of
// 0 or 100 left 5 and 3 IPC instances slower than lama-first).
#pragma once
#include <cstdint>
#include <functional>
#include <queue>
#include <vector>

#include "planner/heuristic.h"

namespace hpn::planner {

// An entry of either search's open lists, smallest first: by f, then the
// first half of a node's expansion before its rest (regression's partial
// expansion, eager_search.cc), then by the smaller h, then by the earlier
// node, so the same input always gives the same order.
struct OpenEntry {
  double f;
  double h;
  uint32_t id;
  bool rest = false;  // the second half of a node's expansion
  bool operator>(const OpenEntry& o) const {
    if (f != o.f) return f > o.f;
    if (rest != o.rest) return rest;
    if (h != o.h) return h > o.h;
    return id > o.id;
  }
};

// A node's f: g + w·h for A* and weighted A*, h alone for greedy search.
inline double priority(SearchKind search, double weight, double g, double h) {
  return search == SearchKind::kGbfs ? h : g + weight * h;
}

template <class Entry>
class OpenLists {
 public:
  static constexpr int64_t kBoost = 1000;

  // With `two` false, only the first list is used.
  explicit OpenLists(bool two) : two_(two) {}

  void push(const Entry& e, bool preferred) {
    lists_[0].push(e);
    if (preferred && two_) lists_[1].push(e);
  }
  // Tells the lists a node's h: an improvement serves the preferred first.
  void seen_h(double h) {
    if (h < best_h_) {
      best_h_ = h;
      turn_[1] -= kBoost;
    }
  }
  // The next entry from the list whose turn it is; false when both are empty.
  bool pop(Entry* out) {
    int which = two_ && !lists_[1].empty() && (lists_[0].empty() || turn_[1] <= turn_[0]) ? 1 : 0;
    if (lists_[which].empty()) return false;
    ++turn_[which];
    *out = lists_[which].top();
    lists_[which].pop();
    return true;
  }

 private:
  bool two_;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> lists_[2];
  int64_t turn_[2] = {0, 0};
  double best_h_ = kInfiniteCost;
};

}  // namespace hpn::planner
