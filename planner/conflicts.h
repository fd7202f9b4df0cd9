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
  bool pairs_inconsistent(const std::vector<uint64_t>& fresh);  // over s_.lits
  // Does `conflict` match the goal with its literal `anchor_pos` at the goal's literal `anchor_lit`?
  bool match_from(size_t conflict, size_t anchor_pos, size_t anchor_lit);
  struct Side;
  const std::vector<size_t>& bucket(ir::FluentId f) const { return s_.buckets[f.index()]; }
  bool match_arg(const PatArg& a, ValueId v);
  bool match_lit(const Pattern& pat, Lit lit);
  void undo(size_t mark);

  Task& task_;
  World& world_;
  bool flat_start_;
  // The domain's conflicts, compiled once.
  struct Compiled {
    std::vector<std::vector<Pattern>> patterns;  // by conflict, by literal
    // `when A != B` on two variables, by conflict: the slots, checked without the evaluator.
    std::vector<std::pair<uint32_t, uint32_t>> when_ne;
    std::vector<bool> is_pair;                   // by conflict: exactly two literals
    std::vector<size_t> pair_list;               // those conflicts
    bool has_general = false;                    // some conflict is not a pair
    std::vector<std::vector<size_t>> by_fluent;  // fluent -> conflicts mentioning it
    std::vector<bool> relevant;                  // fluent appears in some conflict
  } c_;
  // Does a pair conflict join fluents fa and fb? A matrix [fa * fluents + fb]
  // up to kDensePairFluents fluents, else each fluent's sorted partners (a
  // matrix of 40,000 fluents is 200 MB, cleared on every search).
  static constexpr size_t kDensePairFluents = 4096;
  struct Joins {
    size_t fluents = 0;
    std::vector<bool> matrix;
    std::vector<std::vector<uint32_t>> partners;
  } j_;
  bool joined(uint32_t fa, uint32_t fb) const {
    return j_.partners.empty() ? j_.matrix[fa * j_.fluents + fb]
                               : std::binary_search(j_.partners[fa].begin(), j_.partners[fa].end(), fb);
  }
  // Pairs already decided. Literals get dense ids (per atom, a chain of
  // values), and a matrix over them holds each pair's answer; past
  // kMaxDense literals, a direct-mapped table keyed by the pair takes over.
  static constexpr uint32_t kNoDense = UINT32_MAX;
  static constexpr size_t kMaxDense = 2048;
  uint32_t dense_id(Lit l);
  bool pair_conflicts_dense(uint32_t i, uint32_t j);
  struct PairMemo {
    uint64_t a = 0, b = 0;
    uint8_t state = 0;  // 0 unknown, 1 consistent, 2 conflict
  };
  size_t memo_slot(uint64_t x, uint64_t y) const;
  struct Decided {
    std::vector<uint32_t> atom_first;                 // by atom: its first dense id
    std::vector<std::pair<ValueId, uint32_t>> dense;  // by dense id: (value, next of the atom)
    std::vector<Lit> dense_lit;
    std::vector<uint8_t> matrix;  // [i * cap + j]: 0 unknown, 1 no, 2 conflict
    size_t cap = 0;
    std::vector<PairMemo> memo;
  } d_;
  // Scratch, reused by every call: the goal's literals, their dense ids
  // and fluents, the goal's literal indices by fluent (only touched fluents
  // are cleared), the conflict's bindings with a trail to undo them, the
  // literals matched so far.
  struct Scratch {
    std::vector<Lit> lits;
    std::vector<uint32_t> lit_dense, lit_fluent;
    std::vector<std::vector<size_t>> buckets;
    std::vector<uint32_t> touched;
    std::vector<ValueId> env;
    std::vector<uint32_t> trail;
    std::vector<size_t> used;
  } s_;
};

}  // namespace hpn::planner
