// The landmarks' label propagation and the landmark count.
#include "planner/landmarks.h"

#include <algorithm>
#include <deque>
#include <unordered_map>

namespace hpn::planner {
namespace {

// At most this many orderings in all; beyond, landmarks are reached when
// they hold, whatever came before.
constexpr size_t kMaxOrderings = 4000000;

// The relaxed task's units (grounding.h), with the units needing each fact.
struct Units {
  std::vector<std::vector<uint32_t>> pre, add;
  std::vector<std::vector<uint32_t>> watchers;  // by fact: the units needing it

  explicit Units(const GroundTask& t) : watchers(t.facts.size()) {
    for_each_relaxed_unit(t, [&](uint32_t, const std::vector<uint32_t>& p, const uint32_t* a, size_t n) {
      for (uint32_t f : p) watchers[f].push_back(static_cast<uint32_t>(pre.size()));
      pre.push_back(p);
      add.emplace_back(a, a + n);
    });
  }
};

// The units waiting to be (re)evaluated: a unit is queued once all its
// preconditions are labelled, and again when one of their labels changes.
struct UnitQueue {
  const Units& units;
  std::vector<uint32_t> unsat;  // by unit: preconditions not labelled yet
  std::vector<bool> queued;
  std::deque<uint32_t> queue;

