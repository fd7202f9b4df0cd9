// Inconsistent goals: the built-in rule (one atom, two values) and the
// domain's `conflict` declarations, matched against a goal's literals.
// Conflicts are indexed by fluent, and only tuples that contain at least one
// newly added literal are examined, since the rest of a preimage came from a
// goal that was already consistent. Conflicts of two literals, the usual
// kind, are decided per pair of literals and remembered for the checker's
// life (one PLAN call, in which the world does not change).
#pragma once
#include <algorithm>
#include <string>
#include <vector>

#include "planner/state.h"
#include "planner/task.h"
#include "planner/world.h"

namespace hpn::planner {

class ConflictChecker {
 public:
  // `flat_start`: a flat PLAN call's; `start` in a `when` is then the flat
  // start state (planner/eval.h).
  ConflictChecker(Task& task, World& world, bool flat_start = false);
  // Is `g` inconsistent? `fresh` lists the literals new in g (all of them when null).
  // On true, `why` (when not null) describes the conflict.
  bool inconsistent(const Goal& g, const std::vector<uint64_t>* fresh, std::string* why);

 private:
  // A conflict literal compiled for matching: each argument (the value last)
  // is a variable to bind or compare, a constant, or an expression to evaluate.
  struct PatArg {
    enum Kind : uint8_t { kSlot, kConst, kExpr } kind = kExpr;
    bool check_type = false;  // kSlot: the slot's type is narrower than the fluent's
    uint32_t slot = 0;
    ValueId value = kNoValue;
    const ir::Expr* expr = nullptr;
  };
  struct Pattern {
    ir::FluentId fluent;
    std::vector<PatArg> args;
  };
  PatArg compile(const ir::Expr& e, ir::TypeRef declared);
  bool when_holds(size_t conflict);
  bool pair_conflicts(Lit a, Lit b);                            // some two-literal conflict, either order
  bool pair_conflicts_memo(Lit a, Lit b);                       // the same, remembered
  bool pairs_inconsistent(const std::vector<uint64_t>& fresh);  // over lits_
  // Does `conflict` match the goal with its literal `anchor_pos` at the goal's literal `anchor_lit`?
  bool match_from(size_t conflict, size_t anchor_pos, size_t anchor_lit);
  struct Side;
  const std::vector<size_t>& bucket(ir::FluentId f) const { return buckets_[f.index()]; }
  bool match_arg(const PatArg& a, ValueId v);
  bool match_lit(const Pattern& pat, Lit lit);
  void undo(size_t mark);

  Task& task_;
  World& world_;
  bool flat_start_;
  std::vector<std::vector<Pattern>> patterns_;  // by conflict, by literal
  // `when A != B` on two variables, by conflict: the slots, checked without the evaluator.
  std::vector<std::pair<uint32_t, uint32_t>> when_ne_;
  std::vector<bool> is_pair_;      // by conflict: exactly two literals
  std::vector<size_t> pair_list_;  // those conflicts
  bool has_general_ = false;       // some conflict is not a pair
  // Does a pair conflict join fluents fa and fb? A matrix [fa * fluents + fb]
  // up to kDensePairFluents fluents, else each fluent's sorted partners (a
  // matrix of 40,000 fluents is 200 MB, cleared on every search).
  static constexpr size_t kDensePairFluents = 4096;
  bool joined(uint32_t fa, uint32_t fb) const {
    return partners_.empty() ? pair_fluents_[fa * fluents_ + fb]
                             : std::binary_search(partners_[fa].begin(), partners_[fa].end(), fb);
  }
  size_t fluents_ = 0;
  std::vector<bool> pair_fluents_;
  std::vector<std::vector<uint32_t>> partners_;
  // Pairs already decided. Literals get dense ids (per atom, a chain of
  // values), and a matrix over them holds each pair's answer; past
  // kMaxDense literals, a direct-mapped table keyed by the pair takes over.
  static constexpr uint32_t kNoDense = UINT32_MAX;
  static constexpr size_t kMaxDense = 2048;
  uint32_t dense_id(Lit l);
  bool pair_conflicts_dense(uint32_t i, uint32_t j);
  std::vector<uint32_t> atom_first_;                 // by atom: its first dense id
  std::vector<std::pair<ValueId, uint32_t>> dense_;  // by dense id: (value, next of the atom)
  std::vector<Lit> dense_lit_;
  std::vector<uint8_t> matrix_;  // [i * cap_ + j]: 0 unknown, 1 no, 2 conflict
  size_t cap_ = 0;
  struct PairMemo {
    uint64_t a = 0, b = 0;
    uint8_t state = 0;  // 0 unknown, 1 consistent, 2 conflict
  };
  std::vector<PairMemo> pair_memo_;
  size_t memo_slot(uint64_t x, uint64_t y) const;
  std::vector<uint32_t> lit_dense_;             // scratch: dense id of each of lits_
  std::vector<uint32_t> lit_fluent_;            // scratch: fluent of each of lits_
  std::vector<std::vector<size_t>> by_fluent_;  // fluent -> conflicts mentioning it
  // Per call: the goal's literal indices by fluent (only touched fluents are cleared).
  std::vector<std::vector<size_t>> buckets_;
  std::vector<uint32_t> touched_;
  std::vector<bool> relevant_;  // fluent appears in some conflict
  // Scratch, reused by every call: the goal's literals, the conflict's
  // bindings with a trail to undo them, the literals matched so far.
  std::vector<Lit> lits_;
  std::vector<ValueId> env_;
  std::vector<uint32_t> trail_;
  std::vector<size_t> used_;
};

}  // namespace hpn::planner