  explicit UnitQueue(const Units& u) : units(u), unsat(u.pre.size()), queued(u.pre.size(), false) {
    for (size_t i = 0; i < u.pre.size(); ++i) unsat[i] = static_cast<uint32_t>(u.pre[i].size());
  }
  void enqueue(uint32_t u) {
    if (!queued[u]) {
      queued[u] = true;
      queue.push_back(u);
    }
  }
  // f is labelled for the first time.
  void first_label(uint32_t f, std::vector<bool>* labelled) {
    (*labelled)[f] = true;
    for (uint32_t w : units.watchers[f]) {
      if (--unsat[w] == 0) enqueue(w);
    }
  }
  // f's label changed.
  void changed(uint32_t f) {
    for (uint32_t w : units.watchers[f]) {
      if (unsat[w] == 0) enqueue(w);
    }
  }
  bool pop(uint32_t* u) {
    if (queue.empty()) return false;
    *u = queue.front();
    queue.pop_front();
    queued[*u] = false;
    return true;
  }
};

// The facts whose label is themselves for good: the start's, and a derived
// atom's failing value (free, as in h_FF).
std::vector<bool> fixed_facts(const GroundTask& t) {
  std::vector<bool> fixed(t.facts.size(), false);
  for (uint32_t f = 0; f < t.facts.size(); ++f) {
    if (t.initial[f]) fixed[f] = true;
  }
  for (const auto& d : t.derived) {
    if (d.fails >= 0) fixed[static_cast<uint32_t>(d.fails)] = true;
  }
  return fixed;
}

}  // namespace

// Labels shrink from "every fact" (not labelled yet) to a fixpoint, the
// same whatever the order: a unit is (re)evaluated whenever all its
// preconditions are labelled and one of their labels has changed.
void Landmarks::propagate(const GroundTask& t, uint64_t max_work,
                          std::chrono::steady_clock::time_point deadline,
                          std::vector<std::vector<uint32_t>>* label, std::vector<bool>* labelled) {
  Units units(t);
  const size_t n = units.pre.size();
  UnitQueue q(units);
  const std::vector<bool> fixed = fixed_facts(t);
  for (uint32_t f = 0; f < t.facts.size(); ++f) {
    if (!fixed[f]) continue;
    (*label)[f] = {f};
    q.first_label(f, labelled);
  }
  for (uint32_t u = 0; u < n; ++u) {
    if (q.unsat[u] == 0) q.enqueue(u);
  }
  std::vector<uint32_t> stamp(t.facts.size(), 0), together;
  uint32_t now = 0;
  uint64_t units_done = 0;
  uint32_t u;
  while (q.pop(&u)) {
    // The union of the preconditions' labels, stamped.
    ++now;
    together.clear();
    for (uint32_t p : units.pre[u]) {
      work_ += (*label)[p].size();
      for (uint32_t x : (*label)[p]) {
        if (stamp[x] != now) {
          stamp[x] = now;
          together.push_back(x);
        }
      }
    }
    if (work_ > max_work || ((units_done++ & 1023) == 0 && std::chrono::steady_clock::now() > deadline)) {
      label->clear();
      return;
    }
    bool sorted = false;
    for (uint32_t f : units.add[u]) {
      if (fixed[f]) continue;
      auto& l = (*label)[f];
      bool changed = false;
      if (!(*labelled)[f]) {
        if (!sorted) std::sort(together.begin(), together.end());
        sorted = true;
        l = together;
        l.insert(std::lower_bound(l.begin(), l.end(), f), f);
        l.erase(std::unique(l.begin(), l.end()), l.end());
        q.first_label(f, labelled);
        changed = true;
      } else {
        size_t before = l.size();
        l.erase(std::remove_if(l.begin(), l.end(), [&](uint32_t x) { return x != f && stamp[x] != now; }),
                l.end());
        changed = l.size() != before;
        work_ += before;
      }
      if (changed && (*labelled)[f]) q.changed(f);
    }
  }
}

Landmarks::Landmarks(const GroundTask& t, uint64_t max_work, std::chrono::steady_clock::time_point deadline) {
  std::vector<std::vector<uint32_t>> label(t.facts.size());
  std::vector<bool> labelled(t.facts.size(), false);
  propagate(t, max_work, deadline, &label, &labelled);
  if (label.empty()) return;
  std::vector<uint32_t> facts;
  for (uint32_t g : t.goal) {
    if (!labelled[g]) return;  // relaxed-unreachable: h_FF says so
    facts.insert(facts.end(), label[g].begin(), label[g].end());
  }
  std::sort(facts.begin(), facts.end());
  facts.erase(std::unique(facts.begin(), facts.end()), facts.end());
  std::unordered_map<uint32_t, uint32_t> index;
  for (uint32_t i = 0; i < facts.size(); ++i) index.emplace(facts[i], i);
  fact_ = facts;
  words_ = fact_.size() / 64 + 1;
  goal_.assign(fact_.size(), false);
  for (uint32_t g : t.goal) goal_[index.at(g)] = true;
  before_.resize(fact_.size());
  size_t orderings = 0;
  for (uint32_t l = 0; l < fact_.size(); ++l) {
    for (uint32_t x : label[fact_[l]]) {
      auto it = index.find(x);
      if (x != fact_[l] && it != index.end()) before_[l].push_back(it->second);
    }
    orderings += before_[l].size();
  }
  if (orderings > kMaxOrderings) {
    for (auto& b : before_) b.clear();
  }
}

void Landmarks::initial(const uint64_t* state, uint64_t* reached) const {
  std::fill(reached, reached + words_, 0);
  for (uint32_t l = 0; l < fact_.size(); ++l) {
    if (has(state, fact_[l])) reached[l / 64] |= uint64_t{1} << (l % 64);
  }
}

void Landmarks::progress(const uint64_t* parent_reached, const uint64_t* state, uint64_t* reached) const {
  std::copy(parent_reached, parent_reached + words_, reached);
  for (uint32_t l = 0; l < fact_.size(); ++l) {
    if (has(parent_reached, l) || !has(state, fact_[l])) continue;
    const auto& b = before_[l];
    if (std::all_of(b.begin(), b.end(), [&](uint32_t p) { return has(parent_reached, p); }))
      reached[l / 64] |= uint64_t{1} << (l % 64);
  }
}

double Landmarks::estimate(const uint64_t* state, const uint64_t* reached) const {
  uint32_t count = 0;
  for (uint32_t l = 0; l < fact_.size(); ++l) {
    if (!has(reached, l)) {
      ++count;
    } else if (goal_[l] && !has(state, fact_[l])) {
      ++count;  // needed again
    }
  }
  return count;
}

}  // namespace hpn::planner
